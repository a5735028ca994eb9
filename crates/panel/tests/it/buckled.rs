//! The post-buckled panel and l1 for N modes: the buckled equilibrium at p1 = 0 against its
//! closed form, the branch's end against the flat panel's divergence point, l1 against the
//! normal form's prediction of a simulated limit cycle.

use hopf_panel::buckled::{buckled_branch, BuckledLoss};
use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::{FlutterSolver, Method};

fn dynamics(modes: usize) -> PanelDynamics {
    PanelDynamics::of_modes(modes).unwrap()
}

#[test]
fn the_buckled_state_at_p1_0_is_the_closed_form() {
    let pi2 = std::f64::consts::PI.powi(2);
    for (modes, r_t) in [(1, 12.0), (2, 15.0), (4, 25.0), (6, 35.0)] {
        let b = buckled_branch(&dynamics(modes), 0.1, r_t, 300.0)
            .unwrap()
            .unwrap();
        // Mode 1 alone: q1^2 = (R_T - pi^2) / (3 pi^2).
        let q = &b.points[0].q;
        assert!(
            (q[0] - ((r_t - pi2) / (3.0 * pi2)).sqrt()).abs() < 1e-12,
            "{q:?}"
        );
        assert!(q[1..].iter().all(|v| v.abs() < 1e-14));
        assert!(b.points[0].abscissa < 0.0, "stable with damping");
    }
    assert!(
        buckled_branch(&dynamics(2), 0.1, 9.0, 300.0)
            .unwrap()
            .is_none(),
        "R_T < pi^2: flat"
    );
}

/// For N = 2 the cubic forces only raise the tension: with `S = q1^2 + 4 q2^2` the static
/// equations are `K(p1)` of the flat panel with `R_T` replaced by `tau = R_T - 3 pi^2 S`, so the
/// branch is `det K(p1; tau) = 0`: `64 p1^2 / 9 = -4 pi^4 (pi^2 - tau)(4 pi^2 - tau)`, whose
/// largest `p1`, at `tau = 5 pi^2 / 2`, is `9 pi^4 / 8` whatever `R_T` (the branch reaches it
/// when `S >= 0` there, `R_T > 5 pi^2 / 2`): a fold.
#[test]
fn the_two_mode_branch_folds_at_nine_eighths_pi_to_the_fourth() {
    let fold = 9.0 * std::f64::consts::PI.powi(4) / 8.0;
    for r_t in [30.0, 60.0, 150.0] {
        let b = buckled_branch(&dynamics(2), 0.1, r_t, 1000.0)
            .unwrap()
            .unwrap();
        match b.loss {
            // Refined by Newton on the extended system, not the continuation's last step.
            Some(BuckledLoss::Fold { p1 }) => {
                assert!(
                    (p1 - fold).abs() < 1e-12 * fold,
                    "R_T = {r_t}: {p1} vs {fold}"
                )
            }
            other => panic!("R_T = {r_t}: {other:?}"),
        }
    }
}

/// The fold does not depend on `R_T` (the cubic forces act through the tension alone, as for
/// N = 2); reference values: the independent check of the numeric paths (mpmath at 40-50
/// digits) that the issue "every printed number right" reports: 114.62572651 for N = 3,
/// 114.12793806966843 for N = 4, 114.23002458 for N = 5.
#[test]
fn the_fold_of_n_modes_is_refined_and_does_not_depend_on_r_t() {
    for (modes, fold, digits) in [
        (3, 114.62572651, 1e-10),
        (4, 114.12793806966843, 1e-14),
        (5, 114.23002458, 1e-10),
    ] {
        let mut folds = Vec::new();
        for r_t in [45.0, 60.0] {
            let b = buckled_branch(&dynamics(modes), 0.1, r_t, 1000.0)
                .unwrap()
                .unwrap();
            match b.loss {
                Some(BuckledLoss::Fold { p1 }) => folds.push(p1),
                other => panic!("N = {modes}, R_T = {r_t}: {other:?}"),
            }
        }
        for p1 in &folds {
            assert!(
                (p1 - fold).abs() < digits * fold,
                "N = {modes}: {p1} vs {fold}"
            );
        }
        assert!((folds[0] - folds[1]).abs() < 1e-11 * fold, "{folds:?}");
    }
}

#[test]
fn the_branch_merges_with_the_flat_state_at_p1_div() {
    for (modes, r_t) in [(2, 15.0), (4, 25.0)] {
        let flat = FlutterSolver::new(Method::Hurwitz, modes)
            .unwrap()
            .solve(0.1, r_t)
            .unwrap();
        let p1_div = flat.p1_div.expect("a divergence point");
        let b = buckled_branch(&dynamics(modes), 0.1, r_t, 2.0 * flat.p1_cr)
            .unwrap()
            .unwrap();
        match b.loss {
            Some(BuckledLoss::MergesWithFlat { p1 }) => {
                assert!((p1 - p1_div).abs() < 1e-9 * p1_div, "{p1} vs {p1_div}")
            }
            other => panic!("N = {modes}: {other:?}"),
        }
        // Every point before the end is an equilibrium (residual at rounding level).
        for p in &b.points {
            let (r, _) = dynamics(modes).static_residual(&p.q, p.p1, r_t).unwrap();
            assert!(r.iter().all(|v| v.abs() < 1e-9), "{r:?}");
        }
    }
}

#[test]
fn l1_for_n_modes_predicts_the_simulated_amplitude() {
    use hopf_panel::simulate::simulate;
    for modes in [2, 4] {
        // The paper's aerodynamic damping and thermal load (Sec. 4.2), where the other modes decay
        // faster than the cycle grows, so the normal form holds at 0.5 % past the point.
        let (p2, r_t) = (1.25624, 7.0761);
        let flat = FlutterSolver::new(Method::Hurwitz, modes)
            .unwrap()
            .solve(p2, r_t)
            .unwrap();
        let d = dynamics(modes);
        let f = d.flutter_normal_form(flat.p1_cr, p2, r_t).unwrap();
        assert!(f.normal_form.l1 < 0.0, "supercritical");
        let p1 = 1.005 * flat.p1_cr;
        let predicted = f
            .normal_form
            .amplitude(f.alpha_prime, p1 - flat.p1_cr, 0)
            .unwrap();
        let mut x0 = nalgebra::DVector::zeros(2 * modes);
        x0[0] = predicted;
        let a = d.flat_jacobian(p1, p2, r_t).unwrap();
        let growth = f.alpha_prime * (p1 - flat.p1_cr);
        let t_end = (40.0 / growth).max(100.0);
        let run = simulate(&a, d.cubic(), x0, t_end, 0.01).unwrap();
        let simulated = run.peak(0, t_end - 5.0, t_end);
        assert!(
            (simulated - predicted).abs() < 0.02 * predicted,
            "N = {modes}: {simulated} vs {predicted}"
        );
    }
}
