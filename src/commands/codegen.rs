//! `hopf codegen`: the panel's formulas as source code or LaTeX.

use hopf_eval::compile::codegen::{generate, Language};
use hopf_eval::compile::{compile, Output, PI};
use hopf_panel::formulas::panel_code;

use crate::cli::{CodegenArgs, WhatArg};
use crate::convert::{formulas, language};
use crate::failure::{Failure, Outcome};

/// Generates the file and returns it whole.
pub fn run(args: &CodegenArgs) -> Outcome {
    let language = language(args.lang);
    let (which, what) = formulas(args.what);
    if let Some(path) = &args.model {
        return model_code(path, args, language);
    }
    let command = format!(
        "hopf codegen --lang {} --modes {} --what {what}",
        format!("{:?}", args.lang).to_lowercase(),
        args.modes
    );
    panel_code(args.modes as usize, which, language, &command).map_err(Failure::input)
}

/// The model's coefficients, minors and Liu's `omega^2` (numerator and denominator) as code.
fn model_code(path: &std::path::Path, args: &CodegenArgs, language: Language) -> Outcome {
    let (name, model) = super::model::load(path)?;
    let analysis = model
        .analyse(1e6)
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let h = &analysis.hurwitz;
    let mut outputs: Vec<Output> = Vec::new();
    if matches!(args.what, WhatArg::Charpoly | WhatArg::All) {
        outputs.extend(
            h.coefficients
                .iter()
                .enumerate()
                .map(|(k, p)| Output::poly(&format!("charpoly_a{k}"), p.clone())),
        );
    }
    if matches!(args.what, WhatArg::Hurwitz | WhatArg::All) {
        outputs.extend(
            h.minors
                .iter()
                .enumerate()
                .map(|(k, p)| Output::poly(&format!("hurwitz_delta{}", k + 1), p.clone())),
        );
    }
    if args.what == WhatArg::Flutter {
        return Err(Failure::input(
            "--what flutter is the panel's closed form; for a model use charpoly, hurwitz or all",
        ));
    }
    let mut liu = String::new();
    if let (WhatArg::All, Some(c)) = (args.what, &h.hopf) {
        if let Some(w) = &c.omega_squared {
            outputs.push(Output::poly(
                "hopf_omega_squared_numerator",
                w.numerator().clone(),
            ));
            outputs.push(Output::poly(
                "hopf_omega_squared_denominator",
                w.denominator().clone(),
            ));
        }
        let n = h.coefficients.len() - 1;
        let positive: Vec<String> = c.positive.iter().map(|(l, _)| format!("{l} > 0")).collect();
        liu = format!(
            "Hopf conditions (Liu): Delta_{} = 0 with {}; there omega^2 = numerator / denominator.\n",
            n - 1,
            positive.join(", ")
        );
    }
    let inputs: Vec<String> = analysis
        .linearisation
        .cleared
        .vars()
        .names()
        .iter()
        .filter(|v| v.as_str() != hopf_derive::model::PI_NAME)
        .filter(|v| outputs.iter().any(|o| o.poly.degree_in(v) > 0))
        .cloned()
        .collect();
    let input_refs: Vec<&str> = inputs.iter().map(String::as_str).collect();
    // Written over the variables they use (a reduced root symbol drops out).
    let used =
        hopf_poly::VarMap::new(&[input_refs.clone(), vec![hopf_derive::model::PI_NAME]].concat());
    for o in &mut outputs {
        o.poly = o
            .poly
            .with_vars(&used)
            .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    }
    let tape = compile(&outputs, &input_refs, &[PI])
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let d = &analysis.linearisation.denominator;
    let cleared = if d.is_constant() {
        String::new()
    } else {
        format!("Denominators cleared: these are the quantities of D*J with D = {d} (same signs where D > 0).\n")
    };
    let about = format!(
        "hopf codegen --lang {} --model {name} --what {}\n\
         Formulas of the model \"{}\" at its equilibrium (Jacobian J):\n\
         charpoly_a{{k}}: coefficients of det(lambda*I - J); hurwitz_delta{{k}}: Hurwitz minors.\n{cleared}{liu}\
         Inputs: {}.",
        format!("{:?}", args.lang).to_lowercase(),
        format!("{:?}", args.what).to_lowercase(),
        model.name,
        inputs.join(", ")
    );
    Ok(generate(&tape, &outputs, language, &about))
}
