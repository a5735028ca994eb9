//! The first Lyapunov coefficient at a Hopf point of `x' = A x + C(x, x, x) / 6 + ...`
//! (Kuznetsov's formula with vanishing quadratic terms) and the normal-form prediction of the
//! limit-cycle amplitude.

use nalgebra::{Complex, DMatrix, DVector};

use crate::error::{Error, Result};

/// The symmetric trilinear form `C(x, y, z)` of a system's cubic terms: the third derivative of
/// the right-hand side at the equilibrium, applied to three complex vectors.
pub trait Trilinear {
    /// `C(x, y, z)`.
    fn trilinear(
        &self,
        x: &[Complex<f64>],
        y: &[Complex<f64>],
        z: &[Complex<f64>],
    ) -> Vec<Complex<f64>>;
}

/// The Hopf normal form `z' = (i omega + alpha' mu) z + c1 z |z|^2` at a Hopf point.
#[derive(Clone, Debug)]
pub struct HopfNormalForm {
    /// The crossing frequency omega (dimensionless, per tau).
    pub omega: f64,
    /// Right eigenvector `q`, `A q = i omega q`.
    pub right: DVector<Complex<f64>>,
    /// Left eigenvector `p^*` (a row), `p^* A = i omega p^*`, normalised so that `p^* q = 1`.
    pub left: DVector<Complex<f64>>,
    /// `c1 = <p, C(q, q, conj q)> / 2`.
    pub c1: Complex<f64>,
    /// `l1 = Re(c1) / omega`; negative means supercritical (a stable limit cycle).
    pub l1: f64,
}

/// A unit null vector of a square complex matrix (right singular vector of the smallest
/// singular value).
fn null_vector(m: &DMatrix<Complex<f64>>) -> Result<DVector<Complex<f64>>> {
    let svd = m.clone().svd(true, true);
    let v_t = svd.v_t.ok_or(Error::NoConvergence("SVD"))?;
    let (k, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .ok_or(Error::NoConvergence("SVD"))?;
    Ok(v_t.row(k).transpose().map(|z| z.conj()))
}

impl HopfNormalForm {
    /// The normal form at a Hopf point of `x' = A x + cubic(x)`; the crossing pair is the one
    /// whose real part is closest to zero.
    pub fn at(a: &DMatrix<f64>, cubic: &impl Trilinear) -> Result<HopfNormalForm> {
        if !a.iter().all(|x| x.is_finite()) {
            return Err(Error::NoComplexPair);
        }
        let eigen = a.complex_eigenvalues();
        let crossing = eigen
            .iter()
            .filter(|z| z.im > 0.0)
            .min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()))
            .ok_or(Error::NoComplexPair)?;
        let omega = crossing.im;
        let n = a.nrows();
        let shifted = DMatrix::from_fn(n, n, |r, c| {
            let v = Complex::new(a[(r, c)], 0.0);
            if r == c {
                v - Complex::new(0.0, omega)
            } else {
                v
            }
        });
        let right = null_vector(&shifted)?;
        let left = null_vector(&shifted.transpose())?;
        let scale: Complex<f64> = left.iter().zip(right.iter()).map(|(l, r)| l * r).sum();
        let left = left.map(|l| l / scale);
        let q: Vec<Complex<f64>> = right.iter().copied().collect();
        let q_conj: Vec<Complex<f64>> = q.iter().map(|z| z.conj()).collect();
        let c = cubic.trilinear(&q, &q, &q_conj);
        let g21: Complex<f64> = left.iter().zip(&c).map(|(l, x)| l * x).sum();
        let c1 = g21 / 2.0;
        Ok(HopfNormalForm {
            omega,
            right,
            left,
            c1,
            l1: c1.re / omega,
        })
    }

    /// Predicted amplitude of state component `k` on the limit cycle at `mu` past the Hopf point
    /// (the distance of the parameter from its critical value):
    /// `2 |z| |q_k|` with `|z|^2 = -alpha' mu / Re(c1)`; `None` where no cycle exists.
    pub fn amplitude(&self, alpha_prime: f64, mu: f64, k: usize) -> Option<f64> {
        let z2 = -alpha_prime * mu / self.c1.re;
        (z2 > 0.0).then(|| 2.0 * z2.sqrt() * self.right[k].norm())
    }
}
