//! Integration tests of `hopf-model`, one binary: the exact analysis of model files and their
//! refusals, the numerics (Hopf points, `alpha`, `l1`, simulations, maps), and the library calls
//! behind `hopf model` (error kinds, parameter values, a map's shards and merge).

mod checks;
mod exact;
mod jobs;
mod numeric;
