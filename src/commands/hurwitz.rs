//! `hopf hurwitz FILE`: the Hurwitz analysis of a user-supplied polynomial matrix.

use std::time::Instant;

use hopf_derive::{derive_within, HurwitzAnalysis, LAMBDA};
use hopf_poly::{Error as PolyError, PolyMatrix};

use crate::cli::HurwitzArgs;
use crate::convert::algorithm;
use crate::failure::{Failure, Outcome};
use crate::inputs::{check_names, read_input_file};
use crate::symbolic_report::render;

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
    if n > MAX_SIZE {
        return Err(Failure::input(format!(
            "{name}: a {n}x{} matrix is larger than the {MAX_SIZE}x{MAX_SIZE} hopf hurwitz takes",
            matrix.cols()
        )));
    }
    let derivation = derive_within(
        &matrix,
        algorithm(args.algorithm),
        None,
        args.max_terms as f64,
    )
    .map_err(|e| match e {
        hopf_derive::Error::TooLarge { .. } => {
            Failure::input(format!("{name}: {e}; raise --max-terms to try it anyway"))
        }
        other => Failure::input(format!("{name}: {other}")),
    })?;
    let stages = derivation.stages.clone();
    let analysis = HurwitzAnalysis::from(derivation);
    let title = format!("Hurwitz analysis of the {n}x{n} matrix in {name}");
    let started = Instant::now();
    let text = render(&analysis, matrix.vars().names(), &title, args.format);
    if args.time {
        let mut table = String::from(
            "stage                                                                seconds\n",
        );
        for (stage, took) in &stages {
            table += &format!("{stage:<66} {:>11.6}\n", took.as_secs_f64());
        }
        table += &format!(
            "{:<66} {:>11.6}\n",
            "printing the report",
            started.elapsed().as_secs_f64()
        );
        crate::output::write_stderr(&table);
    }
    Ok(text)
}

/// The largest matrix `hopf hurwitz` takes (its characteristic polynomial by Berkowitz costs
/// O(n^4) exact products).
const MAX_SIZE: usize = 40;
