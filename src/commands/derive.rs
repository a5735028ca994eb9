//! `hopf derive --modes N`: the exact characteristic polynomial and Hurwitz minors of the N-mode panel.

use std::time::Instant;

use hopf_panel::{analyse_panel, Error, PANEL_PARAMETERS};
use hopf_report::hurwitz::{render, stage_table};

use crate::cli::{AlgorithmArg, DeriveArgs};
use crate::convert::{algorithm, symbolic_format};
use crate::failure::{Failure, Outcome};

/// Derives, reports, and (with `--time`) prints the stage timings on stderr.
pub fn run(args: &DeriveArgs) -> Outcome {
    let derived = analyse_panel(args.modes as usize, algorithm(args.algorithm)).map_err(|e| {
        match e {
            Error::BareissModes { modes, max } if args.algorithm == AlgorithmArg::Bareiss => {
                Failure::input(format!(
                    "--algorithm bareiss with --modes {modes} is not allowed: the Bareiss oracle is offered up to \
                     {max} modes (12 s at 6 modes, growing about twentyfold a mode); the default \
                     modular route gives the same polynomials"
                ))
            }
            other => Failure::input(other),
        }
    })?;
    let title = format!(
        "Hurwitz analysis of the {0}-mode panel Jacobian ({1}x{1}, Galerkin modes sin(i*pi*x))",
        args.modes,
        2 * args.modes
    );
    let variables: Vec<String> = PANEL_PARAMETERS.iter().map(|s| s.to_string()).collect();
    let started = Instant::now();
    let text = render(
        &derived.analysis,
        &variables,
        &title,
        symbolic_format(args.format),
    );
    if args.time {
        crate::output::write_stderr(&stage_table(&derived.stages, started.elapsed()));
    }
    Ok(text)
}
