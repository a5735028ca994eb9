//! Determinants: Bareiss = Berkowitz = Laplace, characteristic polynomials, leading minors, and
//! reading matrices from text.

use crate::common::arb_matrix;
use hopf_poly::{Error, Poly, PolyMatrix};
use proptest::prelude::*;

fn m(text: &str) -> PolyMatrix {
    PolyMatrix::parse_text(text, &[]).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn three_determinants_agree(
        a in (1usize..=5).prop_flat_map(|n| arb_matrix(n, if n <= 3 { 3 } else { 2 }))
    ) {
        let laplace = a.det_laplace().unwrap();
        prop_assert_eq!(&a.det_bareiss().unwrap(), &laplace);
        prop_assert_eq!(&a.det_berkowitz().unwrap(), &laplace);
        let minors = a.leading_principal_minors().unwrap();
        for (k, minor) in minors.iter().enumerate() {
            prop_assert_eq!(minor, &a.leading(k + 1).det_laplace().unwrap());
        }
    }

    #[test]
    fn charpoly_is_det_of_x_minus_matrix(a in arb_matrix(3, 3)) {
        let c = a.charpoly_berkowitz().unwrap();
        let vars = a.vars().with_var("t");
        let t = Poly::var_in(&vars, vars.index_of("t").unwrap());
        let a = a.with_vars(&vars).unwrap();
        let shifted = PolyMatrix::from_fn(3, &vars, |r, k| {
            let e = -a.get(r, k);
            if r == k { &e + &t } else { e }
        });
        let det = shifted.det_bareiss().unwrap();
        let by_t = det.coefficients_in_var("t");
        prop_assert_eq!(by_t.len(), 4);
        for (k, coeff) in c.iter().enumerate() {
            prop_assert_eq!(coeff, &by_t[3 - k]);
        }
    }
}

#[test]
fn zero_pivots_are_handled() {
    let a = m("0, 1, 2\n1, 0, 3\n4, -3, 8");
    assert_eq!(a.det_bareiss().unwrap(), a.det_laplace().unwrap());
    assert_eq!(a.det_laplace().unwrap().to_plain(), "-2");
    let minors = a.leading_principal_minors().unwrap();
    let shown: Vec<String> = minors.iter().map(Poly::to_plain).collect();
    assert_eq!(shown, ["0", "-1", "-2"]);
    let singular = m("x, y\n2*x, 2*y");
    assert!(singular.det_bareiss().unwrap().is_zero());
    assert!(m("0, 0\n0, x").det_bareiss().unwrap().is_zero());
}

#[test]
fn matrix_text_format() {
    let a = m("# a comment\n a, b  # trailing\n\n c, d\n");
    assert_eq!(a.rows(), 2);
    assert_eq!(a.det_bareiss().unwrap(), Poly::parse("a*d - b*c").unwrap());
}

#[test]
fn matrix_text_errors() {
    let err = |t: &str| PolyMatrix::parse_text(t, &["lambda"]).unwrap_err();
    assert!(matches!(err("1, 2\n3"), Error::Parse { line: 2, .. }));
    assert!(matches!(
        err("1, 2\n3, 4\n5, 6"),
        Error::NotSquare { rows: 3, cols: 2 }
    ));
    assert_eq!(err("# nothing\n\n"), Error::EmptyMatrix);
    assert!(matches!(
        err("1, 2*lambda\n3, 4"),
        Error::Parse {
            line: 1,
            column: 6,
            ..
        }
    ));
    assert!(matches!(
        err("1, \n3, 4"),
        Error::Parse {
            line: 1,
            column: 4,
            ..
        }
    ));
    assert!(matches!(err("1, (2\n3, 4"), Error::Parse { line: 1, .. }));
}

mod random_bytes {
    use hopf_poly::PolyMatrix;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Any bytes, read as text: the matrix parser returns a matrix or an error, never panics.
        #[test]
        fn matrix_text_never_panics(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
            let text = String::from_utf8_lossy(&bytes);
            let _ = PolyMatrix::parse_text(&text, &["lambda"]);
        }

        /// Text made of the grammar's own characters, which reaches deeper into the parser.
        #[test]
        fn matrix_like_text_never_panics(text in "[0-9xy+*/^(), \\n-]{0,120}") {
            let _ = PolyMatrix::parse_text(&text, &["lambda"]);
        }
    }
}
