//! `hopf codegen`: the panel's formulas as source code or LaTeX.

use hopf_eval::compile::codegen::Language;
use hopf_panel::formulas::{panel_code, Formulas};

use crate::cli::{CodegenArgs, LanguageArg, WhatArg};
use crate::failure::{Failure, Outcome};

/// Generates the file and returns it whole.
pub fn run(args: &CodegenArgs) -> Outcome {
    let language = match args.lang {
        LanguageArg::Rust => Language::Rust,
        LanguageArg::C => Language::C,
        LanguageArg::Python => Language::Python,
        LanguageArg::Julia => Language::Julia,
        LanguageArg::Latex => Language::Latex,
    };
    let (which, what) = match args.what {
        WhatArg::Charpoly => (Formulas::Charpoly, "charpoly"),
        WhatArg::Hurwitz => (Formulas::Hurwitz, "hurwitz"),
        WhatArg::Flutter => (Formulas::Flutter, "flutter"),
        WhatArg::All => (Formulas::All, "all"),
    };
    let command = format!(
        "hopf codegen --lang {} --modes {} --what {what}",
        format!("{:?}", args.lang).to_lowercase(),
        args.modes
    );
    panel_code(args.modes as usize, which, language, &command).map_err(Failure::input)
}
