//! The CLI's enums as the libraries': methods, analyses, algorithms, languages, report forms.

use hopf_derive::Algorithm;
use hopf_eval::compile::codegen::Language;
use hopf_panel::config::Analysis;
use hopf_panel::formulas::Formulas;
use hopf_panel::Method;

use crate::cli::{AlgorithmArg, LanguageArg, MethodArg, SymbolicFormat, WhatArg};

/// The CLI's method name as the solver's.
pub fn method(m: MethodArg) -> Method {
    match m {
        MethodArg::ClosedForm => Method::ClosedForm,
        MethodArg::Hurwitz => Method::Hurwitz,
        MethodArg::Eigen => Method::Eigen,
        MethodArg::EigenBrent => Method::EigenBrent,
        MethodArg::Bialternate => Method::Bialternate,
    }
}

/// The analysis `--matched` asks for.
pub fn analysis(matched: bool) -> Analysis {
    if matched {
        Analysis::Matched
    } else {
        Analysis::Unmatched
    }
}

/// The CLI's algorithm name as the library's.
pub fn algorithm(a: AlgorithmArg) -> Algorithm {
    match a {
        AlgorithmArg::Auto => Algorithm::Auto,
        AlgorithmArg::Modular => Algorithm::Modular,
        AlgorithmArg::Bareiss => Algorithm::Bareiss,
    }
}

/// The CLI's language as the code generator's.
pub fn language(l: LanguageArg) -> Language {
    match l {
        LanguageArg::Rust => Language::Rust,
        LanguageArg::C => Language::C,
        LanguageArg::Python => Language::Python,
        LanguageArg::Julia => Language::Julia,
        LanguageArg::Latex => Language::Latex,
    }
}

/// The CLI's `--what` as the panel's formulas, with its name on the command line.
pub fn formulas(w: WhatArg) -> (Formulas, &'static str) {
    match w {
        WhatArg::Charpoly => (Formulas::Charpoly, "charpoly"),
        WhatArg::Hurwitz => (Formulas::Hurwitz, "hurwitz"),
        WhatArg::Flutter => (Formulas::Flutter, "flutter"),
        WhatArg::All => (Formulas::All, "all"),
    }
}

/// The CLI's `--format` of a symbolic report as the renderer's.
pub fn symbolic_format(f: SymbolicFormat) -> hopf_report::SymbolicFormat {
    match f {
        SymbolicFormat::Text => hopf_report::SymbolicFormat::Text,
        SymbolicFormat::Latex => hopf_report::SymbolicFormat::Latex,
        SymbolicFormat::Json => hopf_report::SymbolicFormat::Json,
        SymbolicFormat::Smtlib => hopf_report::SymbolicFormat::Smtlib,
    }
}
