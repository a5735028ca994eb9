//! End-to-end tests of the `hopf` binary, one test binary for all subcommands.

mod architecture;
mod cli_reference;
mod codegen;
mod common;
mod converge;
mod curves;
mod docs;
mod flutter;
mod hurwitz;
mod lco;
mod model;
mod panel;
mod panel_curves;
mod paper;
mod regions;
mod robustness;
mod smtlib;
mod snapshot_jobs;
mod snapshot_model;
mod snapshot_panel;
