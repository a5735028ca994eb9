//! One module per subcommand; each returns the complete text to print or a `Failure`.

pub mod codegen;
pub mod converge;
pub mod curves;
pub mod derive;
pub mod flutter;
pub mod hurwitz;
pub mod lco;
pub mod model;
pub mod paper;
pub mod regions;
pub mod sweep;
