//! Numeric matrices and their eigenvalues with nalgebra: the conventional baseline.

use hopf_poly::PolyMatrix;
use nalgebra::{Complex, DMatrix};

use crate::error::Result;

/// The matrix evaluated at named values (every variable of the matrix must be named).
///
/// ```
/// let a = hopf_poly::PolyMatrix::parse_text("0, 1\n-k, -c", &[]).unwrap();
/// let m = hopf_eval::numeric_matrix(&a, &[("k", 4.0), ("c", 0.5)]).unwrap();
/// assert_eq!(m[(1, 0)], -4.0);
/// ```
pub fn numeric_matrix(a: &PolyMatrix, values: &[(&str, f64)]) -> Result<DMatrix<f64>> {
    let n = a.rows();
    let mut m = DMatrix::zeros(n, a.cols());
    for r in 0..n {
        for c in 0..a.cols() {
            m[(r, c)] = a.get(r, c).eval_f64_named(values)?;
        }
    }
    Ok(m)
}

/// Eigenvalues sorted by decreasing imaginary part, then decreasing real part; NaN for a
/// matrix with a non-finite entry.
pub fn eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    if !m.iter().all(|x| x.is_finite()) {
        return vec![Complex::new(f64::NAN, f64::NAN); m.nrows()];
    }
    let mut ev: Vec<Complex<f64>> = m.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|a, b| b.im.total_cmp(&a.im).then(b.re.total_cmp(&a.re)));
    ev
}

/// The largest real part of the eigenvalues; NaN for a matrix with a non-finite entry.
pub fn spectral_abscissa(m: &DMatrix<f64>) -> f64 {
    if !m.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    m.complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}
