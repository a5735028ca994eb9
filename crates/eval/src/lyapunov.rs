//! The first Lyapunov coefficient at a Hopf point of `x' = A x + B(x, x) / 2 + C(x, x, x) / 6 +
//! ...` by Kuznetsov's formula, and the normal-form prediction of the limit-cycle amplitude.
//!
//! With `A q = i omega q`, `A^T p = -i omega p`, `<q, q> = 1`, `<p, q> = 1` (`<u, v> = conj(u)^T v`):
//! `c1 = <p, C(q, q, conj q) + B(conj q, h20) - 2 B(q, A^-1 B(q, conj q))> / 2`,
//! `h20 = (2 i omega I - A)^-1 B(q, q)`, the normal form is `z' = i omega z + c1 z |z|^2` and
//! `l1 = Re(c1) / omega` (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., Eq. 3.20).

use nalgebra::{Complex, DMatrix, DVector};

use crate::error::{Error, Result};

/// The symmetric multilinear forms of a system at its equilibrium: `B(x, y)`, the second
/// derivative of the right-hand side, and `C(x, y, z)`, the third, applied to complex vectors.
pub trait Trilinear {
    /// `B(x, y)`; `None` where the system has no quadratic terms (the default).
    fn bilinear(&self, _x: &[Complex<f64>], _y: &[Complex<f64>]) -> Option<Vec<Complex<f64>>> {
        None
    }

    /// The sizes `(|B|, |C|)` of the second and third derivative tensors (Frobenius norms), on
    /// which `l1`'s degeneracy is judged; `None` (the default) judges it by the size of
    /// `c1`'s own terms.
    fn magnitudes(&self) -> Option<(f64, f64)> {
        None
    }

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
    /// `c1` of Kuznetsov's formula (the module's header).
    pub c1: Complex<f64>,
    /// `l1 = Re(c1) / omega`; negative means supercritical (a stable limit cycle).
    pub l1: f64,
    /// The scale `c1` is judged on: `|p| (|C| + |B|^2 / omega) / 2` where the forms give their
    /// sizes ([`Trilinear::magnitudes`]), which rounding cannot fake when every term vanishes;
    /// otherwise the sum of the magnitudes of the real parts of `c1`'s terms. `l1` is zero to
    /// rounding (a degenerate Hopf point) where `|Re c1|` is below `1e-8` of it.
    pub c1_scale: f64,
}

/// `m^-1 v` for a complex matrix, or `NoConvergence` where `m` is singular.
pub(crate) fn solve(m: DMatrix<Complex<f64>>, v: Vec<Complex<f64>>) -> Result<Vec<Complex<f64>>> {
    let x = m
        .lu()
        .solve(&DVector::from_vec(v))
        .ok_or(Error::NoConvergence(
            "a singular matrix in Kuznetsov's formula",
        ))?;
    Ok(x.iter().copied().collect())
}

/// A unit null vector of a square complex matrix (right singular vector of the smallest
/// singular value).
pub(crate) fn null_vector(m: &DMatrix<Complex<f64>>) -> Result<DVector<Complex<f64>>> {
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
    /// The normal form at a Hopf point of `x' = A x + B(x, x) / 2 + C(x, x, x) / 6`; the
    /// crossing pair is the one whose real part is closest to zero.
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
        let project =
            |v: &[Complex<f64>]| -> Complex<f64> { left.iter().zip(v).map(|(l, x)| l * x).sum() };
        let mut terms = vec![project(&cubic.trilinear(&q, &q, &q_conj))];
        if let Some(b_q_qbar) = cubic.bilinear(&q, &q_conj) {
            let complex_a = a.map(|x| Complex::new(x, 0.0));
            let h11 = solve(complex_a.clone(), b_q_qbar)?;
            let b_q_h11 = cubic.bilinear(&q, &h11).ok_or(Error::NoComplexPair)?;
            terms.push(-2.0 * project(&b_q_h11));
            let b_q_q = cubic.bilinear(&q, &q).ok_or(Error::NoComplexPair)?;
            let two_i_omega = DMatrix::from_fn(n, n, |r, c| {
                let diagonal = if r == c {
                    Complex::new(0.0, 2.0 * omega)
                } else {
                    Complex::new(0.0, 0.0)
                };
                diagonal - complex_a[(r, c)]
            });
            let h20 = solve(two_i_omega, b_q_q)?;
            let b_qbar_h20 = cubic.bilinear(&q_conj, &h20).ok_or(Error::NoComplexPair)?;
            terms.push(project(&b_qbar_h20));
        }
        let c1: Complex<f64> = terms.iter().sum::<Complex<f64>>() / 2.0;
        let c1_scale = match cubic.magnitudes() {
            Some((b, c)) => left.norm() * (c + b * b / omega) / 2.0,
            None => terms.iter().map(|t| t.re.abs()).sum::<f64>() / 2.0,
        };
        Ok(HopfNormalForm {
            omega,
            right,
            left,
            c1,
            l1: c1.re / omega,
            c1_scale,
        })
    }

    /// Whether `l1` vanishes to rounding (`|Re c1|` within `1e-8` of [`HopfNormalForm::c1_scale`]).
    pub fn is_degenerate(&self) -> bool {
        self.c1.re.abs() <= 1e-8 * self.c1_scale || !self.l1.is_finite()
    }

    /// Predicted amplitude of state component `k` on the limit cycle at `mu` past the Hopf point
    /// (the distance of the parameter from its critical value):
    /// `2 |z| |q_k|` with `|z|^2 = -alpha' mu / Re(c1)`; `None` where no cycle exists.
    pub fn amplitude(&self, alpha_prime: f64, mu: f64, k: usize) -> Option<f64> {
        let z2 = -alpha_prime * mu / self.c1.re;
        (z2 > 0.0).then(|| 2.0 * z2.sqrt() * self.right[k].norm())
    }
}

/// How the first Lyapunov coefficient classifies a Hopf point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HopfKind {
    /// `l1 < 0`: a stable limit cycle is born on the unstable side.
    Supercritical,
    /// `l1 > 0`: an unstable limit cycle exists on the stable side.
    Subcritical,
    /// `l1 = 0` to rounding (or `alpha = 0`): higher-order terms decide.
    Degenerate,
}

impl HopfKind {
    /// The kind of a Hopf point with normal form `nf` crossing at speed `alpha`.
    pub fn of(nf: &HopfNormalForm, alpha: f64) -> HopfKind {
        if nf.is_degenerate() || alpha == 0.0 {
            HopfKind::Degenerate
        } else if nf.l1 < 0.0 {
            HopfKind::Supercritical
        } else {
            HopfKind::Subcritical
        }
    }

    /// `supercritical`, `subcritical` or `degenerate`.
    pub fn name(self) -> &'static str {
        match self {
            HopfKind::Supercritical => "supercritical",
            HopfKind::Subcritical => "subcritical",
            HopfKind::Degenerate => "degenerate",
        }
    }
}
