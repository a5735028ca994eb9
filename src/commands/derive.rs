//! `hopf derive --modes N`: the exact characteristic polynomial and Hurwitz minors of the N-mode panel.

use std::time::Instant;

use hopf_derive::{Algorithm, HurwitzAnalysis};
use hopf_panel::{derive_panel, PANEL_PARAMETERS};

use super::symbolic_report::render;
use crate::cli::{AlgorithmArg, DeriveArgs};
use crate::failure::{Failure, Outcome};

/// The largest number of modes the Bareiss oracle is run for.
const MAX_BAREISS_MODES: u32 = 6;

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
    if args.algorithm == AlgorithmArg::Bareiss && args.modes > MAX_BAREISS_MODES {
        return Err(Failure::input(format!(
            "--algorithm bareiss with --modes {} is not allowed: the Bareiss oracle is offered up to \
             {MAX_BAREISS_MODES} modes (12 s at 6 modes, growing about twentyfold a mode); the default \
             modular route gives the same polynomials",
            args.modes
        )));
    }
    let derivation =
        derive_panel(args.modes as usize, algorithm(args.algorithm)).map_err(Failure::input)?;
    let mut stages = derivation.stages.clone();
    let started = Instant::now();
    let analysis = HurwitzAnalysis::from(derivation);
    stages.push((
        "Liu's conditions and omega^2 (its numerator multiplied out)".to_string(),
        started.elapsed(),
    ));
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
