//! The panel's formulas as compiled outputs, named as generated code names them:
//! `charpoly_a{k}`, `hurwitz_delta{k}`, and for two modes `flutter_p1_cr`, `flutter_omega`.

use hopf_derive::Algorithm;
use hopf_eval::compile::codegen::{generate, Language};
use hopf_eval::compile::{compile, Output, Tape, PI};

use crate::closed_form::TwoModeFlutter;
use crate::derivation::derive_panel;
use crate::error::{Error, Result};

/// Which formulas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulas {
    /// `a0 .. an` of `det(lambda I - A)`.
    Charpoly,
    /// `Delta_1 .. Delta_n`.
    Hurwitz,
    /// `p1_cr` and `omega` (two modes only).
    Flutter,
    /// All of the above that exist for the number of modes.
    All,
}

/// The variables of the formulas, and the parameter names generated code uses for them.
pub const PARAMETERS: [(&str, &str); 3] = [("p1", "p1"), ("p2", "p2"), ("R_T", "r_t")];

/// The outputs for `modes` Galerkin modes.
pub fn panel_formulas(modes: usize, which: Formulas) -> Result<Vec<Output>> {
    if which == Formulas::Flutter && modes != 2 {
        return Err(Error::ClosedFormNeedsTwoModes(modes));
    }
    let mut out = Vec::new();
    if matches!(
        which,
        Formulas::Charpoly | Formulas::Hurwitz | Formulas::All
    ) {
        let derived = derive_panel(modes, Algorithm::Modular)?;
        if which != Formulas::Hurwitz {
            out.extend(
                derived
                    .coefficients
                    .iter()
                    .enumerate()
                    .map(|(k, p)| Output::poly(&format!("charpoly_a{k}"), p.clone())),
            );
        }
        if which != Formulas::Charpoly {
            out.extend(
                derived
                    .minors
                    .iter()
                    .enumerate()
                    .map(|(k, p)| Output::poly(&format!("hurwitz_delta{}", k + 1), p.clone())),
            );
        }
    }
    if which == Formulas::Flutter || (which == Formulas::All && modes == 2) {
        let f = TwoModeFlutter::derive()?;
        out.push(
            Output::sqrt_of("flutter_p1_cr", f.p1_cr_squared).with_latex("p_{1,\\mathrm{cr}}"),
        );
        out.push(
            Output::sqrt_of("flutter_omega", f.omega_squared).with_latex("\\omega_{\\mathrm{cr}}"),
        );
    }
    Ok(out)
}

/// Compiles outputs over the panel parameters, with generated code's parameter names.
pub fn compile_panel(outputs: &[Output]) -> Result<Tape> {
    let vars: Vec<&str> = PARAMETERS.iter().map(|(v, _)| *v).collect();
    let mut tape = compile(outputs, &vars, &[PI])?;
    tape.inputs = PARAMETERS.iter().map(|(_, p)| p.to_string()).collect();
    Ok(tape)
}

/// Generated source code for the panel's formulas, with a header saying what it is.
pub fn panel_code(
    modes: usize,
    which: Formulas,
    language: Language,
    command: &str,
) -> Result<String> {
    let outputs = panel_formulas(modes, which)?;
    let tape = compile_panel(&outputs)?;
    let n = 2 * modes;
    let about = format!(
        "{command}\n\
         Formulas of the {modes}-mode heated-panel model (Cao & Yao 2019; Galerkin modes sin(i*pi*x)), {n}x{n} Jacobian A:\n\
         charpoly_a{{k}}: coefficients of det(lambda*I - A) = a0*lambda^{n} + ... + a{n};\n\
         hurwitz_delta{{k}}: Hurwitz minors Delta_1..Delta_{n};\n\
         flutter_p1_cr, flutter_omega (2 modes): flutter pressure and frequency from Delta_3 = 0.\n\
         Parameters (all dimensionless): p1 aerodynamic pressure, p2 aerodynamic damping, r_t thermal load R_T."
    );
    Ok(generate(&tape, &outputs, language, &about))
}
