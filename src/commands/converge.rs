//! `hopf converge`: flutter pressure and frequency for N = 1..M Galerkin modes (Hurwitz route,
//! cross-checked by eigenvalues), as a table, a CSV and SVG plots (convergence, stability map).

use hopf_panel::convergence::convergence_study;
use hopf_report::converge::{files, summary};

use crate::cli::ConvergeArgs;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::validate_values;

/// Runs the study, writes the files, returns the table.
pub fn run(args: &ConvergeArgs) -> Outcome {
    // Each N has its own domain: rows where the criterion finds no Hopf point say so.
    let (p2, r_t) = (args.p2.to_string(), args.rt.to_string());
    validate_values((&p2, &[args.p2]), (&r_t, &[args.rt]))?;
    let study = convergence_study(args.max_modes as usize, args.p2, args.rt)?;
    write_all(&args.out, &files(&study, args.p2, args.rt)?).map_err(Failure::Input)?;
    Ok(summary(&study, args.p2, args.rt, &args.out))
}
