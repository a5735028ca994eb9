//! `hopf derive --modes N`: the exact characteristic polynomial and Hurwitz minors of the N-mode panel.

use std::time::Instant;

use hopf_derive::{Algorithm, HurwitzAnalysis};
use hopf_panel::{derive_panel, PANEL_PARAMETERS};

use super::symbolic_report::render;
use crate::cli::{AlgorithmArg, DeriveArgs};
use crate::failure::{Failure, Outcome};

/// The CLI's algorithm name as the library's.
pub fn algorithm(a: AlgorithmArg) -> Algorithm {
    match a {
        AlgorithmArg::Auto => Algorithm::Auto,
        AlgorithmArg::Modular => Algorithm::Modular,
        AlgorithmArg::Bareiss => Algorithm::Bareiss,
    }
}

/// Derives, reports, and (with `--time`) prints the stage timings on stderr.
pub fn run(args: &DeriveArgs) -> Outcome {
    let derivation =
        derive_panel(args.modes as usize, algorithm(args.algorithm)).map_err(Failure::input)?;
    let stages = derivation.stages.clone();
    let analysis = HurwitzAnalysis::from(derivation);
    let title = format!(
        "Hurwitz analysis of the {0}-mode panel Jacobian ({1}x{1}, Galerkin modes sin(i*pi*x))",
        args.modes,
        2 * args.modes
    );
    let variables: Vec<String> = PANEL_PARAMETERS.iter().map(|s| s.to_string()).collect();
    let started = Instant::now();
    let text = render(&analysis, &variables, &title, args.format);
    if args.time {
        let mut table = String::from(
            "stage                                                              seconds\n",
        );
        for (stage, took) in &stages {
            table += &format!("{stage:<66} {:>9.4}\n", took.as_secs_f64());
        }
        table += &format!(
            "{:<66} {:>9.4}\n",
            "printing the report",
            started.elapsed().as_secs_f64()
        );
        crate::output::write_stderr(&table);
    }
    Ok(text)
}
