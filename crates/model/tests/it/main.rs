//! Integration tests of `hopf-model`, one binary: the exact analysis of model files and their
//! refusals, and the numerics (Hopf points, `alpha`, `l1`, simulations, maps).

mod exact;
mod numeric;
