//! Fraction-free Bareiss elimination: determinants with exact division, and every leading
//! principal minor in one pass.

use num_rational::BigRational;

use crate::error::Result;
use crate::matrix::PolyMatrix;
use crate::poly::Poly;

/// One Bareiss step on rows `k+1..` with pivot row `k`:
/// `m[i][j] = (m[k][k] m[i][j] - m[i][k] m[k][j]) / previous_pivot`.
fn eliminate(m: &mut [Vec<Poly>], k: usize, previous_pivot: &Poly) -> Result<()> {
    let n = m.len();
    let (top, bottom) = m.split_at_mut(k + 1);
    let pivot_row = &top[k];
    for row in bottom.iter_mut() {
        for j in k + 1..n {
            let t = &pivot_row[k].checked_mul(&row[j])? - &row[k].checked_mul(&pivot_row[j])?;
            row[j] = t.div_exact(previous_pivot)?;
        }
        row[k] = row[k].zero();
    }
    debug_assert!(n > k);
    Ok(())
}

impl PolyMatrix {
    /// The determinant by fraction-free Bareiss elimination, exchanging rows when a pivot is
    /// zero. Every division is exact (the matrix is first scaled to integer coefficients).
    ///
    /// # Errors
    ///
    /// [`Error::NotSquare`](crate::Error::NotSquare) for a non-square matrix,
    /// [`Error::ExponentOverflow`](crate::Error::ExponentOverflow) when an intermediate degree
    /// would pass [`MAX_EXPONENT`](crate::MAX_EXPONENT).
    pub fn det_bareiss(&self) -> Result<Poly> {
        let n = self.require_square()?;
        let (scaled, l) = self.integer_scaled();
        let mut m = scaled.to_rows();
        let mut negate = false;
        let mut previous = Poly::constant_in(self.vars(), crate::poly::rational(1));
        for k in 0..n.saturating_sub(1) {
            if m[k][k].is_zero() {
                let Some(swap) = (k + 1..n).find(|&i| !m[i][k].is_zero()) else {
                    return Ok(previous.zero());
                };
                m.swap(k, swap);
                negate = !negate;
            }
            eliminate(&mut m, k, &previous)?;
            previous = m[k][k].clone();
        }
        let det = m[n - 1][n - 1].div_scalar(&power(&l, n))?;
        Ok(if negate { -det } else { det })
    }

    /// Every leading principal minor `D_1 .. D_n` (`D_k` = det of the top-left `k x k` block).
    ///
    /// Without row exchanges the `k`-th Bareiss pivot is `D_k`, so one pass gives them all.
    /// If some `D_k` vanishes the pass cannot go on; the remaining minors are then computed one
    /// by one with pivoting. Errors as [`PolyMatrix::det_bareiss`].
    pub fn leading_principal_minors(&self) -> Result<Vec<Poly>> {
        let n = self.require_square()?;
        let (scaled, l) = self.integer_scaled();
        let mut m = scaled.to_rows();
        let mut minors = Vec::with_capacity(n);
        let mut previous = Poly::constant_in(self.vars(), crate::poly::rational(1));
        for k in 0..n {
            minors.push(m[k][k].div_scalar(&power(&l, k + 1))?);
            if k + 1 == n {
                break;
            }
            if m[k][k].is_zero() {
                for size in k + 2..=n {
                    // The unscaled matrix: det_bareiss scales on its own.
                    minors.push(self.leading(size).det_bareiss()?);
                }
                break;
            }
            eliminate(&mut m, k, &previous)?;
            previous = m[k][k].clone();
        }
        Ok(minors)
    }
}

/// `l^k`.
fn power(l: &BigRational, k: usize) -> BigRational {
    num_traits::pow::pow(l.clone(), k)
}
