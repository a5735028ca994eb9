//! Shared test helpers: random polynomials and matrices, and the reusable ring-axiom check.

use hopf_poly::{ratio, Poly, PolyMatrix, VarMap};
use proptest::prelude::*;

/// The variables random polynomials are drawn over.
pub fn test_vars() -> VarMap {
    VarMap::new(&["x", "y", "z"])
}

/// A random polynomial in x, y, z with small rational coefficients and degrees up to 3.
pub fn arb_poly(max_terms: usize) -> impl Strategy<Value = Poly> {
    prop::collection::vec(
        ((-9i64..=9), (1i64..=4), prop::array::uniform3(0u16..=3)),
        0..=max_terms,
    )
    .prop_map(|terms| {
        let vars = test_vars();
        Poly::from_terms(
            &vars,
            terms
                .into_iter()
                .map(|(n, d, e)| (ratio(n, d), e.to_vec()))
                .collect(),
        )
    })
}

/// A random `n x n` matrix of small polynomials.
pub fn arb_matrix(n: usize, max_terms: usize) -> impl Strategy<Value = PolyMatrix> {
    prop::collection::vec(arb_poly(max_terms), n * n).prop_map(move |entries| {
        let rows = entries.chunks(n).map(<[Poly]>::to_vec).collect();
        PolyMatrix::from_rows(rows).expect("square by construction")
    })
}

/// Checks the commutative-ring laws on every pair and triple drawn from `elements`, and the
/// representation invariant of every result. Panics with the failing law.
pub fn check_ring_axioms(elements: &[Poly]) {
    let zero = elements[0].zero();
    let one = elements[0].one();
    let ok = |p: &Poly| p.check_invariants().expect("invariant");
    for a in elements {
        assert_eq!(&(a + &zero), a, "additive identity");
        assert_eq!(&(a * &one), a, "multiplicative identity");
        assert!((a + &(-a.clone())).is_zero(), "additive inverse");
        assert_eq!(-(-a.clone()), *a, "double negation");
        assert!((a * &zero).is_zero(), "zero annihilates");
        for b in elements {
            ok(&(a + b));
            ok(&(a * b));
            assert_eq!(a + b, b + a, "addition commutes");
            assert_eq!(a * b, b * a, "multiplication commutes");
            assert_eq!(
                &(a - b),
                &(a + &(-b.clone())),
                "subtraction is adding the negative"
            );
            for c in elements {
                assert_eq!((a + b) + c.clone(), a + &(b + c), "addition associates");
                assert_eq!(
                    (a * b) * c.clone(),
                    a * &(b * c),
                    "multiplication associates"
                );
                assert_eq!(a * &(b + c), (a * b) + (a * c), "distributivity");
            }
        }
    }
}
