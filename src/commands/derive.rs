//! `hopf derive --modes N`: the exact characteristic polynomial and Hurwitz minors of the N-mode panel.

use hopf_derive::{analyse, PanelModel};

use super::symbolic_report::render;
use crate::cli::DeriveArgs;
use crate::failure::{Failure, Outcome};

/// Builds the N-mode model and reports its Hurwitz analysis.
pub fn run(args: &DeriveArgs) -> Outcome {
    let model = PanelModel::new(args.modes as usize).map_err(Failure::input)?;
    let jacobian = model.jacobian();
    let analysis = analyse(&jacobian).map_err(Failure::input)?;
    let title = format!(
        "Hurwitz analysis of the {0}-mode panel Jacobian ({1}x{1}, Galerkin modes sin(i*pi*x))",
        args.modes,
        2 * args.modes
    );
    Ok(render(
        &analysis,
        jacobian.vars().names(),
        &title,
        args.format,
    ))
}
