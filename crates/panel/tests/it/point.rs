//! The point analysis, the input bounds and the kinds of the panel's errors.

use hopf_panel::point::{analyse_point, PointOutcome, BUCKLED_P1_MAX, BUCKLING_R_T};
use hopf_panel::{
    check_p1_values, check_point_values, criterion_r_t_limit, Error, Method, PointBound, Quantity,
    MIN_P2,
};
use hopf_poly::ErrorKind;

/// The values checked, and the quantity, index and bound of the error expected.
type Case = (
    Option<usize>,
    Vec<f64>,
    Vec<f64>,
    Quantity,
    usize,
    PointBound,
);

#[test]
fn every_bound_names_its_value_and_position() {
    let limit = criterion_r_t_limit(2).unwrap();
    let cases: [Case; 4] = [
        (
            None,
            vec![0.1, 0.0],
            vec![0.0],
            Quantity::P2,
            1,
            PointBound::P2PositiveFinite,
        ),
        (
            None,
            vec![MIN_P2 / 2.0],
            vec![0.0],
            Quantity::P2,
            0,
            PointBound::P2AtLeastMin,
        ),
        (
            None,
            vec![0.1],
            vec![f64::NAN],
            Quantity::RT,
            0,
            PointBound::RtFinite,
        ),
        (
            Some(2),
            vec![0.1],
            vec![0.0, limit],
            Quantity::RT,
            1,
            PointBound::RtBelowTwoModeLimit(limit),
        ),
    ];
    for (modes, p2, r_t, quantity, index, bound) in cases {
        let e = check_point_values(modes, &p2, &r_t).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Input);
        match e {
            Error::PointOutOfBounds {
                quantity: q,
                index: i,
                bound: b,
                ..
            } => assert_eq!((q, i, b), (quantity, index, bound)),
            other => panic!("{other}"),
        }
    }
    // Four modes have no R_T bound of their own: the solver decides per point.
    assert!(check_point_values(Some(4), &[0.1], &[limit + 1.0]).is_ok());
    assert!(check_p1_values(&[0.0, 300.0]).is_ok());
    assert!(check_p1_values(&[-1.0]).is_err());
}

#[test]
fn the_message_names_the_value_and_no_flag() {
    let e = check_point_values(Some(2), &[0.1], &[40.0]).unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with("R_T = 40 is not allowed with 2 modes"),
        "{text}"
    );
    assert!(!text.contains("--"), "{text}");
}

#[test]
fn a_flat_flutter_point_has_its_kind_and_buckled_branch() {
    // R_T = 15 > pi^2: the flat panel flutters in a window, and is buckled below it.
    let a = analyse_point(Method::Hurwitz, 2, 0.1, 15.0).unwrap();
    let PointOutcome::Flutter(f) = &a.outcome else {
        panic!("the 2-mode panel flutters at R_T = 15");
    };
    assert!(f.l1 < 0.0);
    assert_eq!(f.kind.name(), "supercritical");
    assert!(f.point.p1_div.is_some());
    let branch = a.buckled.expect("R_T > pi^2 is buckled");
    assert!(branch.points.last().unwrap().p1 <= 2.0 * f.point.p1_cr);
}

#[test]
fn without_a_flat_point_a_buckled_panel_still_has_its_branch() {
    let r_t = 40.0;
    assert!(r_t > BUCKLING_R_T);
    let a = analyse_point(Method::Hurwitz, 4, 0.1, r_t).unwrap();
    let PointOutcome::BuckledOnly { no_flutter } = &a.outcome else {
        panic!("the flat 4-mode panel has no flutter point at R_T = 40");
    };
    assert!(matches!(no_flutter, Error::NoFlutter { r_t: 40.0, .. }));
    assert_eq!(no_flutter.kind(), ErrorKind::NoResult);
    let branch = a.buckled.expect("buckled");
    assert!(branch.points.last().unwrap().p1 <= BUCKLED_P1_MAX);
}

#[test]
fn no_flutter_point_below_buckling_is_no_result() {
    let e = analyse_point(Method::Hurwitz, 1, 0.1, 0.0).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::NoResult, "{e}");
    assert!(matches!(e, Error::NoFlutter { p2: 0.1, .. }), "{e}");
}
