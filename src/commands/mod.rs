//! One module per subcommand; each returns the complete text to print or a `Failure`.

pub mod derive;
pub mod hurwitz;
pub mod paper;
mod symbolic_report;
