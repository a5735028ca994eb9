//! Every flutter method agrees for N = 2..6; the criterion holds for every N (the 8-mode
//! window at R_T = 34.05, beyond the 2-mode bound); p1_div of the buckled 2-mode panel.

use hopf_eval::{numeric_matrix, spectral_abscissa};
use hopf_panel::{
    criterion_r_t_bound, FlutterPoint, FlutterSolver, Method, PanelModel, PanelPoint,
};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn solve(method: Method, modes: usize, p2: f64, r_t: f64) -> FlutterPoint {
    FlutterSolver::new(method, modes)
        .unwrap()
        .solve(p2, r_t)
        .unwrap()
}

/// Every method against eigen-Brent at one point, to 1e-9 relative in p1_cr and omega.
fn assert_methods_agree(modes: usize, p2: f64, r_t: f64) {
    let brent = solve(Method::EigenBrent, modes, p2, r_t);
    let mut methods = vec![Method::Eigen, Method::Bialternate, Method::Hurwitz];
    if modes == 2 {
        methods.push(Method::ClosedForm);
    }
    for method in methods {
        let point = solve(method, modes, p2, r_t);
        let name = method.name();
        assert!(
            rel(point.p1_cr, brent.p1_cr) < 1e-9,
            "N={modes} {name}: {} vs {}",
            point.p1_cr,
            brent.p1_cr
        );
        assert!(
            rel(point.omega, brent.omega) < 1e-9,
            "N={modes} {name} omega: {} vs {}",
            point.omega,
            brent.omega
        );
        assert_eq!(point.p1_div, brent.p1_div, "N={modes} {name}: p1_div");
    }
}

#[test]
fn all_methods_agree_for_two_to_five_modes() {
    for (p2, r_t) in [(1.25624, 7.0761), (0.1, 0.0), (3.0, -5.0)] {
        for modes in 2..=5 {
            assert_methods_agree(modes, p2, r_t);
        }
    }
}

/// Six modes: the 12x12 derivation is the expensive part, so one parameter point.
#[test]
fn all_methods_agree_for_six_modes() {
    assert_methods_agree(6, 1.25624, 7.0761);
}

/// The largest real part of the N-mode Jacobian's eigenvalues, by nalgebra (independent of the
/// criterion).
fn abscissa(modes: usize, p1: f64, p2: f64, r_t: f64) -> f64 {
    let j = PanelModel::new(modes).unwrap().jacobian();
    spectral_abscissa(&numeric_matrix(&j, &PanelPoint { p1, p2, r_t }.values()).unwrap())
}

/// R_T = 34.05 is beyond the 2-mode bound 17 pi^2/5 = 33.56, yet the flat 8-mode panel has a
/// narrow stable window ending in a Hopf point; the figures come from an eigenvalue check
/// (stable for 92.3253 < p1 < 92.4074, Hopf at 92.4074 with omega = 3.0986).
#[test]
fn eight_modes_have_a_stable_window_beyond_the_two_mode_bound() {
    assert!(34.05 > criterion_r_t_bound(2).unwrap());
    assert_eq!(criterion_r_t_bound(8), None);
    let f = solve(Method::Hurwitz, 8, 0.01, 34.05);
    assert!((f.p1_cr - 92.4074).abs() < 5e-4, "p1_cr = {}", f.p1_cr);
    assert!((f.omega - 3.0986).abs() < 5e-4, "omega = {}", f.omega);
    let p1_div = f.p1_div.expect("the window has a lower end");
    assert!((p1_div - 92.3253).abs() < 5e-4, "p1_div = {p1_div}");
    // Eigenvalues: unstable below the window, stable inside, unstable above.
    let at = |p1: f64| abscissa(8, p1, 0.01, 34.05);
    assert!(at(p1_div - 0.01) > 0.0);
    assert!(at(0.5 * (p1_div + f.p1_cr)) < 0.0);
    assert!(at(f.p1_cr + 0.01) > 0.0);
}

/// N = 2, p2 = 0.01, R_T = 15: a4 = k1 k2 + 64/9 p1^2 with k1 = pi^4 - 15 pi^2 < 0 < k2 =
/// 16 pi^4 - 60 pi^2, so det A = 0 at p1_div = 3/8 sqrt(-k1 k2) = 82.952 (closed form, computed
/// here).
#[test]
fn p1_div_of_the_buckled_two_mode_panel_is_the_closed_form() {
    let pi2 = std::f64::consts::PI.powi(2);
    let (k1, k2) = (pi2 * pi2 - 15.0 * pi2, 16.0 * pi2 * pi2 - 60.0 * pi2);
    let expected = 3.0 / 8.0 * (-k1 * k2).sqrt();
    assert!((expected - 82.952).abs() < 1e-3);
    for method in [Method::Hurwitz, Method::ClosedForm, Method::EigenBrent] {
        let f = solve(method, 2, 0.01, 15.0);
        let p1_div = f.p1_div.expect("buckled below the window");
        assert!(rel(p1_div, expected) < 1e-10, "{}: {p1_div}", method.name());
        assert!(p1_div < f.p1_cr);
    }
    // The flat panel below R_T = pi^2 is stable from p1 = 0.
    assert_eq!(solve(Method::Hurwitz, 2, 0.01, 5.0).p1_div, None);
}

/// The 2-mode bound 17 pi^2/5 is where the p1-independent a3 = p2 (17 pi^4 - 5 pi^2 R_T)
/// vanishes; at and beyond it the solver refuses.
#[test]
fn two_modes_refuse_r_t_at_the_bound() {
    let bound = criterion_r_t_bound(2).unwrap();
    assert!(rel(bound, 17.0 * std::f64::consts::PI.powi(2) / 5.0) < 1e-15);
    let e = FlutterSolver::new(Method::Hurwitz, 2)
        .unwrap()
        .solve(0.5, bound + 0.01)
        .unwrap_err();
    assert!(
        matches!(e, hopf_panel::Error::CriterionDoesNotApply(_)),
        "{e}"
    );
}

mod agreement {
    use std::sync::{Mutex, OnceLock};

    use hopf_panel::{FlutterSolver, Method};
    use proptest::prelude::*;

    const METHODS: [Method; 4] = [
        Method::Hurwitz,
        Method::Eigen,
        Method::EigenBrent,
        Method::Bialternate,
    ];

    /// One prepared solver per (modes, method), shared by the cases (derivation is the slow
    /// part).
    fn solvers() -> &'static Mutex<Vec<(usize, Method, FlutterSolver)>> {
        static SOLVERS: OnceLock<Mutex<Vec<(usize, Method, FlutterSolver)>>> = OnceLock::new();
        SOLVERS.get_or_init(|| {
            let mut all = Vec::new();
            for modes in 2..=4 {
                for method in METHODS {
                    all.push((modes, method, FlutterSolver::new(method, modes).unwrap()));
                }
            }
            Mutex::new(all)
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(40))]

        /// Over random (N, p2, R_T) where the criterion accepts the point: every method gives
        /// Hurwitz's p1_cr to 1e-8 relative, or says plainly that it found none.
        #[test]
        fn every_method_agrees_with_hurwitz_or_says_it_cannot(
            modes in 2usize..=4,
            p2 in 1e-3f64..3.0,
            r_t in -10.0f64..40.0,
        ) {
            let mut solvers = solvers().lock().unwrap();
            let mut solve = |method: Method| {
                let (_, _, s) = solvers
                    .iter_mut()
                    .find(|(n, m, _)| *n == modes && *m == method)
                    .unwrap();
                s.solve(p2, r_t)
            };
            let Ok(reference) = solve(Method::Hurwitz) else {
                return Ok(());
            };
            for method in &METHODS[1..] {
                match solve(*method) {
                    Ok(point) => prop_assert!(
                        (point.p1_cr / reference.p1_cr - 1.0).abs() < 1e-8,
                        "N = {modes}, p2 = {p2}, R_T = {r_t}: {} gives {} against {}",
                        method.name(), point.p1_cr, reference.p1_cr
                    ),
                    Err(e) => prop_assert!(
                        e.to_string().contains("no flutter point"),
                        "{}: {e}", method.name()
                    ),
                }
            }
        }
    }
}
