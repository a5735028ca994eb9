//! Integration tests of `hopf-paper`, one binary: the symbolic checks of the paper.

mod reproduction;
mod symbolic;
