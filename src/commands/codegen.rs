//! `hopf codegen`: the panel's formulas as source code or LaTeX.

use hopf_eval::compile::codegen::{generate, Language};
use hopf_model::model_formulas;
use hopf_panel::formulas::panel_code;
use hopf_report::model::formulas_header;

use crate::cli::{CodegenArgs, WhatArg};
use crate::convert::{formulas, language};
use crate::failure::{Failure, Outcome};
use crate::inputs::read_model_file;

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
    let command = format!(
        "hopf codegen --lang {} --model {name} --what {}",
        format!("{:?}", args.lang).to_lowercase(),
        format!("{:?}", args.what).to_lowercase()
    );
    let about = formulas_header(&command, &model.name, &formulas);
    Ok(generate(
        &formulas.tape,
        &formulas.outputs,
        language,
        &about,
    ))
}
