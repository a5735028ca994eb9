//! Printers: plain text (`^`), SymPy/Python (`**`) and LaTeX.

use std::fmt;

use num_bigint::BigUint;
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

impl Poly {
    /// The polynomial in the given syntax.
    pub fn print(&self, syntax: Syntax) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        // Each variable's text once: `name` or `name^` / `name**` / LaTeX name, and the
        // separator between factors.
        let names: Vec<String> = match syntax {
            Syntax::Latex => self.vars().names().iter().map(|n| latex_name(n)).collect(),
            _ => self.vars().names().to_vec(),
        };
        let (sep, power) = match syntax {
            Syntax::Plain => ("*", "^"),
            Syntax::Sympy => ("*", "**"),
            Syntax::Latex => (" ", "^"),
        };
        let mut out = String::with_capacity(self.nterms() * 16);
        for (k, (c, e)) in self.terms().enumerate() {
            let negative = c.is_negative();
            out.push_str(match (k, negative) {
                (0, true) => "-",
                (0, false) => "",
                (_, true) => " - ",
                (_, false) => " + ",
            });
            let constant = e.iter().all(|&x| x == 0);
            let unit = c.numer().magnitude().is_one() && c.denom().is_one();
            if constant || !unit {
                push_number(&mut out, c, syntax);
                if !constant {
                    out.push_str(sep);
                }
            }
            let mut first = true;
            for (name, &x) in names.iter().zip(e).filter(|(_, &x)| x > 0) {
                if !first {
                    out.push_str(sep);
                }
                first = false;
                out.push_str(name);
                if x > 1 {
                    out.push_str(power);
                    if syntax == Syntax::Latex {
                        out.push('{');
                        push_u64(&mut out, u64::from(x));
                        out.push('}');
                    } else {
                        push_u64(&mut out, u64::from(x));
                    }
                }
            }
        }
        out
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

/// `|c|` in the number syntax of `syntax`: `n`, `n/d`, or LaTeX's `\frac{n}{d}`.
fn push_number(out: &mut String, c: &BigRational, syntax: Syntax) {
    let (n, d) = (c.numer().magnitude(), c.denom().magnitude());
    if d.is_one() {
        push_natural(out, n);
    } else if syntax == Syntax::Latex {
        out.push_str("\\frac{");
        push_natural(out, n);
        out.push_str("}{");
        push_natural(out, d);
        out.push('}');
    } else {
        push_natural(out, n);
        out.push('/');
        push_natural(out, d);
    }
}

/// 10^19, the largest power of ten below 2^64; at least 2^63, so no shift is needed for the
/// division by an invariant below.
const TEN_19: u64 = 10_000_000_000_000_000_000;

/// `floor((2^128 - 1) / TEN_19) - 2^64`: the reciprocal of Moller and Granlund's division by an
/// invariant integer ("Improved division by invariant integers", 2011, algorithm 4).
const TEN_19_RECIPROCAL: u64 = (u128::MAX / TEN_19 as u128 - (1u128 << 64)) as u64;

/// `(high 2^64 + low) / TEN_19` and the remainder, for `high < TEN_19`: two multiplications
/// instead of a 128-bit division.
#[inline(always)]
fn divide_by_ten_19(high: u64, low: u64) -> (u64, u64) {
    let numerator = (u128::from(high) << 64) | u128::from(low);
    let q = (u128::from(TEN_19_RECIPROCAL) * u128::from(high)).wrapping_add(numerator);
    let mut q1 = ((q >> 64) as u64).wrapping_add(1);
    let mut r = low.wrapping_sub(q1.wrapping_mul(TEN_19));
    if r > q as u64 {
        q1 = q1.wrapping_sub(1);
        r = r.wrapping_add(TEN_19);
    }
    if r >= TEN_19 {
        q1 += 1;
        r -= TEN_19;
    }
    (q1, r)
}

/// `n` in decimal: base-10^19 digits by repeated division of the limbs, then each digit.
fn push_natural(out: &mut String, n: &BigUint) {
    let mut limbs: Vec<u64> = n.iter_u64_digits().collect();
    let mut chunks = Vec::with_capacity(limbs.len() + 1);
    while limbs.len() > 1 {
        let mut remainder = 0u64;
        for limb in limbs.iter_mut().rev() {
            let (q, r) = divide_by_ten_19(remainder, *limb);
            *limb = q;
            remainder = r;
        }
        chunks.push(remainder);
        while limbs.last() == Some(&0) {
            limbs.pop();
        }
    }
    let top = limbs.first().copied().unwrap_or(0);
    let (top, low) = (top / TEN_19, top % TEN_19);
    if top > 0 {
        chunks.push(low);
        push_u64(out, top);
    } else {
        push_u64(out, low);
    }
    for &chunk in chunks.iter().rev() {
        push_padded(out, chunk);
    }
}

/// `x` in decimal.
fn push_u64(out: &mut String, x: u64) {
    let mut buffer = [0u8; 20];
    let mut i = buffer.len();
    let mut x = x;
    loop {
        i -= 1;
        buffer[i] = b'0' + (x % 10) as u8;
        x /= 10;
        if x == 0 {
            break;
        }
    }
    out.push_str(std::str::from_utf8(&buffer[i..]).expect("ASCII digits"));
}

/// `x < 10^19` in exactly 19 decimal digits (leading zeros kept).
fn push_padded(out: &mut String, x: u64) {
    let mut buffer = [b'0'; 19];
    let mut x = x;
    for digit in buffer.iter_mut().rev() {
        *digit = b'0' + (x % 10) as u8;
        x /= 10;
    }
    out.push_str(std::str::from_utf8(&buffer).expect("ASCII digits"));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_match_num_bigint() {
        // Powers of ten and of two and their neighbours cross every limb and chunk boundary;
        // num-bigint's own `to_string` is the reference.
        let mut cases: Vec<BigUint> = vec![BigUint::from(0u32)];
        for k in 0..130u32 {
            for base in [BigUint::from(10u32).pow(k), BigUint::from(2u32).pow(3 * k)] {
                cases.push(&base - BigUint::from(1u32).min(base.clone()));
                cases.push(base.clone());
                cases.push(&base + 1u32);
                cases.push(&base * 7u32 + 12345u32);
            }
        }
        for n in cases {
            let mut out = String::new();
            push_natural(&mut out, &n);
            assert_eq!(out, n.to_string());
        }
    }
}
