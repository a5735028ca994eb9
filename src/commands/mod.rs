//! One module per subcommand; each returns the complete text to print or a `Failure`.

pub mod codegen;
pub mod converge;
pub mod derive;
pub mod flutter;
pub mod hurwitz;
mod inputs;
pub mod lco;
pub mod model;
pub mod panel_config;
pub mod paper;
pub mod regions;
pub mod sweep;
mod symbolic_report;
