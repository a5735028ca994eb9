//! Code generation from a tape: Rust, C, Python and Julia functions, one per output, each
//! computing only the instructions its output needs; and LaTeX from the polynomials.

use super::names::comment_text;
pub use super::names::{argument_name, C_RESERVED, JULIA_RESERVED, PYTHON_RESERVED, RUST_RESERVED};
use super::tape::{Constant, Instr, Slot, Tape};
use super::Output;

/// A target language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// A single Rust file, no crates.
    Rust,
    /// C99, needs only `math.h`.
    C,
    /// Python 3, standard library only.
    Python,
    /// Julia.
    Julia,
    /// LaTeX equations.
    Latex,
}

/// Syntax of one language.
struct Syntax {
    comment: &'static str,
    pi: &'static str,
    sqrt: &'static str,
    infinity: &'static str,
}

impl Language {
    fn syntax(self) -> Syntax {
        match self {
            Language::Rust => Syntax {
                // The header is the file's inner doc comment.
                comment: "//!",
                pi: "std::f64::consts::PI",
                sqrt: ".sqrt()",
                infinity: "f64::INFINITY",
            },
            Language::C => Syntax {
                comment: "//",
                pi: "M_PI",
                sqrt: "sqrt",
                infinity: "INFINITY",
            },
            Language::Python => Syntax {
                comment: "#",
                pi: "math.pi",
                sqrt: "_sqrt",
                infinity: "math.inf",
            },
            Language::Julia => Syntax {
                comment: "#",
                pi: "pi",
                sqrt: "sqrt",
                infinity: "Inf",
            },
            Language::Latex => Syntax {
                comment: "%",
                pi: "\\pi",
                sqrt: "\\sqrt",
                infinity: "\\infty",
            },
        }
    }
}

/// The mathematical symbol of an output: its own, or by its name `charpoly_a3` is `a_{3}`,
/// `hurwitz_delta3` is `\Delta_{3}`, anything else `\mathrm{name}`.
fn latex_symbol(output: &Output) -> String {
    let name = output.name.as_str();
    if let Some(symbol) = &output.latex {
        symbol.clone()
    } else if let Some(k) = name.strip_prefix("charpoly_a") {
        format!("a_{{{k}}}")
    } else if let Some(k) = name.strip_prefix("hurwitz_delta") {
        format!("\\Delta_{{{k}}}")
    } else {
        format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
    }
}

/// A float literal that parses back to the same `f64` in every target language; a value
/// beyond the range of `f64` is the language's infinity (the header says which constants).
fn literal(x: f64, language: Language) -> String {
    if x.is_infinite() {
        let infinity = language.syntax().infinity;
        return if x > 0.0 {
            infinity.to_string()
        } else {
            format!("(-{infinity})")
        };
    }
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn operand(tape: &Tape, s: Slot, language: Language) -> String {
    match s {
        Slot::Input(i) => tape.inputs[i].clone(),
        Slot::Constant(c) => match &tape.constants[c] {
            Constant::Named { name, value } if name == "pi" && *value == std::f64::consts::PI => {
                language.syntax().pi.to_string()
            }
            Constant::Named { value, .. } => literal(*value, language),
            Constant::Rational(r) => literal(hopf_poly::rational_to_f64(r), language),
        },
        Slot::Temp(t) => format!("t{t}"),
    }
}

fn expression(tape: &Tape, i: &Instr, language: Language) -> String {
    let o = |s: Slot| operand(tape, s, language);
    match *i {
        Instr::Add(a, b) => format!("{} + {}", o(a), o(b)),
        Instr::Sub(a, b) => format!("{} - {}", o(a), o(b)),
        Instr::Mul(a, b) => format!("{} * {}", o(a), o(b)),
        Instr::Sqrt(a) if language == Language::Rust => format!("({}).sqrt()", o(a)),
        Instr::Sqrt(a) => format!("{}({})", language.syntax().sqrt, o(a)),
    }
}

/// One function computing output `k`.
fn function(tape: &Tape, k: usize, name: &str, language: Language) -> String {
    let params = &tape.inputs;
    let mut body = String::new();
    for t in tape.needed_by(k) {
        let e = expression(tape, &tape.instrs[t], language);
        body += &match language {
            Language::Rust => format!("    let t{t} = {e};\n"),
            Language::C => format!("    const double t{t} = {e};\n"),
            Language::Python | Language::Julia => format!("    t{t} = {e}\n"),
            Language::Latex => String::new(),
        };
    }
    let result = operand(tape, tape.outputs[k], language);
    match language {
        Language::Rust => {
            let sig = params
                .iter()
                .map(|p| format!("{p}: f64"))
                .collect::<Vec<_>>()
                .join(", ");
            let silence = params
                .iter()
                .map(|p| p.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            format!("pub fn {name}({sig}) -> f64 {{\n    let _ = ({silence});\n{body}    {result}\n}}\n")
        }
        Language::C => {
            let sig = params
                .iter()
                .map(|p| format!("double {p}"))
                .collect::<Vec<_>>()
                .join(", ");
            format!("double {name}({sig}) {{\n{body}    return {result};\n}}\n")
        }
        Language::Python => format!(
            "def {name}({}):\n{body}    return {result}\n",
            params.join(", ")
        ),
        Language::Julia => format!(
            "function {name}({})\n{body}    return {result}\nend\n",
            params.join(", ")
        ),
        Language::Latex => String::new(),
    }
}

/// The header lines that say which inputs are renamed (see [`argument_name`]) and which
/// constants are beyond `f64`, empty where none is.
fn caveats(tape: &Tape, language: Language) -> Vec<String> {
    let mut lines = Vec::new();
    let renamed: Vec<String> = tape
        .inputs
        .iter()
        .map(|n| (n, argument_name(n, language)))
        .filter(|(n, a)| n != &a)
        .map(|(n, a)| format!("{n} -> {a}"))
        .collect();
    if !renamed.is_empty() {
        lines.push(format!(
            "Arguments renamed (a keyword or reserved name of the language, a name the code uses \
             such as the temporaries t0, t1.., or a name ending in `_`, gets `_` appended): {}.",
            renamed.join(", ")
        ));
    }
    let beyond: Vec<String> = tape
        .constants
        .iter()
        .filter_map(|c| match c {
            Constant::Rational(r) if hopf_poly::rational_to_f64(r).is_infinite() => {
                let text = r.to_string();
                Some(if text.chars().count() > 40 {
                    format!("{}... ({} digits)", &text[..37], text.len())
                } else {
                    text
                })
            }
            _ => None,
        })
        .collect();
    if !beyond.is_empty() {
        lines.push(format!(
            "Constants beyond the range of f64, written as infinity: {}.",
            beyond.join(", ")
        ));
    }
    lines
}

/// The whole file for `outputs` compiled into `tape`, with a header comment `about` (every
/// control or bidirectional formatting character shown as `<U+XXXX>`); inputs that would clash
/// with the language are renamed by [`argument_name`], as the header states.
pub fn generate(tape: &Tape, outputs: &[Output], language: Language, about: &str) -> String {
    let syntax = language.syntax();
    let mut out = String::new();
    let renamed = Tape {
        inputs: tape
            .inputs
            .iter()
            .map(|n| argument_name(n, language))
            .collect(),
        ..tape.clone()
    };
    let header = about
        .lines()
        .map(str::to_string)
        .chain(caveats(tape, language));
    for line in header {
        out += &format!("{} {}\n", syntax.comment, comment_text(&line, language));
    }
    let tape = &renamed;
    out += &format!(
        "{} Generated by hopf {} from exact polynomials (Horner form, shared subexpressions); do not edit.\n",
        syntax.comment,
        env!("CARGO_PKG_VERSION")
    );
    match language {
        Language::Rust => out += "#![allow(clippy::all, dead_code, unused_parens)]\n",
        Language::C => out += "#define _USE_MATH_DEFINES\n#include <math.h>\n#ifndef M_PI\n#define M_PI 3.14159265358979323846\n#endif\n",
        Language::Python => {
            out += "import math\n\n\n";
            out += "def _sqrt(x):\n    \"\"\"math.sqrt for numbers; elementwise for numpy arrays (every function here is numpy-friendly).\"\"\"\n";
            out += "    return math.sqrt(x) if isinstance(x, (int, float)) else x ** 0.5\n";
        }
        Language::Julia | Language::Latex => {}
    }
    if language == Language::Latex {
        out += "\\begin{align*}\n";
        for (k, o) in outputs.iter().enumerate() {
            let body = o.poly.to_latex();
            let body = if o.sqrt {
                format!("\\sqrt{{{body}}}")
            } else {
                body
            };
            let end = if k + 1 == outputs.len() { "" } else { " \\\\" };
            out += &format!("{} &= {body}{end}\n", latex_symbol(o));
        }
        out += "\\end{align*}\n";
        return out;
    }
    for (k, o) in outputs.iter().enumerate() {
        out.push('\n');
        out += &function(tape, k, &o.name, language);
    }
    out
}
