//! `hopf hurwitz FILE`: the Hurwitz analysis of a user-supplied polynomial matrix.

use hopf_derive::{analyse_within, LAMBDA};
use hopf_poly::{Error as PolyError, PolyMatrix};
use hopf_report::hurwitz::matrix_report;

use crate::cli::HurwitzArgs;
use crate::convert::{algorithm, symbolic_format};
use crate::failure::{Failure, Outcome};
use crate::inputs::{check_names, read_input_file};

/// Reads the matrix file and reports coefficients, minors and conditions.
pub fn run(args: &HurwitzArgs) -> Outcome {
    let name = args.file.display().to_string();
    let text = read_input_file(&args.file, "matrix file")?;
    let matrix = PolyMatrix::parse_text(&text, &[LAMBDA]).map_err(|e| match e {
        PolyError::Parse { .. } => Failure::input(format!("{name}:{e}")),
        PolyError::EmptyMatrix => Failure::input(format!(
            "{name}: no matrix rows found (every line is blank or a comment); write one row per line, entries separated by commas"
        )),
        other => Failure::input(format!("{name}: {other}")),
    })?;
    check_names(&name, matrix.vars().names())?;
    let n = matrix.rows();
    if n > MAX_SIZE {
        return Err(Failure::input(format!(
            "{name}: a {n}x{} matrix is larger than the {MAX_SIZE}x{MAX_SIZE} hopf hurwitz takes",
            matrix.cols()
        )));
    }
    let analysis = analyse_within(&matrix, algorithm(args.algorithm), args.max_terms as f64)
        .map_err(|e| match e {
            hopf_derive::Error::TooLarge { .. } => {
                Failure::input(format!("{name}: {e}; raise --max-terms to try it anyway"))
            }
            other => Failure::input(format!("{name}: {other}")),
        })?;
    Ok(matrix_report(
        &analysis,
        matrix.vars().names(),
        &name,
        symbolic_format(args.format),
    ))
}

/// The largest matrix `hopf hurwitz` takes (its characteristic polynomial by Berkowitz costs
/// O(n^4) exact products).
const MAX_SIZE: usize = 40;
