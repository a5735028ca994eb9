//! `hopf-eval`: the generic numeric layer of the algebraic Hopf criterion.
//!
//! Principal items: the compiler [`compile::compile`] (polynomials -> Horner -> tape with
//! common subexpressions -> [`compile::Evaluator`]) and its code printers
//! ([`compile::codegen`]); [`CriterionSolver`] (Liu's criterion along one parameter, on compiled
//! minors); root finding ([`roots`], [`real_roots`]); the eigenvalue and bialternate baselines
//! on any family `A0 + mu B` ([`LinearFamily`], [`eigen_scan`], [`eigen_brent`],
//! [`bialternate`]); the first Lyapunov coefficient ([`HopfNormalForm`]); and a small
//! Levenberg-Marquardt fit ([`fit`]). It knows no panel: named constants such as `pi` are passed
//! in by the caller.

#![deny(missing_docs)]

pub mod bialternate;
pub mod compile;
mod criterion;
mod eigen;
mod error;
pub mod fit;
mod linear_family;
mod lyapunov;
pub mod roots;

pub use criterion::{CompiledUnivariate, CriterionSolver};
pub use eigen::{eigenvalues, numeric_matrix, spectral_abscissa};
pub use error::{Error, Result};
pub use linear_family::{bialternate, eigen_brent, eigen_scan, HopfPoint, LinearFamily, TOLERANCE};
pub use lyapunov::{HopfNormalForm, Trilinear};
pub use roots::{real_roots, SearchRange};
