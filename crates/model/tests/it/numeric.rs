//! Users' models in numbers: Hopf points of the classic examples against closed forms from the
//! literature, `alpha` against closed forms and eigenvalue differences, the sign and size of
//! `l1` against simulations (the normal form's amplitude is independent of how `q` is scaled,
//! so it tests `Re(c1)` and `alpha` together), and the map against eigenvalues.

use hopf_eval::{HopfKind, MapAxis};
use hopf_model::{
    integrate, onset_check, HopfSearch, MapEvaluator, Model, ModelHopfPoint, ModelHopfSolver,
    PointStatus,
};

fn example(name: &str) -> Model {
    crate::read_model("examples/models", name)
}

use crate::parameter_values as values;

fn points(
    name: &str,
    parameter: &str,
    set: &[(&str, f64)],
    lo: f64,
    hi: f64,
) -> (Model, ModelHopfSolver, Vec<ModelHopfPoint>) {
    let m = example(name);
    let analysis = m.analyse(1e6).ok();
    let mut s = ModelHopfSolver::new(&m, analysis.as_ref()).unwrap();
    let k = m.parameter_index(parameter, "test").unwrap();
    let p = s
        .hopf_points(&HopfSearch {
            parameter: k,
            values: values(&m, set),
            lo,
            hi,
        })
        .unwrap();
    (m, s, p)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn brusselator_hopf_point_alpha_and_kind_are_the_closed_forms() {
    for a in [0.5, 1.0, 2.0] {
        // b_H = 1 + a^2, omega = a, Re(lambda) = (b - 1 - a^2)/2 so alpha = 1/2.
        let (_, _, p) = points("brusselator.toml", "b", &[("a", a)], 0.0, 20.0);
        assert_eq!(p.len(), 1);
        assert!(close(p[0].value, 1.0 + a * a, 1e-12), "{}", p[0].value);
        assert!(close(p[0].omega, a, 1e-12));
        assert!(close(p[0].alpha, 0.5, 1e-6), "{}", p[0].alpha);
        assert_eq!(p[0].kind, HopfKind::Supercritical);
        assert!(close(p[0].equilibrium[1], (1.0 + a * a) / a, 1e-12));
    }
}

#[test]
fn the_xpp_brusselator_finds_the_same_point_by_newton() {
    let (_, _, exact) = points("brusselator.toml", "b", &[], 0.0, 10.0);
    let (_, _, numeric) = points("brusselator.ode", "b", &[], 0.0, 10.0);
    assert_eq!(numeric.len(), 1);
    assert!(close(numeric[0].value, exact[0].value, 1e-9));
    assert!(close(
        numeric[0].normal_form.l1,
        exact[0].normal_form.l1,
        1e-6
    ));
}

#[test]
fn classic_hopf_points_match_the_literature() {
    // Rosenzweig (1971): K_H = (e + m h)/(a h (e - m h)) = 7/3 at the example's values.
    let (_, _, p) = points("rosenzweig-macarthur.toml", "K", &[], 0.0, 100.0);
    assert_eq!(p.len(), 1);
    assert!(close(p[0].value, 7.0 / 3.0, 1e-12), "{}", p[0].value);
    assert_eq!(p[0].kind, HopfKind::Supercritical);
    // Lorenz: r_H = sigma (sigma + beta + 3)/(sigma - beta - 1) = 470/19, omega^2 = beta (r + sigma),
    // subcritical (Sparrow 1982).
    let (_, _, p) = points("lorenz.toml", "r", &[("beta", 8.0 / 3.0)], 1.0, 100.0);
    assert_eq!(p.len(), 1);
    assert!(close(p[0].value, 470.0 / 19.0, 1e-12));
    assert!(close(
        p[0].omega,
        (8.0 / 3.0 * (470.0 / 19.0 + 10.0f64)).sqrt(),
        1e-12
    ));
    assert_eq!(p[0].kind, HopfKind::Subcritical);
    // Sel'kov (Strogatz, Example 7.3.2): b^2 = (1 - 2a -+ sqrt(1 - 8a))/2, two points.
    let (_, _, p) = points("selkov.toml", "b", &[("a", 0.08)], 0.0, 3.0);
    assert_eq!(p.len(), 2);
    let root = (1.0f64 - 8.0 * 0.08).sqrt();
    assert!(close(p[0].value, ((0.84 - root) / 2.0).sqrt(), 1e-12));
    assert!(close(p[1].value, ((0.84 + root) / 2.0).sqrt(), 1e-12));
}

#[test]
fn alpha_agrees_with_eigenvalue_differences() {
    for (name, parameter, lo, hi) in [
        ("lorenz.toml", "r", 1.0, 100.0),
        ("rosenzweig-macarthur.toml", "K", 0.0, 100.0),
        ("selkov.toml", "b", 0.0, 3.0),
    ] {
        let (m, mut s, p) = points(name, parameter, &[], lo, hi);
        let k = m.parameter_index(parameter, "test").unwrap();
        for point in p {
            let h = 1e-5 * point.value.abs();
            let re = |mu: f64, s: &mut ModelHopfSolver| {
                let mut v = point.parameters.clone();
                v[k] = mu;
                let x = s.compiled().point(&v).unwrap();
                let j = s.compiled().jacobian(&x);
                j.complex_eigenvalues()
                    .iter()
                    .filter(|z| z.im > 0.0)
                    .map(|z| z.re)
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let difference =
                (re(point.value + h, &mut s) - re(point.value - h, &mut s)) / (2.0 * h);
            assert!(
                close(point.alpha, difference, 1e-5),
                "{name}: {} vs {difference}",
                point.alpha
            );
        }
    }
}

#[test]
fn supercritical_cycles_have_the_normal_form_amplitude() {
    for (name, parameter, lo, hi) in [
        ("brusselator.toml", "b", 0.0, 10.0),
        ("rosenzweig-macarthur.toml", "K", 0.0, 100.0),
        ("selkov.toml", "b", 0.0, 3.0),
        ("panel-2mode.toml", "p1", 0.0, 1000.0),
    ] {
        let (m, mut s, p) = points(name, parameter, &[], lo, hi);
        let k = m.parameter_index(parameter, "test").unwrap();
        for point in p.iter().filter(|p| p.kind == HopfKind::Supercritical) {
            let offset = 0.002 * point.value.abs() * point.alpha.signum();
            let c = onset_check(s.compiled(), point, k, offset, 25.0).unwrap();
            assert!(c.settled, "{name}");
            assert!(
                close(c.simulated, c.predicted, 0.03),
                "{name}: simulated {} predicted {}",
                c.simulated,
                c.predicted
            );
        }
    }
}

#[test]
fn the_lorenz_cycle_is_unstable_below_r_h() {
    let (m, mut s, p) = points("lorenz.toml", "r", &[], 1.0, 100.0);
    let point = &p[0];
    let k = m.parameter_index("r", "test").unwrap();
    // Subcritical: below r_H an unstable cycle of the normal form's radius surrounds the
    // stable equilibrium. Inside it the motion decays; outside it grows.
    let offset = -0.002 * point.value;
    let nf = &point.normal_form;
    let radius = nf
        .amplitude(point.alpha, offset, 0)
        .expect("a cycle below r_H")
        / (2.0 * nf.right[0].norm());
    let mut v = point.parameters.clone();
    v[k] = point.value + offset;
    let inputs = s.compiled().point(&v).unwrap();
    let run = |factor: f64, s: &mut ModelHopfSolver| {
        let x0: Vec<f64> = (0..3)
            .map(|i| inputs[i] + 2.0 * factor * radius * nf.right[i].re)
            .collect();
        let t = integrate(s.compiled(), &inputs, &x0, 150.0, 0.05).unwrap();
        let distance = |x: &[f64]| {
            (0..3)
                .map(|i| (x[i] - inputs[i]).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        distance(t.states.last().unwrap().as_slice())
    };
    let start = 2.0 * radius * nf.right.iter().map(|z| z.re * z.re).sum::<f64>().sqrt();
    assert!(
        run(0.7, &mut s) < 0.7 * start,
        "decays inside the unstable cycle"
    );
    assert!(run(1.4, &mut s) > 1.4 * start, "grows outside it");
}

fn evaluator(m: &Model) -> MapEvaluator {
    MapEvaluator::for_model(m, &m.analyse(1e6).unwrap()).unwrap()
}

#[test]
fn map_counts_agree_with_eigenvalues_at_random_points() {
    let cases = [
        ("brusselator.toml", ("a", 0.1, 3.0), ("b", 0.1, 8.0)),
        ("selkov.toml", ("a", 0.0, 0.14), ("b", 0.05, 1.2)),
        ("lorenz.toml", ("sigma", 2.0, 20.0), ("r", 1.5, 60.0)),
        (
            "rosenzweig-macarthur.toml",
            ("K", 0.5, 6.0),
            ("m", 0.05, 0.9),
        ),
        ("panel-2mode.toml", ("p1", 0.0, 800.0), ("R_T", -20.0, 40.0)),
    ];
    let mut state: u64 = 0x9E3779B97F4A7C15;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for (name, (xn, x0, x1), (yn, y0, y1)) in cases {
        let m = example(name);
        let mut e = evaluator(&m);
        let base = values(&m, &[]);
        let (ix, iy) = (
            m.parameter_index(xn, "t").unwrap(),
            m.parameter_index(yn, "t").unwrap(),
        );
        let mut decided = 0;
        for _ in 0..300 {
            let mut v = base.clone();
            v[ix] = x0 + (x1 - x0) * uniform();
            v[iy] = y0 + (y1 - y0) * uniform();
            let point = e.point(&v);
            let eigen = e.eigen_unstable_roots(&v);
            match point.status {
                PointStatus::Stable | PointStatus::Unstable => {
                    assert_eq!(point.unstable_roots, eigen, "{name} at {v:?}");
                    decided += 1;
                }
                _ => {}
            }
        }
        assert!(decided > 250, "{name}: only {decided} points decided");
    }
}

#[test]
fn points_on_the_curves_are_reported_not_counted() {
    let m = example("brusselator.toml");
    let mut e = evaluator(&m);
    // b = 1 + a^2 exactly: on the Hopf curve.
    let p = e.point(&[2.0, 5.0]);
    assert_eq!(p.status, PointStatus::OnHopfCurve);
    assert_eq!(p.unstable_roots, None);
    let axis = MapAxis {
        parameter: 0,
        lo: 0.0,
        hi: 1.0,
        count: 3,
    };
    assert_eq!(axis.value(2), 1.0);
    // Lorenz below r = 1: the root symbol's square is negative, no equilibrium.
    let m = example("lorenz.toml");
    let mut e = evaluator(&m);
    assert_eq!(
        e.point(&[10.0, 0.5, 8.0 / 3.0]).status,
        PointStatus::NoEquilibrium
    );
}
