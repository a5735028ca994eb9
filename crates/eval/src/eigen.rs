//! Numeric eigenvalues of the Jacobian with nalgebra: the conventional baseline, and the
//! checks of Table 2.

use hopf_poly::PolyMatrix;
use nalgebra::{Complex, DMatrix};

use crate::error::Result;

/// The point `(p1, p2, R_T)` in the panel's dimensionless parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelPoint {
    /// Aerodynamic stiffness p1.
    pub p1: f64,
    /// Aerodynamic damping p2.
    pub p2: f64,
    /// Thermal parameter R_T.
    pub r_t: f64,
}

/// The matrix evaluated at a point (`pi` as `std::f64::consts::PI`).
pub fn numeric_matrix(a: &PolyMatrix, at: PanelPoint) -> Result<DMatrix<f64>> {
    let values = [
        ("pi", std::f64::consts::PI),
        ("p1", at.p1),
        ("p2", at.p2),
        ("R_T", at.r_t),
    ];
    let n = a.rows();
    let mut m = DMatrix::zeros(n, n);
    for r in 0..n {
        for c in 0..n {
            m[(r, c)] = a.get(r, c).eval_f64_named(&values)?;
        }
    }
    Ok(m)
}

/// Eigenvalues sorted by decreasing imaginary part, then decreasing real part.
pub fn eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    let mut ev: Vec<Complex<f64>> = m.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|a, b| b.im.total_cmp(&a.im).then(b.re.total_cmp(&a.re)));
    ev
}

/// The largest real part of the eigenvalues.
pub fn spectral_abscissa(m: &DMatrix<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}
