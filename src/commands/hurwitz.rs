//! `hopf hurwitz FILE`: the Hurwitz analysis of a user-supplied polynomial matrix.

use hopf_derive::{analyse, LAMBDA};
use hopf_poly::{Error as PolyError, PolyMatrix};

use super::symbolic_report::render;
use crate::cli::HurwitzArgs;
use crate::commands::derive::algorithm;
use crate::commands::inputs::read_input_file;
use crate::failure::{Failure, Outcome};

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

/// Python's keywords: `sympy.sympify` cannot read a string that uses one as a name.
const PYTHON_KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// SymPy's one-letter built-ins, which `sympify` reads as objects, not symbols.
const SYMPY_BUILTINS: [&str; 6] = ["E", "I", "S", "N", "O", "Q"];

/// Refuses variable names that the JSON's SymPy strings could not carry back.
fn check_names(file: &str, names: &[String]) -> Result<(), Failure> {
    for n in names {
        let why = if PYTHON_KEYWORDS.contains(&n.as_str()) {
            "it is a Python keyword"
        } else if SYMPY_BUILTINS.contains(&n.as_str()) {
            "it is a SymPy built-in (E, I, S, N, O, Q)"
        } else {
            continue;
        };
        return Err(Failure::input(format!(
            "{file}: the variable name `{n}` is not allowed: {why}, so the SymPy strings of the JSON \
             output could not be read back; rename it"
        )));
    }
    Ok(())
}
