//! `hopf hurwitz FILE`: the Hurwitz analysis of a user-supplied polynomial matrix.

use std::time::Instant;

use hopf_derive::{derive_within, HurwitzAnalysis, LAMBDA, MAX_MATRIX_SIZE};
use hopf_poly::{Error as PolyError, PolyMatrix};
use hopf_report::hurwitz::{matrix_report, stage_table};

use crate::cli::HurwitzArgs;
use crate::convert::{algorithm, symbolic_format};
use crate::failure::{Failure, Outcome};
use crate::inputs::{check_names, read_input_file};

/// Reads the matrix file and reports coefficients, minors and conditions (with `--time`, the
/// stage timings on stderr).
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
    if n > MAX_MATRIX_SIZE {
        return Err(Failure::input(format!(
            "{name}: a {n}x{} matrix is larger than the {MAX_MATRIX_SIZE}x{MAX_MATRIX_SIZE} hopf hurwitz takes",
            matrix.cols()
        )));
    }
    let derivation = derive_within(
        &matrix,
        algorithm(args.algorithm),
        None,
        args.max_terms as f64,
    )
    .map_err(|e| Failure::from_budgeted_error(&name, &e))?;
    let stages = derivation.stages.clone();
    let analysis = HurwitzAnalysis::from(derivation);
    let started = Instant::now();
    let text = matrix_report(
        &analysis,
        matrix.vars().names(),
        &name,
        symbolic_format(args.format),
    );
    if args.time {
        crate::output::write_stderr(&stage_table(&stages, started.elapsed(), 6));
    }
    Ok(text)
}
