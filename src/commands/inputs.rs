//! What several subcommands share: reading input files (size-capped) and model files, checks
//! of the dimensionless inputs, and CSV fields.

use std::io::Read;
use std::path::Path;

use hopf_eval::format_number;
use hopf_model::{Model, ModelFormat};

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

/// The smallest p2 the dimensionless commands take: below it the eigenvalue baselines cannot
/// resolve the crossing (real parts near `-p2/2` drown in rounding; at p2 = 1e-10 they are off
/// by 2e-6 relative), so no method is offered a point some method would get wrong.
pub const MIN_P2: f64 = 1e-6;

/// p2 from [`MIN_P2`] and finite, R_T finite; `p2_text`, `r_t_text` as typed.
pub fn validate_values(
    (p2_text, p2): (&str, &[f64]),
    (r_t_text, r_t): (&str, &[f64]),
) -> Result<(), Failure> {
    if let Some(k) = p2.iter().position(|&x| !(x.is_finite() && x > 0.0)) {
        return Err(Failure::input(format!(
            "{} is not allowed: the aerodynamic damping p2 must be positive and finite",
            echo("--p2", p2_text, p2, k)
        )));
    }
    if let Some(k) = p2.iter().position(|&x| x < MIN_P2) {
        return Err(Failure::input(format!(
            "{} is not allowed: p2 must be at least {MIN_P2:e}, below which the eigenvalue \
             baselines cannot resolve the flutter point",
            echo("--p2", p2_text, p2, k)
        )));
    }
    if let Some(k) = r_t.iter().position(|x| !x.is_finite()) {
        return Err(Failure::input(format!(
            "{} is not allowed: R_T must be finite",
            echo("--rt", r_t_text, r_t, k)
        )));
    }
    Ok(())
}

/// A CSV field: the number (see [`format_number`]), or empty.
pub fn optional(x: Option<f64>) -> String {
    x.map_or(String::new(), format_number)
}
