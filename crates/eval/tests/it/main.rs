//! Integration tests of `hopf-eval`, one binary: Liu's criterion, root finding and the baselines.

mod criterion;
