//! A matrix family `A(mu) = A0 + mu B`, linear in one parameter, in floating point, and the
//! conventional baselines that locate its first loss of stability in `mu > 0`: an eigenvalue
//! scan, eigenvalues with Brent's method, and the bialternate test function.

use hopf_poly::PolyMatrix;
use nalgebra::{Complex, DMatrix, Matrix4};

use crate::bialternate_product::bialternate_determinant;
use crate::eigen::numeric_matrix;
use crate::error::{Error, Result};
use crate::roots::{bisect, bracket_by_geometric_scan, bracket_by_scan, brent, SearchRange};

/// Relative tolerance of every root search.
pub const TOLERANCE: f64 = 1e-13;

/// A Hopf point of a one-parameter family: the parameter value and the crossing frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HopfPoint {
    /// The parameter at the crossing.
    pub mu: f64,
    /// The crossing frequency omega (imaginary part of the crossing pair).
    pub omega: f64,
}

/// `A0 + mu B`. Four-by-four families use nalgebra's fixed-size matrices, so the eigenvalue
/// baselines are as fast as nalgebra makes them.
#[derive(Clone, Debug)]
pub enum LinearFamily {
    /// Four by four.
    Four {
        /// `A(0)`.
        a0: Matrix4<f64>,
        /// `dA/dmu`.
        b: Matrix4<f64>,
    },
    /// Any size.
    Dynamic {
        /// `A(0)`.
        a0: DMatrix<f64>,
        /// `dA/dmu`.
        b: DMatrix<f64>,
    },
}

impl LinearFamily {
    /// The family of `matrix` in `parameter`, every other variable set by `values`;
    /// `Err(NotLinear)` if some entry is not linear in `parameter`.
    ///
    /// ```
    /// use hopf_eval::LinearFamily;
    /// let a = hopf_poly::PolyMatrix::parse_text("mu, 1\n-1, mu - c", &[]).unwrap();
    /// let f = LinearFamily::new(&a, "mu", &[("c", 0.0)]).unwrap();
    /// assert!((f.abscissa(-0.5) + 0.5).abs() < 1e-12);
    /// ```
    pub fn new(matrix: &PolyMatrix, parameter: &str, values: &[(&str, f64)]) -> Result<Self> {
        let degree = (0..matrix.rows())
            .flat_map(|r| (0..matrix.cols()).map(move |c| (r, c)))
            .map(|(r, c)| matrix.get(r, c).degree_in(parameter))
            .max()
            .unwrap_or(0);
        if degree > 1 {
            return Err(Error::NotLinear {
                parameter: parameter.to_string(),
                degree,
            });
        }
        let at = |mu: f64| {
            let mut all = vec![(parameter, mu)];
            all.extend_from_slice(values);
            numeric_matrix(matrix, &all)
        };
        let a0 = at(0.0)?;
        let b = &at(1.0)? - &a0;
        Ok(if a0.nrows() == 4 {
            LinearFamily::Four {
                a0: Matrix4::from_iterator(a0.iter().copied()),
                b: Matrix4::from_iterator(b.iter().copied()),
            }
        } else {
            LinearFamily::Dynamic { a0, b }
        })
    }

    /// `A(mu)` as a dynamic matrix.
    pub fn at(&self, mu: f64) -> DMatrix<f64> {
        match self {
            LinearFamily::Four { a0, b } => {
                DMatrix::from_iterator(4, 4, (a0 + b * mu).iter().copied())
            }
            LinearFamily::Dynamic { a0, b } => a0 + b * mu,
        }
    }

    /// The eigenvalues at `mu`; NaN where `A(mu)` has a non-finite entry (the eigenvalue
    /// iteration would not stop on it).
    pub fn eigenvalues(&self, mu: f64) -> Vec<Complex<f64>> {
        match self {
            LinearFamily::Four { a0, b } => {
                let a = a0 + b * mu;
                eigenvalues_of_finite(a.iter(), 4, || {
                    a.complex_eigenvalues().iter().copied().collect()
                })
            }
            LinearFamily::Dynamic { a0, b } => {
                let a = a0 + b * mu;
                eigenvalues_of_finite(a.iter(), a.nrows(), || {
                    a.complex_eigenvalues().iter().copied().collect()
                })
            }
        }
    }

    /// The largest real part of the eigenvalues at `mu`.
    pub fn abscissa(&self, mu: f64) -> f64 {
        self.eigenvalues(mu)
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The imaginary part of the eigenvalue closest to the imaginary axis (upper half plane).
    pub fn crossing_frequency(&self, mu: f64) -> f64 {
        self.eigenvalues(mu)
            .iter()
            .filter(|z| z.im >= 0.0)
            .min_by(|a, b| a.re.abs().total_cmp(&b.re.abs()))
            .map_or(f64::NAN, |z| z.im)
    }

    fn point(&self, mu: f64) -> HopfPoint {
        HopfPoint {
            mu,
            omega: self.crossing_frequency(mu),
        }
    }
}

/// `eigenvalues()` when every entry is finite, `n` NaNs otherwise.
fn eigenvalues_of_finite<'a>(
    mut entries: impl Iterator<Item = &'a f64>,
    n: usize,
    eigenvalues: impl FnOnce() -> Vec<Complex<f64>>,
) -> Vec<Complex<f64>> {
    if entries.all(|x| x.is_finite()) {
        eigenvalues()
    } else {
        vec![Complex::new(f64::NAN, f64::NAN); n]
    }
}

/// The eigenvalue baseline: scan `mu` with `step`, bisect on stability to 1e-12 relative.
pub fn eigen_scan(family: &LinearFamily, step: f64, range: SearchRange) -> Result<HopfPoint> {
    let stable = |mu: f64| Ok::<_, Error>(family.abscissa(mu) < 0.0);
    let bracket = bracket_by_scan(step, range, stable)?;
    Ok(family.point(bisect(bracket, 1e-12, stable)?))
}

/// Points an octave of the baselines' geometric bracket: stable windows down to about 9 %
/// relative width are found (a buckled panel's window can be that narrow).
pub const SCAN_PER_OCTAVE: u32 = 8;

/// The strongest eigenvalue baseline: a geometric bracket ([`SCAN_PER_OCTAVE`] points an
/// octave), Brent on the largest real part.
pub fn eigen_brent(family: &LinearFamily, range: SearchRange) -> Result<HopfPoint> {
    let bracket = bracket_by_geometric_scan(SCAN_PER_OCTAVE, range, |mu| {
        Ok::<_, Error>(family.abscissa(mu) < 0.0)
    })?;
    let mu = brent(
        |mu| Ok::<_, Error>(family.abscissa(mu)),
        bracket.lo,
        bracket.hi,
        TOLERANCE,
    )?;
    Ok(family.point(mu))
}

/// The bialternate test function `det(2A (.) I)`, bracketed like [`eigen_brent`] and refined
/// by Brent.
pub fn bialternate(family: &LinearFamily, range: SearchRange) -> Result<HopfPoint> {
    let f = |mu: f64| bialternate_determinant(&family.at(mu));
    let start = f(0.0).signum();
    let bracket = bracket_by_geometric_scan(SCAN_PER_OCTAVE, range, |mu| {
        Ok::<_, Error>(f(mu).signum() == start)
    })?;
    let mu = brent(
        |mu| Ok::<_, Error>(f(mu)),
        bracket.lo,
        bracket.hi,
        TOLERANCE,
    )?;
    Ok(family.point(mu))
}
