//! Every printed number right (the checks of a Hopf point): candidates that fail a check are
//! dropped with their reason and the search goes on, families of centres are reported as such,
//! `l1`'s degeneracy is judged on the scale of the model's forms, Hopf points of unstable
//! equilibria are found with their unstable roots, `alpha` is exact for parameters of any
//! magnitude, the roots of an exact `Delta_(n-1)` are isolated exactly, and assumptions the
//! `[values]` break are said to be broken. Each model in `tests/data/models/` says where its
//! reference values come from.

use hopf_eval::HopfKind;
use hopf_model::{Error, HopfSearch, HopfSearchResult, Model, ModelHopfSolver, Rejection};

fn model(name: &str) -> Model {
    crate::read_model("tests/data/models", name)
}

fn search(
    m: &Model,
    parameter: &str,
    set: &[(&str, f64)],
    lo: f64,
    hi: f64,
) -> hopf_model::Result<HopfSearchResult> {
    let analysis = m.analyse(1e6).ok();
    let mut s = ModelHopfSolver::new(m, analysis.as_ref())?;
    let k = m.parameter_index(parameter, "test").unwrap();
    let values = crate::parameter_values(m, set);
    s.search(&HopfSearch {
        parameter: k,
        values,
        lo,
        hi,
    })
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn twelve_hopf_points_are_all_found_over_the_default_range() {
    // Delta_1 = -(b - 1)...(b - 12): Hopf points b = k, omega = 1, alpha = prod_(j != k)(k - j)/2,
    // l1 = -3/4 (the model file's header).
    let m = model("twelve-hopf-points.toml");
    let found = search(&m, "b", &[], -1e9, 1e9).unwrap();
    assert_eq!(found.points.len(), 12, "{:?}", found.rejected);
    for (k, p) in (1..=12).zip(&found.points) {
        let k = k as f64;
        assert_eq!(p.value, k, "the exact root, to the last place");
        assert!(close(p.omega, 1.0, 1e-12));
        let alpha: f64 = (1..=12)
            .filter(|&j| j as f64 != k)
            .map(|j| k - j as f64)
            .product::<f64>()
            / 2.0;
        assert!(close(p.alpha, alpha, 1e-9), "{} {alpha}", p.alpha);
        assert!(close(p.normal_form.l1, -0.75, 1e-9), "{}", p.normal_form.l1);
        assert_eq!(p.kind, HopfKind::Supercritical);
        assert_eq!(p.unstable_roots, 0);
    }
}

#[test]
fn twenty_clustered_roots_are_exact_to_the_last_place() {
    // Delta_1 = -(1000 b - 1)...(1000 b - 20): roots k/1000, found on the exact polynomial.
    let m = model("clustered-hopf-points.toml");
    let found = search(&m, "b", &[], -1e9, 1e9).unwrap();
    assert_eq!(found.points.len(), 20, "{:?}", found.rejected);
    for (k, p) in (1..=20).zip(&found.points) {
        let exact = k as f64 / 1000.0;
        assert!(
            (p.value - exact).abs() <= 2.0 * f64::EPSILON * exact,
            "{} {exact}",
            p.value
        );
        assert!(p.transversal);
    }
}

#[test]
fn a_double_root_is_a_non_crossing_point() {
    // Delta_1 = -(b - 1)^2: at b = 1 the pair touches the axis, alpha = 0 (the file's header).
    let m = model("double-root.toml");
    let found = search(&m, "b", &[], -10.0, 10.0).unwrap();
    assert_eq!(found.points.len(), 1);
    let p = &found.points[0];
    assert_eq!(p.value, 1.0);
    assert!(!p.transversal);
    assert_eq!(p.alpha, 0.0);
    assert_eq!(p.kind, HopfKind::Degenerate);
}

#[test]
fn an_exact_family_of_centres_is_reported_as_such() {
    // Lotka-Volterra: trace J = 0 for every parameter value (the file's header).
    let m = model("lotka-volterra.toml");
    for parameter in ["a", "b", "c", "d"] {
        let e = search(&m, parameter, &[], 0.01, 10.0).unwrap_err();
        assert_eq!(
            e,
            Error::CentreFamily {
                parameter: parameter.to_string(),
                exact: true
            }
        );
        assert_eq!(e.kind(), hopf_poly::ErrorKind::NoResult);
    }
}

#[test]
fn a_numeric_family_of_centres_is_reported_as_such() {
    // The same Lotka-Volterra with its equilibrium by Newton's method: Delta_1 is rounding only.
    let m = model("lotka-volterra.ode");
    let e = search(&m, "a", &[], 0.01, 10.0).unwrap_err();
    assert_eq!(
        e,
        Error::CentreFamily {
            parameter: "a".to_string(),
            exact: false
        }
    );
}

#[test]
fn rossler_at_b_0_is_degenerate_not_supercritical() {
    // c1 = 0 exactly: the invariant plane z = 0 carries a linear flow (the file's header).
    let m = model("rossler-b0.toml");
    let found = search(&m, "a", &[], -1.0, 1.0).unwrap();
    assert_eq!(found.points.len(), 1);
    let p = &found.points[0];
    assert_eq!(p.value, 0.0);
    assert!(close(p.omega, 1.0, 1e-12));
    assert!(close(p.alpha, 0.5, 1e-12), "{}", p.alpha);
    assert!(p.normal_form.l1.abs() < 1e-12);
    assert_eq!(p.kind, HopfKind::Degenerate);
}

#[test]
fn hopf_points_of_an_unstable_equilibrium_come_with_their_unstable_roots() {
    // Eigenvalues mu/2 +- sqrt(mu^2/4 - 1) and r = 2: a Hopf point at mu = 0 with one unstable
    // root, and a neutral saddle (-2, 2) at mu = -2.5 (the file's header).
    let m = model("unstable-hopf.toml");
    let found = search(&m, "mu", &[], -10.0, 10.0).unwrap();
    assert_eq!(found.points.len(), 1, "{:?}", found.rejected);
    let p = &found.points[0];
    assert_eq!(p.value, 0.0);
    assert_eq!(p.unstable_roots, 1);
    assert!(close(p.omega, 1.0, 1e-12));
    assert!(close(p.alpha, 0.5, 1e-12));
    assert!(close(p.normal_form.l1, -0.75, 1e-9), "{}", p.normal_form.l1);
    assert_eq!(found.rejected.len(), 1);
    let r = &found.rejected[0];
    assert!(close(r.value, -2.5, 1e-14), "{}", r.value);
    match r.reason {
        Rejection::NeutralSaddle { root } => assert!(close(root, 2.0, 1e-9)),
        ref other => panic!("{other}"),
    }
    assert!(r.reason.to_string().starts_with("a neutral saddle"));
}

#[test]
fn alpha_is_exact_for_parameters_of_any_magnitude() {
    // b = s B: B_H = (1 + a^2)/s and alpha = s/2 exactly (the file's header).
    let m = model("scaled-brusselator.toml");
    for s in [1e-6, 1.0, 1e6] {
        let found = search(&m, "B", &[("s", s)], 0.0, 1e9).unwrap();
        assert_eq!(found.points.len(), 1);
        let p = &found.points[0];
        assert!(close(p.value, 2.0 / s, 1e-14), "{}", p.value);
        assert!(close(p.alpha, s / 2.0, 1e-12), "{} {}", p.alpha, s / 2.0);
    }
}

#[test]
fn an_assumption_the_values_break_says_so() {
    // D = b is assumed positive; [values] has b = -0.01 (the file's header).
    let m = model("broken-assumption.toml");
    let a = m.analyse(f64::INFINITY).unwrap().assumptions(&m);
    assert_eq!(a.len(), 1);
    assert!(a[0].is_broken());
    assert_eq!(a[0].at_values, Some(-0.01));
    assert!(a[0]
        .to_string()
        .starts_with("b > 0 (broken by the [values]: b = -0.01 < 0, where the signs"));
    // Where they hold, the assumption reads as before.
    let brusselator = model("scaled-brusselator.toml");
    let held = brusselator
        .analyse(f64::INFINITY)
        .unwrap()
        .assumptions(&brusselator);
    assert!(held.iter().all(|a| !a.is_broken()));
    assert!(held
        .iter()
        .all(|a| a.to_string() == a.assumption.to_string()));
}

#[test]
fn alpha_stays_exact_next_to_a_bogdanov_takens_point() {
    // Re(lambda) = mu/2, so alpha = 1/2 for every a < 0, while omega = sqrt(-a) -> 0 and l1
    // diverges (tests/data/models/bogdanov-takens.toml); the keys that are not finite say why.
    let m = model("bogdanov-takens.toml");
    for a in [-1.0, -1e-12, -1e-300] {
        let found = search(&m, "mu", &[("a", a)], -1.0, 1.0).unwrap();
        let p = &found.points[0];
        assert!(close(p.omega, (-a).sqrt(), 1e-12));
        assert!(close(p.alpha, 0.5, 1e-12), "{a}: {}", p.alpha);
        assert!(p.transversal);
    }
    let found = search(&m, "mu", &[("a", -1e-300)], -1.0, 1.0).unwrap();
    let p = &found.points[0];
    assert_eq!(p.kind, HopfKind::Degenerate);
    let keys: Vec<&str> = p.undefined().iter().map(|(k, _)| *k).collect();
    assert!(keys.contains(&"l1"), "{keys:?}");
}

#[test]
fn the_numeric_scan_drops_the_neutral_saddle_too() {
    // unstable-hopf.ode: the same roots as unstable-hopf.toml, by Newton's method and a scan.
    let m = model("unstable-hopf.ode");
    let found = search(&m, "mu", &[], -10.0, 10.0).unwrap();
    assert_eq!(found.points.len(), 1, "{:?}", found.rejected);
    assert!(found.points[0].value.abs() < 1e-12);
    assert_eq!(found.points[0].unstable_roots, 1);
    assert!(close(found.points[0].alpha, 0.5, 1e-9));
    assert_eq!(found.rejected.len(), 1);
    assert!(close(found.rejected[0].value, -2.5, 1e-12));
    assert!(matches!(
        found.rejected[0].reason,
        Rejection::NeutralSaddle { .. }
    ));
}
