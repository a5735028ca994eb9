//! `hopf-eval`: the generic numeric layer of the algebraic Hopf criterion.
//!
//! Principal items: the compiler [`compile::compile`] (polynomials -> Horner -> tape with
//! common subexpressions -> [`compile::Evaluator`]) and its code printers
//! ([`compile::codegen`]); [`CriterionSolver`] (Liu's criterion along one parameter, on compiled
//! minors); root finding ([`roots`], [`real_roots`]); the eigenvalue and bialternate baselines
//! on any family `A0 + mu B` ([`LinearFamily`], [`eigen_scan`], [`eigen_brent`],
//! [`bialternate`], on the product of [`bialternate_product`]); the first Lyapunov coefficient
//! ([`HopfNormalForm`], [`HopfKind`]) and the second at a Bautin point
//! ([`bautin_coefficients`]); the Dopri5 driver ([`dopri5`]) and our own DOP853 on fixed-size states ([`dop853_samples`]); the axis of a
//! two-parameter grid ([`MapAxis`]); and a small Levenberg-Marquardt fit ([`fit`]). It knows no
//! panel and no model file: named constants such as `pi` are passed in by the caller, and the
//! panel (`hopf-panel`) and users' models (`hopf-model`) are its clients.

#![deny(missing_docs)]

pub mod bialternate_product;
pub mod compile;
mod criterion;
mod dop853;
mod dopri5;
mod eigen;
mod error;
pub mod fit;
mod grid;
mod linear_family;
mod lyapunov;
mod lyapunov2;
pub mod roots;

pub use criterion::{CompiledUnivariate, CriterionSolver};
pub use dop853::{dop853_samples, Dop853Error, VectorField};
pub use dopri5::{dopri5, Trajectory};
pub use eigen::{eigenvalues, numeric_matrix, spectral_abscissa};
pub use error::{Error, Result};
pub use grid::MapAxis;
pub use linear_family::{bialternate, eigen_brent, eigen_scan, HopfPoint, LinearFamily, TOLERANCE};
pub use lyapunov::{HopfKind, HopfNormalForm, Trilinear};
pub use lyapunov2::{bautin_coefficients, BautinCoefficients, Quintilinear};
pub use roots::{real_roots, SearchRange};

/// `x` in the shortest form that reads back to the same `f64`, with an exponent outside
/// `1e-5 <= |x| < 1e15` (so `1e300` is not printed as 301 digits).
///
/// ```
/// assert_eq!(hopf_eval::format_number(0.25), "0.25");
/// assert_eq!(hopf_eval::format_number(-1e300), "-1e300");
/// ```
pub fn format_number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-5..1e15).contains(&magnitude) {
        x.to_string()
    } else {
        format!("{x:e}")
    }
}

/// [`format_number`] of a value that may be absent, empty when it is (a CSV field).
///
/// ```
/// assert_eq!(hopf_eval::format_optional(Some(0.25)), "0.25");
/// assert_eq!(hopf_eval::format_optional(None), "");
/// ```
pub fn format_optional(x: Option<f64>) -> String {
    x.map_or(String::new(), format_number)
}
