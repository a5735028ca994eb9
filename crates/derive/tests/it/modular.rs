//! The multi-modular Hurwitz minors against the Bareiss oracle.

use hopf_derive::{characteristic_coefficients, hurwitz_minors, hurwitz_minors_modular};
use hopf_poly::PolyMatrix;

#[test]
fn modular_minors_equal_bareiss_on_a_general_matrix() {
    let m = PolyMatrix::parse_text("x, 1, 0\n-y, 2*x - 1/3, z\n3, y^2, -z + x", &[]).unwrap();
    let a = characteristic_coefficients(&m).unwrap();
    assert_eq!(
        hurwitz_minors_modular(&a, &[]).unwrap().unwrap(),
        hurwitz_minors(&a).unwrap()
    );
}

#[test]
fn derive_routes_agree_and_auto_picks_modular_for_larger_matrices() {
    use hopf_derive::{derive, Algorithm, Homogeneity};
    let m = PolyMatrix::parse_text(
        "0, 1, 0, 0\n0, 0, 1, 0\n0, 0, 0, 1\n-k*s^4, -c*s^3, -b*s^2, -a*s",
        &[],
    )
    .unwrap();
    let bareiss = derive(&m, Algorithm::Bareiss, None).unwrap();
    let modular = derive(&m, Algorithm::Modular, None).unwrap();
    assert_eq!(modular.route, Algorithm::Modular);
    assert_eq!(bareiss.route, Algorithm::Bareiss);
    assert_eq!(modular.minors, bareiss.minors);
    // The companion matrix's minors have a few terms each: the cost model keeps it on Bareiss.
    assert_eq!(
        derive(&m, Algorithm::Auto, None).unwrap().route,
        Algorithm::Bareiss
    );
    // A dense 5x5 matrix linear in three parameters: Delta_4 may have thousands of terms.
    let rows: Vec<String> = (0..5)
        .map(|r| {
            (0..5)
                .map(|c| {
                    let (u, v) = ((3 * r * r + 5 * c + r * c) % 13, (r + c * c) % 7);
                    format!("{u} - 6 + {}*x - {}*y + z/{}", v + 1, u % 5 + 1, r + c + 1)
                })
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    let dense = PolyMatrix::parse_text(&rows.join("\n"), &[]).unwrap();
    let auto = derive(&dense, Algorithm::Auto, None).unwrap();
    assert_eq!(auto.route, Algorithm::Modular);
    assert_eq!(
        auto.minors,
        derive(&dense, Algorithm::Bareiss, None).unwrap().minors
    );
    // lambda I - A is homogeneous with s, lambda of weight 1 and a, b, c, k of weight 0.
    let h = Homogeneity::new("s", &[("s", 1), ("a", 0), ("b", 0), ("c", 0), ("k", 0)], 1);
    let light = derive(&m, Algorithm::Modular, Some(&h)).unwrap();
    assert_eq!(light.coefficients, bareiss.coefficients);
    assert_eq!(light.minors, bareiss.minors);
}

mod random_matrices {
    use super::*;
    use proptest::prelude::*;

    /// One entry `c0 + c1 x + c2 y + c3 x y + c4 x^2` as text, with denominators on any term
    /// (among them a prime above the small-prime limit of the scaling).
    /// The `size x size` matrix whose rows are the first `size^2` of `entries`, in order.
    fn square_matrix(size: usize, entries: &[String]) -> PolyMatrix {
        let text: Vec<String> = (0..size)
            .map(|r| entries[r * size..(r + 1) * size].join(", "))
            .collect();
        PolyMatrix::parse_text(&text.join("\n"), &[]).unwrap()
    }

    fn entry() -> impl Strategy<Value = String> {
        let coefficient = (
            -9i64..=9,
            prop::sample::select(vec![1i64, 2, 3, 7, 9, 1_000_003]),
        );
        prop::collection::vec(coefficient, 5).prop_map(|c| {
            let monomials = ["1", "x", "y", "x*y", "x^2"];
            c.iter()
                .zip(monomials)
                .map(|((n, d), m)| format!("({n}/{d})*{m}"))
                .collect::<Vec<_>>()
                .join(" + ")
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]

        /// Any degree weights bound the supports validly, so the result never depends on them.
        #[test]
        fn modular_minors_equal_bareiss(
            entries in prop::collection::vec(entry(), 9),
            weights in (0u32..5, 0u32..5),
        ) {
            let text: Vec<String> = entries.chunks(3).map(|row| row.join(", ")).collect();
            let m = PolyMatrix::parse_text(&text.join("\n"), &[]).unwrap();
            let a = characteristic_coefficients(&m).unwrap();
            let weights = [("x".to_string(), weights.0), ("y".to_string(), weights.1)];
            if let Some(fast) = hurwitz_minors_modular(&a, &weights).unwrap() {
                prop_assert_eq!(fast, hurwitz_minors(&a).unwrap());
            }
        }

        /// The Bareiss route of `derive` (the matrix times its common denominator, everything
        /// over the integers, each result divided by its power of that denominator) against
        /// the rational coefficients' own Hurwitz minors and Liu's conditions formed from
        /// them by rational products.
        #[test]
        fn the_integral_bareiss_route_equals_rational_arithmetic(
            size in 1usize..=4,
            entries in prop::collection::vec(entry(), 16),
        ) {
            use hopf_derive::{derive, hopf_conditions, Algorithm};
            let m = square_matrix(size, &entries);
            let a = characteristic_coefficients(&m).unwrap();
            let minors = hurwitz_minors(&a).unwrap();
            let d = derive(&m, Algorithm::Bareiss, None).unwrap();
            prop_assert_eq!(&d.coefficients, &a);
            prop_assert_eq!(&d.minors, &minors);
            let (ours, rational) = (d.hopf(), hopf_conditions(&a, &minors));
            prop_assert_eq!(ours.is_some(), rational.is_some());
            if let (Some(ours), Some(rational)) = (ours, rational) {
                prop_assert_eq!(ours.omega_squared, rational.omega_squared);
                prop_assert_eq!(ours.zero, rational.zero);
            }
        }

        /// `Delta_n = a_n Delta_(n-1)` and the Bareiss pass over the leading `n-1` block give
        /// the leading principal minors of the whole Hurwitz matrix.
        #[test]
        fn bareiss_minors_equal_the_whole_hurwitz_matrix_minors(
            size in 1usize..=4,
            entries in prop::collection::vec(entry(), 16),
        ) {
            let m = square_matrix(size, &entries);
            let a = characteristic_coefficients(&m).unwrap();
            let whole = hopf_derive::hurwitz_matrix(&a).leading_principal_minors().unwrap();
            prop_assert_eq!(hurwitz_minors(&a).unwrap(), whole);
        }
    }
}
