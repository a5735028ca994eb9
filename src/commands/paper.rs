//! `hopf paper`: every equation and number of Cao & Yao (2019) — the paper's value, ours, the
//! relative difference and the verdict — as a wrapped text report, Markdown tables or JSON.

use std::io::IsTerminal;

use hopf_paper::{reproduce, Error};
use hopf_report::paper;

use crate::cli::{PaperArgs, ReportFormat};
use crate::failure::{Failure, Outcome};

/// Runs every check and renders the report.
pub fn run(args: &PaperArgs) -> Outcome {
    let report = reproduce().map_err(|e| match e {
        Error::UnexplainedDifferences { .. } => Failure::from(e),
        other => Failure::NoResult(format!("the paper reproduction failed: {other}")),
    })?;
    let format = args.format.unwrap_or(if std::io::stdout().is_terminal() {
        ReportFormat::Text
    } else {
        ReportFormat::Markdown
    });
    Ok(match format {
        ReportFormat::Text => paper::text(&report, text_width()),
        ReportFormat::Markdown => paper::markdown(&report),
        ReportFormat::Json => paper::json(&report),
    })
}

/// The width to wrap text to: `COLUMNS` when set (40 to 200), else 100.
fn text_width() -> usize {
    std::env::var("COLUMNS")
        .ok()
        .and_then(|c| c.parse::<usize>().ok())
        .map_or(100, |w| w.clamp(40, 200))
}
