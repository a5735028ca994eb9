//! Integration tests of `hopf-poly`, one binary: ring laws, parsing and printing, matrices, modular arithmetic, real algebra.

mod common;
mod matrix;
mod modular;
mod parse_print;
mod real_algebra;
mod ring;
