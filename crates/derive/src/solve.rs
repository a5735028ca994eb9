//! Closed-form solutions of polynomial equations that are linear in the square of a variable.

use hopf_poly::Poly;

use crate::error::{Error, Result};

/// Solves `f = 0` for `var^2` when `f = c0 + c2 var^2` (no odd powers): `var^2 = -c0 / c2`,
/// which must be a polynomial.
///
/// ```
/// let f = hopf_poly::Poly::parse("4*x^2 - 8*y").unwrap();
/// assert_eq!(hopf_derive::solve_for_square(&f, "x").unwrap().to_plain(), "2*y");
/// ```
pub fn solve_for_square(f: &Poly, var: &str) -> Result<Poly> {
    let parts = f.coefficients_in_var(var);
    if parts.len() != 3 || !parts[1].is_zero() {
        return Err(Error::NotQuadraticIn {
            variable: var.to_string(),
            degree: parts.len().saturating_sub(1),
        });
    }
    (-&parts[0])
        .div_exact(&parts[2])
        .map_err(|_| Error::NotPolynomial {
            what: format!("{var}^2 = -c0/c2"),
        })
}
