//! Text, LaTeX and JSON reports of a Hurwitz analysis (shared by `hurwitz` and `derive`).

use hopf_derive::{HurwitzAnalysis, Relation};
use hopf_poly::Poly;
use serde::Serialize;

use crate::cli::SymbolicFormat;

/// The JSON shape that scripts read: every polynomial in SymPy syntax.
#[derive(Serialize)]
struct SymbolicJson {
    variables: Vec<String>,
    charpoly: Vec<String>,
    hurwitz: Vec<String>,
}

/// The report of `analysis` in `format`; `title` heads the text and LaTeX forms.
pub fn render(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    title: &str,
    format: SymbolicFormat,
) -> String {
    match format {
        SymbolicFormat::Json => json(analysis, variables),
        SymbolicFormat::Text => text(analysis, variables, title),
        SymbolicFormat::Latex => latex(analysis, title),
    }
}

fn json(analysis: &HurwitzAnalysis, variables: &[String]) -> String {
    let doc = SymbolicJson {
        variables: variables.to_vec(),
        charpoly: analysis.coefficients.iter().map(Poly::to_sympy).collect(),
        hurwitz: analysis.minors.iter().map(Poly::to_sympy).collect(),
    };
    let mut s = serde_json::to_string_pretty(&doc).expect("strings serialise");
    s.push('\n');
    s
}

fn text(analysis: &HurwitzAnalysis, variables: &[String], title: &str) -> String {
    let n = analysis.coefficients.len() - 1;
    let mut out = format!("{title}\nVariables: {}\n\n", variables.join(", "));
    out += &format!(
        "Characteristic polynomial det(lambda*I - A) = a0*lambda^{n} + a1*lambda^{} + ... + a{n}\n",
        n.saturating_sub(1)
    );
    for (k, a) in analysis.coefficients.iter().enumerate() {
        out += &format!("  a{k} = {a}\n");
    }
    out += "\nHurwitz minors\n";
    for (k, d) in analysis.minors.iter().enumerate() {
        out += &format!("  Delta_{} = {d}   [{} terms]\n", k + 1, d.nterms());
    }
    out += "\nTheorem 2: a pair of purely imaginary roots, all other roots with negative real parts, iff\n";
    for c in &analysis.conditions {
        let rel = match c.relation {
            Relation::Positive => "> 0",
            Relation::Zero => "= 0",
        };
        out += &format!("  {} {rel}\n", c.label);
    }
    if let Some(w) = &analysis.omega_squared {
        let lower = |k: isize| {
            if k <= 0 {
                "1".to_string()
            } else {
                format!("Delta_{k}")
            }
        };
        out += &format!(
            "\nTheorem 3: there, omega^2 = {} / {} * a{n} = ({}) / ({})\n",
            lower(n as isize - 3),
            lower(n as isize - 2),
            w.numerator(),
            w.denominator()
        );
    }
    out
}

fn latex(analysis: &HurwitzAnalysis, title: &str) -> String {
    let mut out = format!("% {title}\n\\begin{{align*}}\n");
    let n = analysis.coefficients.len();
    for (k, a) in analysis.coefficients.iter().enumerate() {
        out += &format!("a_{{{k}}} &= {} \\\\\n", a.to_latex());
    }
    for (k, d) in analysis.minors.iter().enumerate() {
        let end = if k + 1 == analysis.minors.len() {
            ""
        } else {
            " \\\\"
        };
        out += &format!("\\Delta_{{{}}} &= {}{end}\n", k + 1, d.to_latex());
    }
    debug_assert!(n > 0);
    out += "\\end{align*}\n";
    out
}
