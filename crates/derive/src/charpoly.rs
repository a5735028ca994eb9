//! The characteristic polynomial `det(lambda I - A) = a0 lambda^n + a1 lambda^(n-1) + ... + an`.

use hopf_poly::{Poly, PolyMatrix};

use crate::error::{Error, Result};

/// The name of the characteristic polynomial's variable; a matrix may not use it.
pub const LAMBDA: &str = "lambda";

/// The coefficients `a0 .. an` of `det(lambda I - A)` (`a0 = 1`) of a square polynomial matrix.
///
/// Computed division-free by Berkowitz's algorithm; `Err(ReservedVariable)` if `A` uses `lambda`.
pub fn characteristic_coefficients(a: &PolyMatrix) -> Result<Vec<Poly>> {
    a.require_square()?;
    if a.vars().index_of(LAMBDA).is_some() {
        return Err(Error::ReservedVariable(LAMBDA.to_string()));
    }
    Ok(a.charpoly_berkowitz()?)
}
