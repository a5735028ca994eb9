//! `hopf hurwitz FILE` or `hopf hurwitz --poly TEXT`: the Hurwitz analysis of a user-supplied
//! polynomial matrix, or of a characteristic polynomial given directly.

use std::time::Instant;

use hopf_derive::{analyse_polynomial, derive_within, HurwitzAnalysis, LAMBDA, MAX_MATRIX_SIZE};
use hopf_poly::{Error as PolyError, Poly, PolyMatrix, VarMap};
use hopf_report::hurwitz::{matrix_report, render, stage_table};
use hopf_report::smtlib::formula;

use crate::cli::{HurwitzArgs, SymbolicFormat};
use crate::convert::{algorithm, symbolic_format};
use crate::failure::{Failure, Outcome};
use crate::inputs::{check_names, positive_names, read_input_file};

/// Reads the matrix file (or the polynomial) and reports coefficients, minors and conditions
/// (with `--time`, the stage timings on stderr).
pub fn run(args: &HurwitzArgs) -> Outcome {
    if let Some(text) = &args.poly {
        return polynomial(args, text);
    }
    if args.var.is_some() {
        return Err(Failure::input(
            "--var names the variable of --poly's polynomial; use it with --poly",
        ));
    }
    let file = args
        .file
        .as_ref()
        .expect("clap requires FILE without --poly");
    let name = file.display().to_string();
    let text = read_input_file(file, "matrix file")?;
    let matrix = PolyMatrix::parse_text(&text, &[LAMBDA]).map_err(|e| match e {
        PolyError::Parse { .. } => Failure::input(format!("{name}:{e}")),
        PolyError::EmptyMatrix => Failure::input(format!(
            "{name}: no matrix rows found (every line is blank or a comment); write one row per line, entries separated by commas"
        )),
        other => Failure::input(format!("{name}: {other}")),
    })?;
    check_names(&name, matrix.vars().names())?;
    let positive = positive_names(&args.positive, matrix.vars().names(), args.format)?;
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
    let variables = matrix.vars().names();
    let text = if args.format == SymbolicFormat::Smtlib {
        let title = format!("Hopf and stability conditions of the {n}x{n} matrix in {name}");
        formula(&analysis, variables, &title, &positive, &[])
    } else {
        matrix_report(&analysis, variables, &name, symbolic_format(args.format))
    };
    if args.time {
        crate::output::write_stderr(&stage_table(&stages, started.elapsed(), 6));
    }
    Ok(text)
}

/// `--poly TEXT` in the variable `--var`.
fn polynomial(args: &HurwitzArgs, text: &str) -> Outcome {
    let var = args.var.as_deref().unwrap_or(LAMBDA);
    let named = Poly::parse(var).ok().and_then(|p| p.used_variables().pop());
    if named.as_deref() != Some(var) || Poly::parse(var).map(|p| p.nterms()) != Ok(1) {
        return Err(Failure::input(format!(
            "--var {}: not a variable name; a name is a letter or _ followed by letters, digits or _",
            hopf_poly::shown(var)
        )));
    }
    let p = Poly::parse_in(text, &VarMap::new(&[var]))
        .map_err(|e| Failure::input(format!("--poly: {e}")))?;
    let variables: Vec<String> = p
        .used_variables()
        .into_iter()
        .filter(|v| v != var)
        .collect();
    check_names("--poly", &variables)?;
    let positive = positive_names(&args.positive, &variables, args.format)?;
    let analysis =
        analyse_polynomial(&p, var).map_err(|e| Failure::input(format!("--poly: {e}")))?;
    let n = analysis.coefficients.len() - 1;
    Ok(if args.format == SymbolicFormat::Smtlib {
        let title =
            format!("Hopf and stability conditions of the degree-{n} polynomial {text} in {var}");
        formula(&analysis, &variables, &title, &positive, &[])
    } else {
        let title = format!("Hurwitz analysis of the degree-{n} polynomial {text} in {var}");
        render(&analysis, &variables, &title, symbolic_format(args.format))
    })
}
