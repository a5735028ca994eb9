//! Integration tests of `hopf-derive`, one binary: Hurwitz minors and Liu's conditions, the modular route against Bareiss.

mod grading;
mod hurwitz;
mod modular;
