//! `hopf hurwitz FILE`: the Hurwitz analysis of a user-supplied polynomial matrix.

use hopf_derive::{analyse, LAMBDA};
use hopf_poly::{Error as PolyError, PolyMatrix};

use super::symbolic_report::render;
use crate::cli::HurwitzArgs;
use crate::commands::derive::algorithm;
use crate::failure::{Failure, Outcome};

/// Reads the matrix file and reports coefficients, minors and conditions.
pub fn run(args: &HurwitzArgs) -> Outcome {
    let name = args.file.display().to_string();
    let text = std::fs::read_to_string(&args.file)
        .map_err(|e| Failure::input(format!("{name}: cannot read the matrix file: {e}")))?;
    let matrix = PolyMatrix::parse_text(&text, &[LAMBDA]).map_err(|e| match e {
        PolyError::Parse { .. } => Failure::input(format!("{name}:{e}")),
        PolyError::EmptyMatrix => Failure::input(format!(
            "{name}: no matrix rows found (every line is blank or a comment); write one row per line, entries separated by commas"
        )),
        other => Failure::input(format!("{name}: {other}")),
    })?;
    let analysis = analyse(&matrix, algorithm(args.algorithm))
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let n = matrix.rows();
    let title = format!("Hurwitz analysis of the {n}x{n} matrix in {name}");
    Ok(render(
        &analysis,
        matrix.vars().names(),
        &title,
        args.format,
    ))
}
