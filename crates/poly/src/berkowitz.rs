//! Berkowitz's division-free algorithm: the characteristic polynomial, and from it the
//! determinant.

use num_traits::One;

use crate::error::Result;
use crate::matrix::PolyMatrix;
use crate::poly::Poly;

impl PolyMatrix {
    /// The coefficients `[c0, c1, ..., cn]` of `det(x I - M) = c0 x^n + c1 x^(n-1) + ... + cn`
    /// (`c0 = 1`), using only ring operations (no division).
    ///
    /// Works from the bottom-right corner up: with `M_k` the trailing block from row `k`,
    /// `M_k = [[a, R], [C, M_(k+1)]]`, the coefficient vector of `M_k` is a lower-triangular
    /// Toeplitz matrix with first column `(1, -a, -R C, -R M C, -R M^2 C, ...)` times that of
    /// `M_(k+1)`.
    ///
    /// # Errors
    ///
    /// [`Error::NotSquare`](crate::Error::NotSquare) for a non-square matrix,
    /// [`Error::ExponentOverflow`](crate::Error::ExponentOverflow) when an intermediate degree
    /// would pass [`MAX_EXPONENT`](crate::MAX_EXPONENT).
    pub fn charpoly_berkowitz(&self) -> Result<Vec<Poly>> {
        self.require_square()?;
        let (scaled, l) = self.integer_scaled();
        let coefficients = scaled.charpoly_berkowitz_raw()?;
        if l.is_one() {
            return Ok(coefficients);
        }
        // c_k(L M) = L^k c_k(M).
        let mut l_power = num_rational::BigRational::from_integer(1.into());
        let mut out = Vec::with_capacity(coefficients.len());
        for c in coefficients {
            out.push(c.div_scalar(&l_power)?);
            l_power *= &l;
        }
        Ok(out)
    }

    /// Berkowitz on the matrix as it is (no scaling).
    fn charpoly_berkowitz_raw(&self) -> Result<Vec<Poly>> {
        let n = self.rows();
        let one = Poly::constant_in(self.vars(), crate::poly::rational(1));
        let mut vector = vec![one.clone(), -self.get(n - 1, n - 1)];
        for k in (0..n - 1).rev() {
            let size = n - k;
            let a = self.get(k, k);
            // Toeplitz column: 1, -a, -R C, -R A C, ..., -R A^(size-2) C.
            let mut column = Vec::with_capacity(size + 1);
            column.push(one.clone());
            column.push(-a);
            let mut power_c: Vec<Poly> = (k + 1..n).map(|i| self.get(i, k).clone()).collect();
            for step in 0..size - 1 {
                let mut rc = one.zero();
                for (j, pc) in (k + 1..n).zip(&power_c) {
                    rc += &self.get(k, j).checked_mul(pc)?;
                }
                column.push(-rc);
                if step + 2 < size {
                    power_c = self.apply_trailing(k + 1, &power_c)?;
                }
            }
            let mut next = Vec::with_capacity(size + 1);
            for i in 0..=size {
                let mut acc = one.zero();
                for (j, v) in vector.iter().enumerate().take(i + 1) {
                    acc += &column[i - j].checked_mul(v)?;
                }
                next.push(acc);
            }
            vector = next;
        }
        Ok(vector)
    }

    /// The trailing block from row/column `start` applied to a vector.
    fn apply_trailing(&self, start: usize, v: &[Poly]) -> Result<Vec<Poly>> {
        let n = self.rows();
        (start..n)
            .map(|i| {
                let mut acc = Poly::zero_in(self.vars());
                for (j, x) in (start..n).zip(v) {
                    acc += &self.get(i, j).checked_mul(x)?;
                }
                Ok(acc)
            })
            .collect()
    }

    /// The determinant by Berkowitz: `(-1)^n` times the constant coefficient of `det(x I - M)`.
    /// Errors as [`PolyMatrix::charpoly_berkowitz`].
    pub fn det_berkowitz(&self) -> Result<Poly> {
        let n = self.require_square()?;
        let c = self.charpoly_berkowitz()?;
        Ok(if n % 2 == 0 { c[n].clone() } else { -&c[n] })
    }
}
