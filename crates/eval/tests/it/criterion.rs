//! The generic numeric layer on families with known Hopf points: Liu's criterion on compiled
//! minors against the eigenvalue and bialternate baselines; a neutral saddle is not taken for a
//! Hopf point; every real root of a univariate polynomial; the bialternate determinant.

use hopf_derive::{analyse, Algorithm};
use hopf_eval::{
    bialternate, bialternate_product::bialternate_determinant, eigen_brent, eigen_scan, real_roots,
    CriterionSolver, Error, LinearFamily, SearchRange,
};
use hopf_poly::PolyMatrix;
use nalgebra::DMatrix;

const RANGE: SearchRange = SearchRange {
    parameter: "mu",
    limit: 1.0e4,
};

/// `[[mu - 1, 1], [s, 0]]` with stable blocks -1 and -3 (and a coupling): trace mu - 1,
/// determinant -s. For s = -w^2 the block has the pair `+-i w` at mu = 1 (a Hopf point); for
/// s = 3 + mu its roots are real with sum 0 at mu = 1 (a neutral saddle, `+-2`).
fn family(s: &str) -> PolyMatrix {
    let text = format!("mu - 1, 1, 0, 0\n{s}, 0, 1/2, 0\n0, 0, -1, 1\n0, 0, 0, -3");
    PolyMatrix::parse_text(&text, &["lambda"]).unwrap()
}

fn criterion(m: &PolyMatrix) -> CriterionSolver {
    let h = analyse(m, Algorithm::Auto).unwrap();
    CriterionSolver::new(&h.coefficients, &h.minors, "mu", &[], &[]).unwrap()
}

#[test]
fn criterion_and_baselines_find_the_known_hopf_point() {
    let m = family("-4");
    let p = criterion(&m).first_hopf_point(&[], 100.0).unwrap();
    assert!((p.mu - 1.0).abs() < 1e-12, "mu = {}", p.mu);
    assert!((p.omega - 2.0).abs() < 1e-12, "omega = {}", p.omega);
    let f = LinearFamily::new(&m, "mu", &[]).unwrap();
    for (name, q) in [
        ("eigen-brent", eigen_brent(&f, RANGE).unwrap()),
        ("eigen scan", eigen_scan(&f, 0.25, RANGE).unwrap()),
        ("bialternate", bialternate(&f, RANGE).unwrap()),
    ] {
        assert!((q.mu - 1.0).abs() < 1e-9, "{name}: mu = {}", q.mu);
        assert!((q.omega - 2.0).abs() < 1e-6, "{name}: omega = {}", q.omega);
    }
}

#[test]
fn a_neutral_saddle_is_not_a_hopf_point() {
    let mut s = criterion(&family("3 + mu"));
    let e = s.first_hopf_point(&[], 100.0).unwrap_err();
    assert!(matches!(e, Error::NoHopfPoint { .. }), "{e}");
    // Delta_3 = 0 at mu = 1 (two real roots with sum 0), but a4 < 0 there.
    assert!(s.hopf_points(&[], 0.0, 100.0).unwrap().is_empty());
}

#[test]
fn a_failing_parameter_free_condition_says_the_criterion_does_not_apply() {
    // Triangular with eigenvalues 1, -2, -3 whatever mu is: a3 = -6 for every mu, so no mu
    // can give a Hopf point (every a_i > 0 is necessary there).
    let m = PolyMatrix::parse_text("1, mu, 0\n0, -2, 1\n0, 0, -3", &[]).unwrap();
    let mut s = criterion(&m);
    match s.first_hopf_point(&[], 100.0) {
        Err(Error::CriterionDoesNotApply {
            condition, value, ..
        }) => {
            assert_eq!(condition, "a3");
            assert_eq!(value, -6.0);
        }
        other => panic!("expected CriterionDoesNotApply, got {other:?}"),
    }
}

#[test]
fn real_roots_finds_close_and_distant_roots() {
    // (x - 1)(x - 1.001)(x - 50)(x^2 + 1), expanded here by convolution.
    let mut c = vec![1.0];
    for factor in [
        [-1.0, 1.0, 0.0],
        [-1.001, 1.0, 0.0],
        [-50.0, 1.0, 0.0],
        [1.0, 0.0, 1.0],
    ] {
        let mut next = vec![0.0; c.len() + 2];
        for (i, a) in c.iter().enumerate() {
            for (j, b) in factor.iter().enumerate() {
                next[i + j] += a * b;
            }
        }
        c = next;
    }
    let roots = real_roots(&c, 0.0, 100.0, 1e-14);
    assert_eq!(roots.len(), 3, "{roots:?}");
    for (r, e) in roots.iter().zip([1.0, 1.001, 50.0]) {
        assert!((r - e).abs() < 1e-9, "{r} vs {e}");
    }
    assert!(real_roots(&c, 2.0, 40.0, 1e-14).is_empty());
    assert!(real_roots(&[0.0, 0.0], 0.0, 1.0, 1e-14).is_empty());
}

#[test]
fn linear_family_refuses_a_nonlinear_parameter() {
    let m = PolyMatrix::parse_text("mu^2, 1\n-1, 0", &[]).unwrap();
    assert!(matches!(
        LinearFamily::new(&m, "mu", &[]),
        Err(Error::NotLinear { degree: 2, .. })
    ));
}

#[test]
fn bialternate_determinant_is_the_product_of_pairwise_sums() {
    let a = DMatrix::from_row_slice(
        4,
        4,
        &[
            -1.0, 2.0, 0.5, 0.0, //
            -3.0, -0.5, 1.0, 2.0, //
            0.0, 1.5, -2.0, 1.0, //
            1.0, 0.0, -1.0, -0.3,
        ],
    );
    let ev = a.complex_eigenvalues();
    let mut product = nalgebra::Complex::new(1.0, 0.0);
    for i in 0..4 {
        for j in i + 1..4 {
            product *= ev[i] + ev[j];
        }
    }
    let det = bialternate_determinant(&a);
    assert!(
        (det - product.re).abs() < 1e-9 * product.re.abs(),
        "{det} vs {product}"
    );
    assert!(product.im.abs() < 1e-9);
}
