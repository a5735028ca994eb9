//! The multi-modular route to the Hurwitz minors: evaluation on integer grids modulo word-sized
//! primes (`minors`), with the per-variable scaling that keeps the coefficients integral and
//! small (`scale`).

mod minors;
mod scale;

pub use minors::{hurwitz_minors_modular, MAX_GRID_POINTS};
