//! The multi-modular route to the Hurwitz minors: evaluation on integer grids modulo word-sized
//! primes (`minors`), with the per-variable scaling that keeps the coefficients integral and
//! small (`scale`) and the lower sets of exponents the minors can have (`support`).

mod minors;
mod scale;
mod support;

pub use minors::{hurwitz_minors_modular, MAX_GRID_POINTS};
pub(crate) use minors::{modular_minors, ModularMinors};
