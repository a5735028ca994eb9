//! The JSON document of a Hurwitz analysis (`hopf hurwitz`, `hopf derive`; `hopf model`
//! embeds it): every polynomial in SymPy syntax.

use hopf_derive::HurwitzAnalysis;
use hopf_poly::Poly;
use serde::Serialize;

/// A Hurwitz analysis: the variables, the characteristic polynomial's coefficients, the
/// Hurwitz minors and Liu's conditions. Another document embeds it with `#[serde(flatten)]`.
#[derive(Serialize)]
pub struct HurwitzJson {
    /// The matrix's variables, in order.
    pub variables: Vec<String>,
    /// `a0..an` of `det(lambda I - A)`.
    pub charpoly: Vec<String>,
    /// `Delta_1..Delta_n`.
    pub hurwitz: Vec<String>,
    /// Liu's conditions (`null` for a 1x1 matrix).
    pub hopf: Option<HopfJson>,
}

/// Liu's conditions: `zero` must vanish, each of `positive` must be positive, and
/// `omega_squared` is `[numerator, denominator]` (`null` when `Delta_(n-2)` vanishes
/// identically).
#[derive(Serialize)]
pub struct HopfJson {
    /// `Delta_(n-1)`.
    pub zero: String,
    /// The conditions that must be positive.
    pub positive: Vec<String>,
    /// `omega^2` as `[numerator, denominator]`.
    pub omega_squared: Option<[String; 2]>,
}

impl HurwitzJson {
    /// The document of `analysis` over `variables`. Liu's conditions repeat minors and `a_n`
    /// (the largest polynomials of the document): their text is printed once.
    pub fn of(analysis: &HurwitzAnalysis, variables: &[String]) -> HurwitzJson {
        let charpoly: Vec<String> = analysis.coefficients.iter().map(Poly::to_sympy).collect();
        let hurwitz: Vec<String> = analysis.minors.iter().map(Poly::to_sympy).collect();
        let printed = |p: &Poly| -> String {
            let same = |(q, text): (&Poly, &String)| {
                (q.nterms() == p.nterms() && q == p).then(|| text.clone())
            };
            analysis
                .minors
                .iter()
                .zip(&hurwitz)
                .rev()
                .chain(analysis.coefficients.iter().zip(&charpoly).rev())
                .find_map(same)
                .unwrap_or_else(|| p.to_sympy())
        };
        let hopf = analysis.hopf.as_ref().map(|h| HopfJson {
            zero: printed(&h.zero),
            positive: h.positive.iter().map(|(_, p)| printed(p)).collect(),
            omega_squared: h
                .omega_squared
                .as_ref()
                .map(|w| [printed(w.numerator()), printed(w.denominator())]),
        });
        HurwitzJson {
            variables: variables.to_vec(),
            charpoly,
            hurwitz,
            hopf,
        }
    }
}
