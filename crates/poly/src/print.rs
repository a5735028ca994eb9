//! Printers: plain text (`^`), SymPy/Python (`**`) and LaTeX.

use std::fmt;

use num_rational::BigRational;
use num_traits::{One, Signed};

use crate::poly::Poly;

/// The output syntax of a printer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// `8/3*p1^2 - pi^4`: readable, and parsed back by `Poly::parse`.
    Plain,
    /// `8/3*p1**2 - pi**4`: valid input to `sympy.sympify` (pass the variable names as symbols;
    /// `pi` stays `pi`), and parsed back by `Poly::parse`.
    Sympy,
    /// `\frac{8}{3} p_{1}^{2} - \pi^{4}`: for pasting into a paper.
    Latex,
}

const GREEK: [&str; 34] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
    "Omega",
];

/// A variable name in LaTeX: Greek letters as commands, `R_T` as `R_{T}`, `p1` as `p_{1}`.
pub fn latex_name(name: &str) -> String {
    if let Some((base, sub)) = name.split_once('_') {
        if !base.is_empty() && !sub.is_empty() {
            return format!("{}_{{{}}}", latex_name(base), sub.replace('_', ","));
        }
    }
    let split = name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if split > 0 && split < name.len() {
        return format!("{}_{{{}}}", latex_name(&name[..split]), &name[split..]);
    }
    if GREEK.contains(&name) {
        format!("\\{name}")
    } else if name.chars().count() == 1 {
        name.to_string()
    } else {
        format!("\\mathit{{{name}}}")
    }
}

fn latex_number(c: &BigRational) -> String {
    if c.is_integer() {
        c.numer().to_string()
    } else {
        format!("\\frac{{{}}}{{{}}}", c.numer(), c.denom())
    }
}

impl Poly {
    /// The polynomial in the given syntax.
    pub fn print(&self, syntax: Syntax) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (k, (c, e)) in self.terms().enumerate() {
            let negative = c.is_negative();
            match (k, negative) {
                (0, true) => out.push('-'),
                (0, false) => {}
                (_, true) => out.push_str(" - "),
                (_, false) => out.push_str(" + "),
            }
            out.push_str(&self.term_text(&c.abs(), e, syntax));
        }
        out
    }

    /// One term with a non-negative coefficient.
    fn term_text(&self, c: &BigRational, e: &[u16], syntax: Syntax) -> String {
        let names = self.vars().names();
        let factors: Vec<String> = names
            .iter()
            .zip(e)
            .filter(|(_, &k)| k > 0)
            .map(|(name, &k)| match (syntax, k) {
                (Syntax::Latex, 1) => latex_name(name),
                (Syntax::Latex, _) => format!("{}^{{{k}}}", latex_name(name)),
                (_, 1) => name.clone(),
                (Syntax::Plain, _) => format!("{name}^{k}"),
                (Syntax::Sympy, _) => format!("{name}**{k}"),
            })
            .collect();
        let (sep, number) = match syntax {
            Syntax::Latex => (" ", latex_number(c)),
            _ => ("*", c.to_string()),
        };
        if factors.is_empty() {
            number
        } else if c.is_one() {
            factors.join(sep)
        } else {
            format!("{number}{sep}{}", factors.join(sep))
        }
    }

    /// Plain text (`^`).
    pub fn to_plain(&self) -> String {
        self.print(Syntax::Plain)
    }

    /// SymPy / Python syntax (`**`).
    pub fn to_sympy(&self) -> String {
        self.print(Syntax::Sympy)
    }

    /// LaTeX.
    pub fn to_latex(&self) -> String {
        self.print(Syntax::Latex)
    }
}

impl fmt::Display for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_plain())
    }
}
