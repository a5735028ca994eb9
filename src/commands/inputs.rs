//! What several subcommands share: checks of the dimensionless inputs and CSV fields.

use crate::failure::Failure;

/// p2 positive and finite, R_T finite.
pub fn validate_values(p2: &[f64], r_t: &[f64]) -> Result<(), Failure> {
    if let Some(x) = p2.iter().find(|&&x| !(x.is_finite() && x > 0.0)) {
        return Err(Failure::input(format!(
            "--p2 = {x} is not allowed: the aerodynamic damping p2 must be positive and finite"
        )));
    }
    if let Some(x) = r_t.iter().find(|x| !x.is_finite()) {
        return Err(Failure::input(format!(
            "--rt = {x} is not allowed: R_T must be finite"
        )));
    }
    Ok(())
}

/// A CSV field: the number, or empty.
pub fn optional(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| v.to_string())
}
