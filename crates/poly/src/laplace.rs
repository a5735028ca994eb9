//! Laplace (cofactor) expansion: the slow, obviously correct determinant kept as a test oracle.

use crate::error::Result;
use crate::matrix::PolyMatrix;
use crate::poly::Poly;

impl PolyMatrix {
    /// The determinant by cofactor expansion along the first row (exponential time; use it to
    /// check the fast methods on small matrices). Errors as
    /// [`PolyMatrix::det_bareiss`].
    pub fn det_laplace(&self) -> Result<Poly> {
        let n = self.require_square()?;
        if n == 1 {
            return Ok(self.get(0, 0).clone());
        }
        let mut det = Poly::zero_in(self.vars());
        for c in 0..n {
            let entry = self.get(0, c);
            if entry.is_zero() {
                continue;
            }
            let term = entry.checked_mul(&self.minor_matrix(0, c).det_laplace()?)?;
            det = if c % 2 == 0 {
                &det + &term
            } else {
                &det - &term
            };
        }
        Ok(det)
    }
}
