//! What several subcommands share: reading input files (size-capped) and model files, the
//! flag words of the panel's input checks and the SymPy name check.

use std::io::Read;
use std::path::Path;

use hopf_derive::sympy_unreadable_name;
use hopf_eval::format_number;
use hopf_model::{Model, ModelFormat};
use hopf_panel::{check_point_values, Error, Quantity};

use crate::failure::Failure;
use crate::range::shown;

/// The largest input file read (matrix files, configurations): 16 MiB.
pub const MAX_INPUT_BYTES: u64 = 16 << 20;

/// The text of the input file `path` (`what` says what it is, for messages): at most
/// [`MAX_INPUT_BYTES`], UTF-8.
pub fn read_input_file(path: &Path, what: &str) -> Result<String, Failure> {
    let name = path.display();
    let cannot = |e: std::io::Error| Failure::input(format!("{name}: cannot read the {what}: {e}"));
    let file = std::fs::File::open(path).map_err(cannot)?;
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(Failure::input(format!(
            "{name}: the {what} is larger than {} MiB, the most hopf reads",
            MAX_INPUT_BYTES >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        Failure::input(format!(
            "{name}: the {what} is not UTF-8 text (byte {} is not)",
            e.utf8_error().valid_up_to() + 1
        ))
    })
}

/// A model file as read: its name as shown in messages, its text and the model.
pub struct ModelFile {
    /// The path as given.
    pub name: String,
    /// The file's text.
    pub text: String,
    /// The model read from it.
    pub model: Model,
}

/// The model file `path` (TOML, or XPPAUT for `.ode`) read and checked.
pub fn read_model_file(path: &Path) -> Result<ModelFile, Failure> {
    let name = path.display().to_string();
    let text = read_input_file(path, "model file")?;
    let model = Model::read(&text, ModelFormat::of_path(path))
        .map_err(|e| Failure::from_error(&name, &e))?;
    Ok(ModelFile { name, text, model })
}

/// The option and value to echo for `values[k]` of what was typed as `text`: the value as
/// typed for a single number, the point of a range otherwise.
pub fn echo(option: &str, text: &str, values: &[f64], k: usize) -> String {
    if values.len() == 1 {
        format!("{option} = {}", shown(text))
    } else {
        format!(
            "{option} {} (point {} = {})",
            shown(text),
            k + 1,
            format_number(values[k])
        )
    }
}

/// Checks `p2` and `R_T` values as typed (`p2_text`, `r_t_text`) by
/// [`hopf_panel::check_point_values`] with no mode-dependent bound; the message names the
/// flag and the value as typed.
pub fn validate_values(p2: (&str, &[f64]), r_t: (&str, &[f64])) -> Result<(), Failure> {
    validate_for_modes(None, p2, r_t)
}

/// [`validate_values`] with the bound of `modes` modes (the 2-mode `R_T` limit).
pub fn validate_for_modes(
    modes: Option<usize>,
    (p2_text, p2): (&str, &[f64]),
    (r_t_text, r_t): (&str, &[f64]),
) -> Result<(), Failure> {
    check_point_values(modes, p2, r_t).map_err(|e| match e {
        Error::PointOutOfBounds {
            quantity: Quantity::P2,
            index,
            bound,
            ..
        } => Failure::Input(format!("{}{bound}", echo("--p2", p2_text, p2, index))),
        Error::PointOutOfBounds {
            quantity: Quantity::RT,
            index,
            bound,
            ..
        } => Failure::Input(format!("{}{bound}", echo("--rt", r_t_text, r_t, index))),
        other => Failure::from(other),
    })
}

/// Refuses variable names that the JSON's SymPy strings could not carry back
/// ([`hopf_derive::sympy_unreadable_name`]); `file` names the input.
pub fn check_names(file: &str, names: &[String]) -> Result<(), Failure> {
    match sympy_unreadable_name(names) {
        Some(hopf_derive::UnreadableName { name, why }) => Err(Failure::input(format!(
            "{file}: the variable name `{name}` is not allowed: {why}, so the SymPy strings of the JSON \
             output could not be read back; rename it"
        ))),
        None => Ok(()),
    }
}

/// The variables `--positive` names (`all` for every one of `variables`), checked against
/// them; `--positive` needs `--format smtlib`.
pub fn positive_names(
    names: &[String],
    variables: &[String],
    format: crate::cli::SymbolicFormat,
) -> Result<Vec<String>, Failure> {
    if names.is_empty() {
        return Ok(Vec::new());
    }
    if format != crate::cli::SymbolicFormat::Smtlib {
        return Err(Failure::input(
            "--positive adds assumptions to an SMT-LIB formula; use it with --format smtlib",
        ));
    }
    if names.len() == 1 && names[0] == "all" {
        return Ok(variables.to_vec());
    }
    for name in names {
        if !variables.contains(name) {
            return Err(Failure::input(format!(
                "--positive {}: `{}` is not a variable here; the variables are {} (or write all)",
                hopf_poly::shown(&names.join(",")),
                hopf_poly::shown(name),
                if variables.is_empty() {
                    "none".to_string()
                } else {
                    variables.join(", ")
                }
            )));
        }
    }
    Ok(names.to_vec())
}
