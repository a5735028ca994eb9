//! Liu's Hopf conditions and the Routh-Hurwitz stability conditions of a Hurwitz analysis as
//! an SMT-LIB 2 formula over the reals (logic `QF_NRA`), for z3, cvc5 or a
//! quantifier-elimination tool to decide whether a Hopf point (or a stable point) exists.

use hopf_derive::HurwitzAnalysis;
use hopf_poly::{BigRational, Poly};
use num_traits::{One, Signed, Zero};

/// The formula of `analysis` over `variables` (each declared a real): it defines `hopf`
/// (Liu's conditions: `Delta_(n-1) = 0`, `a_n > 0`, `Delta_1 > 0`, ..., `Delta_(n-2) > 0`) and
/// `stable` (`a_n > 0`, `Delta_1 > 0`, ..., `Delta_(n-1) > 0`), asserts each variable of
/// `positive` above 0, asserts `hopf`, and asks `(check-sat)` then `(get-model)`.
/// `comments` are written as `;` lines after the title (assumptions of a model, say). The
/// polynomials are those of the analysis, exactly (rationals as `(/ n d)`, powers as
/// products).
///
/// ```
/// use hopf_poly::Poly;
/// let p = Poly::parse("lambda^2 + (b - 1)*lambda + a").unwrap();
/// let analysis = hopf_derive::analyse_polynomial(&p, "lambda").unwrap();
/// let vars = ["a".to_string(), "b".to_string()];
/// let text = hopf_report::smtlib::formula(&analysis, &vars, "x", &["a".to_string()], &[]);
/// assert!(text.contains("(declare-fun b () Real)"));
/// assert!(text.contains("(define-fun hopf () Bool (and (= (+ b (- 1)) 0) (> a 0)))"));
/// assert!(text.contains("(assert (> a 0))\n(assert hopf)\n(check-sat)"));
/// ```
pub fn formula(
    analysis: &HurwitzAnalysis,
    variables: &[String],
    title: &str,
    positive: &[String],
    comments: &[String],
) -> String {
    let n = analysis.coefficients.len() - 1;
    let mut out = format!("; {title}\n");
    for c in comments {
        out += &format!("; {c}\n");
    }
    out += "; hopf: a pair of purely imaginary roots, every other root in the open left half-plane\n\
            ;   (Liu 1994): Delta_(n-1) = 0, a_n > 0, Delta_1 > 0, ..., Delta_(n-2) > 0.\n\
            ; stable: every root in the open left half-plane (Routh-Hurwitz): a_n > 0,\n\
            ;   Delta_1 > 0, ..., Delta_(n-1) > 0. The file asserts hopf; assert stable instead to\n\
            ;   ask for a stable point.\n";
    out += "(set-logic QF_NRA)\n";
    for v in variables {
        out += &format!("(declare-fun {} () Real)\n", symbol(v));
    }
    let hopf = match &analysis.hopf {
        Some(h) => {
            let mut parts = vec![format!("(= {} 0)", term(&h.zero))];
            parts.extend(h.positive.iter().map(|(_, p)| format!("(> {} 0)", term(p))));
            conjunction(&parts)
        }
        None => "false".to_string(),
    };
    out += &format!("(define-fun hopf () Bool {hopf})\n");
    let mut stable = vec![format!("(> {} 0)", term(&analysis.coefficients[n]))];
    stable.extend(
        analysis.minors[..n - 1]
            .iter()
            .map(|d| format!("(> {} 0)", term(d))),
    );
    out += &format!("(define-fun stable () Bool {})\n", conjunction(&stable));
    for v in positive {
        out += &format!("(assert (> {} 0))\n", symbol(v));
    }
    out += "(assert hopf)\n(check-sat)\n(get-model)\n";
    out
}

fn conjunction(parts: &[String]) -> String {
    match parts {
        [one] => one.clone(),
        _ => format!("(and {})", parts.join(" ")),
    }
}

/// A variable as an SMT-LIB symbol: as it is when it is a simple symbol, else quoted `|v|`.
fn symbol(v: &str) -> String {
    let simple = v.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && v.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    const RESERVED: [&str; 8] = [
        "and", "or", "not", "let", "true", "false", "ite", "distinct",
    ];
    if simple && !RESERVED.contains(&v) {
        v.to_string()
    } else {
        format!("|{v}|")
    }
}

/// A polynomial as an SMT-LIB term.
fn term(p: &Poly) -> String {
    let names = p.vars().names();
    let terms: Vec<String> = p
        .terms()
        .map(|(c, e)| {
            let constant = e.iter().all(|&k| k == 0);
            let minus_one = c == &-BigRational::one();
            let mut factors = Vec::new();
            if constant || !(c.is_one() || minus_one) {
                factors.push(number(c));
            }
            for (name, &k) in names.iter().zip(e) {
                factors.extend(std::iter::repeat_n(symbol(name), usize::from(k)));
            }
            let product = match factors.as_slice() {
                [one] => one.clone(),
                _ => format!("(* {})", factors.join(" ")),
            };
            if minus_one && !constant {
                format!("(- {product})")
            } else {
                product
            }
        })
        .collect();
    match terms.as_slice() {
        [] => "0".to_string(),
        [one] => one.clone(),
        _ => format!("(+ {})", terms.join(" ")),
    }
}

/// A rational as an SMT-LIB real term: `3`, `(- 3)`, `(/ 1 2)`, `(- (/ 1 2))`.
fn number(c: &BigRational) -> String {
    let magnitude = c.abs();
    let text = if magnitude.denom().is_one() {
        magnitude.numer().to_string()
    } else {
        format!("(/ {} {})", magnitude.numer(), magnitude.denom())
    };
    if c.is_negative() {
        format!("(- {text})")
    } else if c.is_zero() {
        "0".to_string()
    } else {
        text
    }
}
