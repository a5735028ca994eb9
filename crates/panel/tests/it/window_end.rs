//! The exact Bogdanov-Takens points of the flat panel (`hopf_panel::window_end`) against
//! independent answers: the 2-mode closed form `R_T = 17 pi^2/5`, `p1 = 9 pi^4/10`
//! (docs/panel-beyond-hopf.md, factored by hand), and the ends of the flutter curves that the
//! `f64` tracer of `hopf curves --modes N --p2 1` found for N = 3, 4 (tests/it/codim2.rs);
//! bad input.

use std::f64::consts::PI;

use hopf_panel::window_end::{bogdanov_takens_points, BogdanovTakensPoint};
use hopf_panel::Error;

fn points(modes: usize, p2: f64) -> Vec<BogdanovTakensPoint> {
    bogdanov_takens_points(modes, [0.0, 60.0], [0.0, 400.0], p2).unwrap()
}

/// The certain bounds as numbers.
fn bounds(lower: &str, upper: &str) -> (f64, f64) {
    (lower.parse().unwrap(), upper.parse().unwrap())
}

#[test]
fn the_two_mode_point_is_the_closed_form_for_every_p2() {
    for p2 in [0.01, 0.1, 1.0] {
        let found = points(2, p2);
        assert_eq!(found.len(), 1, "p2 {p2}: {found:?}");
        let bt = &found[0];
        assert_eq!(bt.r_t.polynomial, "5*r - 17");
        assert_eq!(bt.p1.polynomial, "100*s^2 - 81");
        let (lo, hi) = bounds(&bt.r_t.lower, &bt.r_t.upper);
        let r_t = 3.4 * PI * PI;
        assert!(lo <= r_t * (1.0 + 1e-15) && r_t * (1.0 - 1e-15) <= hi);
        assert!(hi - lo < 1e-15, "{lo} {hi}");
        assert!((bt.p1.value - 0.9 * PI.powi(4)).abs() < 1e-12);
        assert!(bt.closes_window() && bt.second_singular_value > 1.0);
        assert!(bt.zero_moduli[1] < 0.1 * p2, "{:?}", bt.zero_moduli);
    }
}

#[test]
fn the_three_and_four_mode_points_are_where_the_tracer_ends_the_flutter_curve() {
    let tracer = [
        (3, 34.384509570942, 90.366432699872),
        (4, 34.384863998948, 90.102706541639),
    ];
    for (modes, r_t, p1) in tracer {
        let found = points(modes, 1.0);
        let closing: Vec<_> = found.iter().filter(|b| b.closes_window()).collect();
        assert_eq!(closing.len(), 1, "N = {modes}: {found:?}");
        let bt = closing[0];
        assert!((bt.r_t.value - r_t).abs() < 1e-7, "N = {modes}: {bt:?}");
        assert!((bt.p1.value - p1).abs() < 1e-7, "N = {modes}: {bt:?}");
    }
}

#[test]
fn a_box_without_the_point_has_none() {
    let found = bogdanov_takens_points(3, [0.0, 34.0], [0.0, 400.0], 0.01).unwrap();
    assert!(found.is_empty(), "{found:?}");
    let found = bogdanov_takens_points(3, [30.0, 40.0], [91.0, 400.0], 0.01).unwrap();
    assert!(found.is_empty(), "{found:?}");
}

#[test]
fn bad_input_is_refused_with_its_name() {
    let refused = |modes, r_t, p1, p2| bogdanov_takens_points(modes, r_t, p1, p2).unwrap_err();
    assert!(matches!(
        refused(1, [0.0, 1.0], [0.0, 1.0], 0.1),
        Error::OutOfRange { name, .. } if name == "modes"
    ));
    assert!(matches!(
        refused(11, [0.0, 1.0], [0.0, 1.0], 0.1),
        Error::Modes { modes: 11, .. }
    ));
    for (r_t, p1, p2, name) in [
        (
            [2.0, 1.0],
            [0.0, 1.0],
            0.1,
            "the lower end of the R_T range",
        ),
        (
            [0.0, f64::NAN],
            [0.0, 1.0],
            0.1,
            "the upper end of the R_T range",
        ),
        (
            [0.0, 1.0],
            [f64::INFINITY, 1.0],
            0.1,
            "the lower end of the p1 range",
        ),
        ([0.0, 1.0], [0.0, 1.0], 0.0, "p2"),
        ([0.0, 1.0], [0.0, 1.0], f64::NAN, "p2"),
    ] {
        match refused(2, r_t, p1, p2) {
            Error::OutOfRange { name: n, .. } => assert_eq!(n, name),
            e => panic!("{e:?}"),
        }
    }
}
