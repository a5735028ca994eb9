//! `hopf derive --modes N`: the exact characteristic polynomial and Hurwitz minors of the N-mode panel.

use std::time::Instant;

use hopf_panel::{analyse_panel, Error};
use hopf_report::hurwitz::{panel_report, stage_table};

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
                     route (auto: modular from 3 modes) gives the same polynomials"
                ))
            }
            other => Failure::input(other),
        }
    })?;
    let started = Instant::now();
    let text = panel_report(
        &derived.analysis,
        args.modes as usize,
        symbolic_format(args.format),
    );
    if args.time {
        crate::output::write_stderr(&stage_table(&derived.stages, started.elapsed(), 4));
    }
    Ok(text)
}
