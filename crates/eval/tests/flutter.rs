//! Every flutter method agrees; the bialternate determinant is prod (lambda_i + lambda_j); a
//! neutral saddle is not taken for a Hopf point.

use hopf_derive::{characteristic_coefficients, hurwitz_minors, PanelModel};
use hopf_eval::bialternate::bialternate_determinant;
use hopf_eval::flutter::{
    bialternate, eigen_brent, eigen_scan, theorem2_holds, ClosedFormSolver, HurwitzSolver,
    LinearJacobian,
};
use hopf_poly::PolyMatrix;
use nalgebra::DMatrix;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Every method against eigen-Brent at one point, to 1e-9 relative in p1_cr and omega.
fn assert_methods_agree(modes: usize, p2: f64, r_t: f64) {
    let model = PanelModel::new(modes).unwrap();
    let j = LinearJacobian::new(&model.jacobian(), p2, r_t).unwrap();
    let brent = eigen_brent(&j).unwrap();
    let hurwitz = HurwitzSolver::new(modes).unwrap().solve(p2, r_t).unwrap();
    let mut others = vec![
        ("scan", eigen_scan(&j).unwrap()),
        ("bialternate", bialternate(&j).unwrap()),
        ("hurwitz", hurwitz),
    ];
    if modes == 2 {
        others.push(("closed form", ClosedFormSolver.solve(p2, r_t).unwrap()));
    }
    for (name, point) in others {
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

/// Eigenvalues +-2 (a neutral saddle), -1, -3: Delta_3 = prod (l_i + l_j) = 0, but a4 < 0.
#[test]
fn a_neutral_saddle_is_not_a_hopf_point() {
    let m =
        PolyMatrix::parse_text("2, 1, 0, 0\n0, -2, 1, 0\n0, 0, -1, 1\n0, 0, 0, -3", &[]).unwrap();
    let a = characteristic_coefficients(&m).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    assert!(d[2].is_zero(), "Delta_3 vanishes: {}", d[2]);
    let value = |p: &hopf_poly::Poly| hopf_poly::rational_to_f64(&p.constant_value().unwrap());
    let a_values: Vec<f64> = a[1..].iter().map(value).collect();
    let d_values: Vec<f64> = d[..2].iter().map(value).collect();
    assert!(!theorem2_holds(&a_values, &d_values));
    // A true Hopf point passes: eigenvalues +-i, -1, -3.
    let m =
        PolyMatrix::parse_text("0, 1, 0, 0\n-1, 0, 1, 0\n0, 0, -1, 1\n0, 0, 0, -3", &[]).unwrap();
    let a = characteristic_coefficients(&m).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    assert!(d[2].is_zero());
    let a_values: Vec<f64> = a[1..].iter().map(value).collect();
    let d_values: Vec<f64> = d[..2].iter().map(value).collect();
    assert!(theorem2_holds(&a_values, &d_values));
}
