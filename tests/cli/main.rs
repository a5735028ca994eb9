//! End-to-end tests of the `hopf` binary, one test binary for all subcommands.

mod codegen;
mod common;
mod converge;
mod flutter;
mod hurwitz;
mod lco;
mod model;
mod panel;
mod paper;
mod regions;
mod robustness;
mod snapshot_panel;
