//! The Hurwitz analysis of a characteristic polynomial given directly (as control engineers
//! have it, from a transfer function's denominator), rather than of a matrix.

use hopf_poly::Poly;

use crate::error::{Error, Result};
use crate::{hopf_conditions, hurwitz_minors, Algorithm, HurwitzAnalysis, MAX_MATRIX_SIZE};

/// Coefficients, Hurwitz minors and Liu's conditions of `p`, a polynomial in the variable
/// `var` whose coefficients are polynomials in the others: `p` is divided by its leading
/// coefficient in `var` (which must be a non-zero number), so `a0 = 1`. The minors are the
/// leading principal minors of the Hurwitz matrix by Bareiss (`route` is
/// [`Algorithm::Bareiss`]).
///
/// # Errors
///
/// [`Error::NotCharacteristic`] when `p` has degree 0 in `var`, a degree above
/// [`MAX_MATRIX_SIZE`], or a leading coefficient that is not a number; errors of the minors'
/// elimination otherwise.
///
/// ```
/// use hopf_derive::analyse_polynomial;
/// use hopf_poly::Poly;
/// let p = Poly::parse("2*lambda^3 + 2*a*lambda^2 + 2*b*lambda + 2*c").unwrap();
/// let analysis = analyse_polynomial(&p, "lambda").unwrap();
/// assert_eq!(analysis.coefficients[1].to_plain(), "a");
/// // Delta_2 = a b - c must vanish for a Hopf pair.
/// assert_eq!(analysis.hopf.unwrap().zero.to_plain(), "a*b - c");
/// assert!(analyse_polynomial(&Poly::parse("a*lambda^2 + 1").unwrap(), "lambda").is_err());
/// ```
pub fn analyse_polynomial(p: &Poly, var: &str) -> Result<HurwitzAnalysis> {
    let not_characteristic = |reason: String| Error::NotCharacteristic {
        variable: var.to_string(),
        reason,
    };
    let n = p.degree_in(var) as usize;
    if n == 0 {
        return Err(not_characteristic(format!(
            "its degree in `{var}` is 0 (no `{var}` occurs)"
        )));
    }
    if n > MAX_MATRIX_SIZE {
        return Err(not_characteristic(format!(
            "its degree {n} is above the {MAX_MATRIX_SIZE} this analysis takes"
        )));
    }
    let descending: Vec<Poly> = p.coefficients_in_var(var).into_iter().rev().collect();
    let Some(lead) = descending[0].constant_value() else {
        return Err(not_characteristic(format!(
            "its leading coefficient `{}` is not a number (divide by it, or write the polynomial with a constant leading coefficient)",
            descending[0]
        )));
    };
    let coefficients = descending
        .iter()
        .map(|c| c.div_scalar(&lead))
        .collect::<hopf_poly::Result<Vec<Poly>>>()?;
    let minors = hurwitz_minors(&coefficients)?;
    Ok(HurwitzAnalysis {
        hopf: hopf_conditions(&coefficients, &minors),
        coefficients,
        minors,
        route: Algorithm::Bareiss,
    })
}
