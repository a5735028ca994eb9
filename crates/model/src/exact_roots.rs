//! The real roots of a polynomial in one parameter whose coefficients are exact polynomials in
//! the others (`Delta_(n-1)` of an exact model), at given `f64` values of those others: the
//! coefficients are computed exactly (every `f64` is a rational), each distinct root is isolated
//! by `hopf_poly`'s real root isolation and rounded correctly to an `f64`, so that every digit of
//! a printed root is certain. Roots of even multiplicity, which no sign change shows, are found
//! too and flagged.

use hopf_poly::{BigRational, Poly, UniPoly};
use num_traits::Zero;

/// A univariate polynomial with exact rational coefficients.
#[derive(Clone, Debug)]
pub(crate) struct ExactPolynomial {
    polynomial: UniPoly,
}

/// One real root: its value and whether the sign changes across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ExactRoot {
    /// The root, correctly rounded to `f64`.
    pub value: f64,
    /// `false` for a root of even multiplicity (no crossing of the sign).
    pub sign_change: bool,
}

impl ExactPolynomial {
    /// `sum parts[k] mu^k` with every other variable at `values` (by name; a variable not named
    /// is 0); `None` where a value is not finite.
    pub(crate) fn new(parts: &[Poly], values: &[(&str, f64)]) -> Option<ExactPolynomial> {
        let coefficients = parts
            .iter()
            .map(|part| exact_value(part, values))
            .collect::<Option<Vec<BigRational>>>()?;
        Some(ExactPolynomial {
            polynomial: UniPoly::new(coefficients),
        })
    }

    /// Whether every coefficient is zero (the polynomial vanishes identically).
    pub(crate) fn is_zero(&self) -> bool {
        self.polynomial.is_zero()
    }

    /// Every distinct real root in `(lo, hi]`, increasing ([`UniPoly::real_roots_in`]); the
    /// multiplicity is odd where the polynomial changes sign. Nothing for bounds that are not
    /// finite or not in order.
    pub(crate) fn roots(&self, lo: f64, hi: f64) -> Vec<ExactRoot> {
        let (Some(a), Some(b)) = (BigRational::from_float(lo), BigRational::from_float(hi)) else {
            return Vec::new();
        };
        self.polynomial
            .real_roots_in(&a, &b)
            .into_iter()
            .filter(|r| r.exact() != Some(&a))
            .map(|r| ExactRoot {
                value: r.to_f64(),
                sign_change: r.multiplicity() % 2 == 1,
            })
            .collect()
    }
}

/// The exact value of `p` with its variables at `values` (by name; a variable not named must
/// not occur in `p`); `None` where one does, or a value is not finite.
pub(crate) fn exact_value(p: &Poly, values: &[(&str, f64)]) -> Option<BigRational> {
    let degrees = p.degrees();
    let point: Option<Vec<BigRational>> = p
        .vars()
        .names()
        .iter()
        .zip(&degrees)
        .map(
            |(name, &degree)| match values.iter().find(|(n, _)| n == name) {
                Some((_, v)) => BigRational::from_float(*v),
                None if degree == 0 => Some(BigRational::zero()),
                None => None,
            },
        )
        .collect();
    p.eval_exact(&point?).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use hopf_poly::VarMap;

    fn univariate(roots: &[(i64, i64)]) -> ExactPolynomial {
        // prod (mu - p/q)
        let roots: Vec<BigRational> = roots
            .iter()
            .map(|&(p, q)| BigRational::new(p.into(), q.into()))
            .collect();
        ExactPolynomial {
            polynomial: UniPoly::from_roots(&roots),
        }
    }

    #[test]
    fn twenty_clustered_roots_come_out_to_the_last_place() {
        // prod_(k=1..20) (mu - k/1000): the roots are k/1000, rounded to f64.
        let roots: Vec<(i64, i64)> = (1..=20).map(|k| (k, 1000)).collect();
        let found = univariate(&roots).roots(0.0, 0.5);
        assert_eq!(found.len(), 20);
        for (k, r) in found.iter().enumerate() {
            let exact = (k + 1) as f64 / 1000.0;
            assert!(
                (r.value - exact).abs() <= 2.0 * f64::EPSILON * exact,
                "{r:?}"
            );
            assert!(r.sign_change);
        }
    }

    #[test]
    fn a_double_root_is_found_without_a_sign_change() {
        // (mu - 1)^2 (mu - 3): a double root at 1, a simple one at 3.
        let found = univariate(&[(1, 1), (1, 1), (3, 1)]).roots(0.0, 10.0);
        assert_eq!(found.len(), 2, "{found:?}");
        assert_eq!(found[0].value, 1.0);
        assert!(!found[0].sign_change);
        assert_eq!(found[1].value, 3.0);
    }

    #[test]
    fn coefficients_are_exact_in_the_other_variables() {
        let vars = VarMap::new(&["a", "b"]);
        let p = Poly::parse_in("a*b - 3", &vars).unwrap();
        let parts = p.coefficients_in_var("b");
        let e = ExactPolynomial::new(&parts, &[("a", 0.1)]).unwrap();
        // 0.1 b - 3 = 0 at b = 3 / 0.1 (the f64 0.1, exactly).
        let r = e.roots(0.0, 100.0);
        assert_eq!(r.len(), 1);
        assert!((r[0].value - 30.0).abs() < 1e-13);
    }
}
