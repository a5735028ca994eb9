//! Command-line definitions (clap derive).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Exact algebraic Hopf-bifurcation (flutter) analysis of heated panels in supersonic flow,
/// after Cao & Yao (2019).
#[derive(Parser, Debug)]
#[command(
    name = "hopf",
    version,
    about,
    after_help = "Examples:\n  hopf paper\n  hopf hurwitz examples/panel-2mode.txt\n  hopf derive --modes 3 --format json"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// The paper reproduced: every equation and number, the paper's value, ours, and the verdict.
    #[command(after_help = "Example:\n  hopf paper --format json > paper.json")]
    Paper(PaperArgs),
    /// Characteristic polynomial, Hurwitz minors and Hopf conditions of a matrix read from a file.
    #[command(
        after_help = "Example:\n  hopf hurwitz examples/panel-2mode.txt --format json\n\nFILE holds a square matrix, one row per line, entries separated by commas;\n`#` starts a comment. `lambda` is reserved for the characteristic polynomial."
    )]
    Hurwitz(HurwitzArgs),
    /// Characteristic polynomial and every Hurwitz minor of the N-mode panel Jacobian.
    #[command(after_help = "Example:\n  hopf derive --modes 3 --format json")]
    Derive(DeriveArgs),
}

/// Output formats of symbolic reports.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolicFormat {
    /// A readable report.
    Text,
    /// LaTeX `align*` environments.
    Latex,
    /// `{"variables", "charpoly", "hurwitz"}`, polynomials in SymPy syntax.
    Json,
}

/// Output formats of the paper report.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReportFormat {
    /// One Markdown table per section.
    Markdown,
    /// `{"checks": [{"id", "paper", "ours", "rel_diff", "status", "note"}]}`.
    Json,
}

#[derive(Args, Debug)]
pub struct PaperArgs {
    /// Output format.
    #[arg(long, value_enum, default_value = "markdown")]
    pub format: ReportFormat,
}

#[derive(Args, Debug)]
pub struct HurwitzArgs {
    /// Matrix file: one row per line, comma-separated polynomial entries.
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: SymbolicFormat,
}

#[derive(Args, Debug)]
pub struct DeriveArgs {
    /// Number of Galerkin modes N (the Jacobian is 2N x 2N).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub modes: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: SymbolicFormat,
}
