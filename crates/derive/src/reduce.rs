//! Reduction modulo rules `v^2 = r` (the imaginary unit `I^2 = -1`, `w^2 = omega^2` at the Hopf
//! point, `p1^2 = p1_cr^2` on `Delta_3 = 0`): a normal form of degree at most 1 in each `v`.

use hopf_poly::{Poly, RationalFunction};

use crate::error::Result;

/// A rule `variable^2 = value`; `value` must not contain `variable`.
#[derive(Clone, Debug)]
pub struct SquareRule {
    /// The variable being eliminated above degree 1.
    pub variable: String,
    /// What its square equals.
    pub value: Poly,
}

impl SquareRule {
    /// The rule `variable^2 = value`.
    pub fn new(variable: &str, value: Poly) -> SquareRule {
        debug_assert_eq!(
            value.degree_in(variable),
            0,
            "a rule's value must be free of its variable"
        );
        SquareRule {
            variable: variable.to_string(),
            value,
        }
    }
}

/// `p` with every `v^k` written as `(v^2)^(k/2) v^(k mod 2)` and `v^2` replaced, rule by rule in
/// order (a later rule's value must not reintroduce an earlier rule's variable).
pub fn reduce(p: &Poly, rules: &[SquareRule]) -> Result<Poly> {
    let mut acc = p.clone();
    for rule in rules {
        let Some(index) = acc.vars().index_of(&rule.variable) else {
            continue;
        };
        let v = acc.var(index);
        let parts = acc.coefficients_in(index);
        let mut out = acc.zero();
        let mut square_power = acc.one();
        for (k, part) in parts.iter().enumerate() {
            if k >= 2 && k % 2 == 0 {
                square_power = square_power.checked_mul(&rule.value)?;
            }
            let mut term = part.checked_mul(&square_power)?;
            if k % 2 == 1 {
                term = term.checked_mul(&v)?;
            }
            out = &out + &term;
        }
        acc = out;
    }
    Ok(acc)
}

/// True when the numerator of `f` reduces to zero (so `f = 0` wherever the rules hold and the
/// denominator does not vanish).
pub fn vanishes(f: &RationalFunction, rules: &[SquareRule]) -> Result<bool> {
    Ok(reduce(f.numerator(), rules)?.is_zero())
}

/// Real and imaginary parts of `f` with the imaginary unit called `unit` (`unit^2 = -1`), as
/// `(re, im)` over a common real denominator: multiplies by the conjugate of the denominator.
pub fn real_and_imaginary(
    f: &RationalFunction,
    unit: &str,
    rules: &[SquareRule],
) -> Result<(RationalFunction, RationalFunction)> {
    let conjugate = |p: &Poly| -> Result<Poly> { Ok(p.substitute_by(unit, &-p.var_named(unit))?) };
    let den = f.denominator();
    let den_conj = conjugate(den)?;
    let numerator = reduce(&f.numerator().checked_mul(&den_conj)?, rules)?;
    let denominator = reduce(&den.checked_mul(&den_conj)?, rules)?;
    let by_unit = numerator.coefficients_in_var(unit);
    let re = by_unit[0].clone();
    let im = by_unit.get(1).cloned().unwrap_or_else(|| re.zero());
    Ok((
        RationalFunction::new(re, denominator.clone())?,
        RationalFunction::new(im, denominator)?,
    ))
}
