//! Text, LaTeX and JSON reports of a Hurwitz analysis (shared by `hurwitz` and `derive`):
//! coefficients, minors, and Liu's Hopf conditions with omega^2.

use hopf_derive::{omega_squared_quantities, HopfConditions, HurwitzAnalysis, StrippedCondition};
use hopf_panel::PANEL_PARAMETERS;

use crate::schema::hurwitz::HurwitzJson;
use crate::schema::to_json_text;
use crate::SymbolicFormat;

/// How much of the conditions without their constant and monomial factors a report prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stripped {
    /// The factors, their signs, and the rests (`F`, `P_a4`, ...) in full.
    WithRests,
    /// The Hopf condition's factors and their signs; its rest `F` is the minor above divided
    /// by them (the panel's `hopf derive`, whose minors are large: printing them twice, and
    /// splitting every condition, would double its printing time).
    FactorsOnly,
}

/// The report of `analysis` in `format`; `title` heads the text and LaTeX forms.
pub fn render(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    title: &str,
    format: SymbolicFormat,
) -> String {
    render_stripped(analysis, variables, title, format, Stripped::WithRests)
}

fn render_stripped(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    title: &str,
    format: SymbolicFormat,
    stripped: Stripped,
) -> String {
    match format {
        SymbolicFormat::Json => {
            to_json_text(&HurwitzJson::of_stripped(analysis, variables, stripped))
        }
        SymbolicFormat::Text => text(analysis, variables, title, stripped),
        SymbolicFormat::Latex => latex(analysis, title),
        SymbolicFormat::Smtlib => crate::smtlib::formula(analysis, variables, title, &[], &[]),
    }
}

/// The report of the `modes`-mode panel's derived `analysis` in `format`.
pub fn panel_report(analysis: &HurwitzAnalysis, modes: usize, format: SymbolicFormat) -> String {
    let title = format!(
        "Hurwitz analysis of the {modes}-mode panel Jacobian ({0}x{0}, Galerkin modes sin(i*pi*x))",
        2 * modes
    );
    let variables: Vec<String> = PANEL_PARAMETERS.iter().map(|s| s.to_string()).collect();
    render_stripped(analysis, &variables, &title, format, Stripped::FactorsOnly)
}

/// The report of the `analysis` of the matrix over `variables` read from the file `name`, in
/// `format`.
pub fn matrix_report(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    name: &str,
    format: SymbolicFormat,
) -> String {
    let n = analysis.coefficients.len() - 1;
    let title = format!("Hurwitz analysis of the {n}x{n} matrix in {name}");
    render(analysis, variables, &title, format)
}

/// The JSON report as a value, for callers that add keys (a document can instead embed
/// [`HurwitzJson`] with `#[serde(flatten)]`).
pub fn json_value(analysis: &HurwitzAnalysis, variables: &[String]) -> serde_json::Value {
    serde_json::to_value(HurwitzJson::of(analysis, variables)).expect("strings serialise")
}

/// `omega^2 = a4 * Delta_1 / Delta_2` in words for degree `n`.
fn omega_formula(n: usize) -> String {
    let (numerator, denominator) = omega_squared_quantities(n).expect("n >= 2");
    let top: Vec<String> = numerator.iter().map(|q| q.label()).collect();
    match denominator {
        Some(q) => format!("{} / {}", top.join(" * "), q.label()),
        None => top.join(" * "),
    }
}

fn text(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    title: &str,
    stripped: Stripped,
) -> String {
    let n = analysis.coefficients.len() - 1;
    let mut out = format!("{title}\nVariables: {}\n\n", variables.join(", "));
    let shape = match n {
        1 => "a0*lambda + a1".to_string(),
        2 => "a0*lambda^2 + a1*lambda + a2".to_string(),
        _ => format!("a0*lambda^{n} + a1*lambda^{} + ... + a{n}", n - 1),
    };
    out += &format!("Characteristic polynomial det(lambda*I - A) = {shape}\n");
    for (k, a) in analysis.coefficients.iter().enumerate() {
        out += &format!("  a{k} = {a}\n");
    }
    out += &format!(
        "\nHurwitz minors (derived by the {} route)\n",
        analysis.route.name()
    );
    for (k, d) in analysis.minors.iter().enumerate() {
        out += &format!("  Delta_{} = {d}   [{} terms]\n", k + 1, d.nterms());
    }
    out += "\n";
    out += &match &analysis.hopf {
        None => "Hopf conditions: a 1x1 matrix has the single real eigenvalue lambda = -a1, so there is \
                 no pair of purely imaginary roots and no Hopf bifurcation.\n"
            .to_string(),
        Some(h) => hopf_text(h, n, stripped),
    };
    out
}

fn hopf_text(h: &HopfConditions, n: usize, stripped: Stripped) -> String {
    let mut out = String::from(
        "Hopf conditions (Liu): a pair of purely imaginary roots +-i*omega, all other roots with \
         negative real parts, iff\n",
    );
    out += &format!("  Delta_{} = 0\n", n - 1);
    for (label, _) in &h.positive {
        out += &format!("  {label} > 0\n");
    }
    out += &match &h.omega_squared {
        Some(w) if w.denominator().is_constant() && w.denominator() == &w.denominator().one() => {
            format!("There omega^2 = {} = {}\n", omega_formula(n), w.numerator())
        }
        Some(w) => format!(
            "There omega^2 = {} = ({}) / ({})\n",
            omega_formula(n),
            w.numerator(),
            w.denominator()
        ),
        None => format!(
            "Delta_{} vanishes identically, so these conditions never hold.\n",
            n - 2
        ),
    };
    out += &stripped_text(h, n, stripped);
    out
}

/// The conditions without their constant and monomial factors, with the signs of what was
/// removed; empty when no condition has such a factor.
fn stripped_text(h: &HopfConditions, n: usize, detail: Stripped) -> String {
    let (zero, positive) = stripped_conditions(h, detail);
    let zero_label = format!("Delta_{}", n - 1);
    let named = std::iter::once((zero_label, "F".to_string(), &zero, true)).chain(
        positive
            .iter()
            .map(|(label, s)| (label.clone(), format!("P_{label}"), s, false)),
    );
    let mut lines = String::new();
    let mut rests = String::new();
    for (label, name, s, vanishes) in named {
        if s.is_trivial() || s.terms == 0 {
            continue;
        }
        let constant_rest = s.terms == 1;
        let odd = if s.odd.is_constant() {
            String::new()
        } else {
            s.odd.to_string()
        };
        let relation = if s.positive_sign().is_gt() { ">" } else { "<" };
        let reduced = match (vanishes, constant_rest) {
            (true, false) => format!("{label} = 0 iff {name} = 0"),
            (true, true) => format!("{label} = 0 only where a variable of the monomial is 0"),
            (false, false) if odd.is_empty() => format!("{label} > 0 iff {name} {relation} 0"),
            (false, false) => format!("{label} > 0 iff {odd}*{name} {relation} 0"),
            (false, true) if !odd.is_empty() => format!("{label} > 0 iff {odd} {relation} 0"),
            (false, true) if relation == ">" => format!("{label} > 0 holds"),
            (false, true) => format!("{label} > 0 never holds"),
        };
        let product = if constant_rest {
            removed_factors(s)
        } else {
            format!("{} * {name}", removed_factors(s))
        };
        lines += &format!(
            "  {label} = {product}, so {reduced} ({})\n",
            removed_signs(s, vanishes)
        );
        if let (false, Some(rest)) = (constant_rest, &s.rest) {
            rests += &format!("  {name} = {rest}\n");
        }
    }
    if lines.is_empty() {
        return lines;
    }
    if detail == Stripped::FactorsOnly {
        rests = "  (F is the minor above divided by these factors; `hopf hurwitz` on the matrix prints it, and every other condition so)\n".to_string();
    }
    format!(
        "\nWithout their constant and monomial factors (where no variable of a monomial is 0):\n{lines}{rests}"
    )
}

/// The conditions split for a report: all with their rests, or (`FactorsOnly`) the Hopf
/// condition's factors alone (what the panel's report needs: at N = 7 its printing goes from
/// 0.07 s to 0.10-0.15 s of a 0.6 s `hopf derive --modes 7 --time`, release build, shared
/// 2-core machine; splitting every condition with its rest took 0.3-0.5 s).
pub(crate) fn stripped_conditions(
    h: &HopfConditions,
    detail: Stripped,
) -> (StrippedCondition, Vec<(String, StrippedCondition)>) {
    match detail {
        Stripped::WithRests => h.stripped(true),
        Stripped::FactorsOnly => (StrippedCondition::of(&h.zero, false), Vec::new()),
    }
}

/// `constant*monomial` as printed (`4*p2^2`, `-2`, `-k^3`).
fn removed_factors(s: &StrippedCondition) -> String {
    s.monomial.scale(&s.constant).to_string()
}

/// The signs of the removed factors: `4 > 0; p2^2 > 0`, `k^3 has the sign of k`; for a
/// condition that must vanish, an odd monomial is only not zero.
fn removed_signs(s: &StrippedCondition, vanishes: bool) -> String {
    let mut signs = Vec::new();
    if !is_one(&s.constant) {
        let relation = if s.positive_sign().is_gt() { ">" } else { "<" };
        signs.push(format!(
            "{} {relation} 0",
            s.monomial.constant(s.constant.clone())
        ));
    }
    if !s.monomial.is_constant() {
        signs.push(if s.odd.is_constant() {
            format!("{} > 0", s.monomial)
        } else if vanishes {
            format!("{} != 0", s.monomial)
        } else if s.odd == s.monomial {
            format!("{} kept in the condition", s.monomial)
        } else {
            format!("{} has the sign of {}", s.monomial, s.odd)
        });
    }
    signs.join("; ")
}

fn is_one(c: &hopf_poly::BigRational) -> bool {
    c == &hopf_poly::rational(1)
}

fn latex(analysis: &HurwitzAnalysis, title: &str) -> String {
    let mut lines: Vec<String> = analysis
        .coefficients
        .iter()
        .enumerate()
        .map(|(k, a)| format!("a_{{{k}}} &= {}", a.to_latex()))
        .collect();
    lines.extend(
        analysis
            .minors
            .iter()
            .enumerate()
            .map(|(k, d)| format!("\\Delta_{{{}}} &= {}", k + 1, d.to_latex())),
    );
    let n = analysis.coefficients.len() - 1;
    let mut out = format!(
        "% {title}\n\\begin{{align*}}\n{}\n\\end{{align*}}\n",
        lines.join(" \\\\\n")
    );
    out += &match &analysis.hopf {
        None => "% n = 1: no pair of purely imaginary roots, no Hopf bifurcation.\n".to_string(),
        Some(h) => {
            let mut conditions = vec![format!("\\Delta_{{{}}} = 0", n - 1)];
            conditions.extend(h.positive.iter().map(
                |(label, _)| match label.strip_prefix("Delta_") {
                    Some(k) => format!("\\Delta_{{{k}}} > 0"),
                    None => format!("a_{{{}}} > 0", &label[1..]),
                },
            ));
            let mut s = format!(
                "% Hopf conditions (Liu): a pair of purely imaginary roots, all others in the open left half-plane, iff\n\\[ {} \\]\n",
                conditions.join(",\\quad ")
            );
            if let Some(w) = &h.omega_squared {
                let (top, bottom) = (w.numerator().to_latex(), w.denominator().to_latex());
                s += &if bottom == "1" {
                    format!("\\[ \\omega^2 = {top} \\]\n")
                } else {
                    format!("\\[ \\omega^2 = \\frac{{{top}}}{{{bottom}}} \\]\n")
                };
            }
            s
        }
    };
    out
}

/// The time each stage of a derivation took, then `printing` (the report's own), as a table
/// with `decimals` digits of seconds (4 for the panel's derivations; 6 shows the stages of a
/// small matrix, which take microseconds).
pub fn stage_table(
    stages: &[(String, std::time::Duration)],
    printing: std::time::Duration,
    decimals: usize,
) -> String {
    let (width, header) = (decimals + 5, decimals + 63);
    let mut table = format!("{:<header$}seconds\n", "stage");
    let rows = stages
        .iter()
        .map(|(stage, took)| (stage.as_str(), took))
        .chain([("printing the report", &printing)]);
    for (stage, took) in rows {
        table += &format!("{stage:<66} {:>width$.decimals$}\n", took.as_secs_f64());
    }
    table
}
