//! `hopf codegen`: the panel's formulas as source code or LaTeX.

use hopf_eval::compile::codegen::{generate, Language};
use hopf_model::model_formulas;
use hopf_panel::formulas::panel_code;

use crate::cli::{CodegenArgs, WhatArg};
use crate::convert::{formulas, language};
use crate::inputs::read_model_file;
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
    let file = read_model_file(path)?;
    let (name, model) = (&file.name, &file.model);
    let which = match args.what {
        WhatArg::Charpoly => hopf_model::Formulas::Charpoly,
        WhatArg::Hurwitz => hopf_model::Formulas::Hurwitz,
        WhatArg::All => hopf_model::Formulas::All,
        WhatArg::Flutter => return Err(Failure::input(
            "--what flutter is the panel's closed form; for a model use charpoly, hurwitz or all",
        )),
    };
    let formulas = model_formulas(model, which).map_err(|e| Failure::from_error(name, &e))?;
    let cleared = match &formulas.denominator {
        None => String::new(),
        Some(d) => format!("Denominators cleared: these are the quantities of D*J with D = {d} (same signs where D > 0).\n"),
    };
    let liu = match &formulas.liu {
        None => String::new(),
        Some(c) => {
            let positive: Vec<String> = c.positive.iter().map(|l| format!("{l} > 0")).collect();
            format!(
                "Hopf conditions (Liu): Delta_{} = 0 with {}; there omega^2 = numerator / denominator.\n",
                c.zero_minor,
                positive.join(", ")
            )
        }
    };
    let about = format!(
        "hopf codegen --lang {} --model {name} --what {}\n\
         Formulas of the model \"{}\" at its equilibrium (Jacobian J):\n\
         charpoly_a{{k}}: coefficients of det(lambda*I - J); hurwitz_delta{{k}}: Hurwitz minors.\n{cleared}{liu}\
         Inputs: {}.",
        format!("{:?}", args.lang).to_lowercase(),
        format!("{:?}", args.what).to_lowercase(),
        model.name,
        formulas.inputs.join(", ")
    );
    Ok(generate(
        &formulas.tape,
        &formulas.outputs,
        language,
        &about,
    ))
}
