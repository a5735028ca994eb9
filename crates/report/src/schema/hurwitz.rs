//! The JSON document of a Hurwitz analysis (`hopf hurwitz`, `hopf derive`; `hopf model`
//! embeds it): every polynomial in SymPy syntax.

use hopf_derive::{HopfConditions, HurwitzAnalysis, StrippedCondition};
use hopf_poly::Poly;
use serde::Serialize;

use crate::hurwitz::Stripped;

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
    /// The conditions without their constant and monomial factors.
    pub stripped: StrippedHopfJson,
}

/// Liu's conditions without their constant and monomial factors: `zero` for `Delta_(n-1)`,
/// `positive` in the order of [`HopfJson::positive`].
#[derive(Serialize)]
pub struct StrippedHopfJson {
    /// `Delta_(n-1) = constant * monomial * rest`: it vanishes iff `rest` does.
    pub zero: StrippedJson,
    /// Each positive condition split the same way.
    pub positive: Vec<StrippedJson>,
}

/// `p = constant * monomial * rest`; where no variable of `monomial` is zero, `p > 0` iff
/// `odd * rest` has the sign `positive_sign`, and `p = 0` iff `rest = 0`.
#[derive(Serialize)]
pub struct StrippedJson {
    /// The rational constant, as `"4"` or `"-1/2"`.
    pub constant: String,
    /// The monomial (`"1"` for none).
    pub monomial: String,
    /// The variables of the monomial with an odd exponent, multiplied (`"1"` for none).
    pub odd: String,
    /// The rest: coprime integer coefficients, positive leading coefficient (`null` in
    /// `hopf derive`'s document: the polynomial divided by `constant * monomial`).
    pub rest: Option<String>,
    /// `1` or `-1`: the sign of the constant.
    pub positive_sign: i8,
}

impl StrippedJson {
    fn of(s: &StrippedCondition) -> StrippedJson {
        StrippedJson {
            constant: s.constant.to_string(),
            monomial: s.monomial.to_sympy(),
            odd: s.odd.to_sympy(),
            rest: s.rest.as_ref().map(Poly::to_sympy),
            positive_sign: if s.positive_sign().is_lt() { -1 } else { 1 },
        }
    }
}

impl HopfJson {
    /// Liu's conditions of `h`, each polynomial's text from `printed`.
    fn of(h: &HopfConditions, detail: Stripped, printed: &dyn Fn(&Poly) -> String) -> HopfJson {
        let (zero, positive) = crate::hurwitz::stripped_conditions(h, detail);
        HopfJson {
            zero: printed(&h.zero),
            positive: h.positive.iter().map(|(_, p)| printed(p)).collect(),
            omega_squared: h
                .omega_squared
                .as_ref()
                .map(|w| [printed(w.numerator()), printed(w.denominator())]),
            stripped: StrippedHopfJson {
                zero: StrippedJson::of(&zero),
                positive: positive.iter().map(|(_, s)| StrippedJson::of(s)).collect(),
            },
        }
    }
}

impl HurwitzJson {
    /// The document of `analysis` over `variables`. Liu's conditions repeat minors and `a_n`
    /// (the largest polynomials of the document): their text is printed once.
    pub fn of(analysis: &HurwitzAnalysis, variables: &[String]) -> HurwitzJson {
        HurwitzJson::of_stripped(analysis, variables, Stripped::WithRests)
    }

    /// The document, with the stripped conditions' rests or without them (`null`).
    pub fn of_stripped(
        analysis: &HurwitzAnalysis,
        variables: &[String],
        stripped: Stripped,
    ) -> HurwitzJson {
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
        let hopf = analysis
            .hopf
            .as_ref()
            .map(|h| HopfJson::of(h, stripped, &printed));
        HurwitzJson {
            variables: variables.to_vec(),
            charpoly,
            hurwitz,
            hopf,
        }
    }
}
