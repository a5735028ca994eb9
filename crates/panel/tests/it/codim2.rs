//! The codimension-2 points where the flat panel's stable window closes (docs/panel-beyond-hopf.md),
//! checked by eigenvalues of the flat Jacobian, independently of the curve tracer that found
//! them: a double zero eigenvalue (Bogdanov-Takens; `K` has a double zero, so `-p2` is a
//! double eigenvalue too), every other eigenvalue in the open left half-plane. The double zero
//! is a Jordan block: rounding moves it by about `sqrt(eps)` of the Jacobian's size.

use std::f64::consts::PI;

use hopf_eval::eigenvalues;
use hopf_panel::dynamics::PanelDynamics;

/// The moduli of the eigenvalues at `(p1, p2, R_T)`, in increasing order, with the largest
/// real part of those past the first two.
fn spectrum(modes: usize, p1: f64, p2: f64, r_t: f64) -> (Vec<f64>, f64) {
    let j = PanelDynamics::of_modes(modes)
        .unwrap()
        .flat_jacobian(p1, p2, r_t)
        .unwrap();
    let mut e = eigenvalues(&j);
    e.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    let rest = e[2..].iter().map(|z| z.re).fold(f64::MIN, f64::max);
    (e.iter().map(|z| z.norm()).collect(), rest)
}

#[test]
fn the_two_mode_window_closes_at_a_double_zero_for_every_p2() {
    // R_T = 17 pi^2 / 5, p1 = 9 pi^4 / 10 (the exact point of `hopf curves --modes 2`).
    for p2 in [0.01, 0.1, 1.0] {
        let (moduli, rest) = spectrum(2, 0.9 * PI.powi(4), p2, 3.4 * PI * PI);
        assert!(moduli[1] < 0.1 * p2, "p2 {p2}: {moduli:?}");
        assert!(moduli[2] > 0.5 * p2 && rest < 0.0, "p2 {p2}: {moduli:?}");
    }
}

#[test]
fn the_n_mode_windows_close_at_a_double_zero() {
    // Where `hopf curves --modes N --p2 1 --rt 0:60 --p1 0:400` ends its flutter curve
    // (omega -> 0 on the divergence curve): (R_T, p1) to 1e-9 of the box.
    let ends = [
        (3, 34.384509570942, 90.366432699872),
        (4, 34.384863998948, 90.102706541639),
        (5, 34.397796785853, 90.153647473653),
        (6, 34.398030135844, 90.137581388107),
    ];
    for (modes, r_t, p1) in ends {
        let (moduli, rest) = spectrum(modes, p1, 1.0, r_t);
        assert!(moduli[1] < 1e-3, "N = {modes}: {moduli:?}");
        assert!(moduli[2] > 0.5 && rest < 0.0, "N = {modes}: {moduli:?}");
    }
}
