//! Hurwitz matrices and minors, the conditions of Theorem 2 and Theorem 3's frequency.

use hopf_poly::{Poly, PolyMatrix, RationalFunction};

use crate::error::Result;

/// Which coefficient stands at row `r`, column `c` (0-based) of the `n x n` Hurwitz matrix:
/// `a_{2(r+1) - (c+1)}`, or `None` (a zero) outside `0..=n`.
pub fn hurwitz_entry(r: usize, c: usize, n: usize) -> Option<usize> {
    let k = 2 * (r as isize + 1) - (c as isize + 1);
    (0..=n as isize).contains(&k).then_some(k as usize)
}

/// The orders `i = n-3, n-5, ... >= 1` of the minors that Theorem 2 needs positive.
pub fn theorem2_minor_orders(n: usize) -> impl Iterator<Item = usize> {
    (1..=n.saturating_sub(3)).rev().step_by(2)
}

/// The `n x n` Hurwitz matrix of `a0 lambda^n + ... + an`:
/// `H[r][c] = a_{2(r+1) - (c+1)}` (0-based r, c), with `a_k = 0` outside `0..=n`.
pub fn hurwitz_matrix(coefficients: &[Poly]) -> PolyMatrix {
    let n = coefficients.len() - 1;
    let vars = coefficients[0].vars().clone();
    PolyMatrix::from_fn(n, &vars, |r, c| match hurwitz_entry(r, c, n) {
        Some(k) => coefficients[k].clone(),
        None => coefficients[0].zero(),
    })
}

/// The Hurwitz minors `Delta_1 .. Delta_n`: the leading principal minors of the Hurwitz matrix,
/// all from one fraction-free Bareiss pass.
pub fn hurwitz_minors(coefficients: &[Poly]) -> Result<Vec<Poly>> {
    Ok(hurwitz_matrix(coefficients).leading_principal_minors()?)
}

/// How a condition of Theorem 2 constrains its polynomial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// The polynomial must be positive.
    Positive,
    /// The polynomial must vanish.
    Zero,
}

/// One condition of Theorem 2: `label` (e.g. `a2`, `Delta_3`) `relation` 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// `a_k` or `Delta_k`.
    pub label: String,
    /// `> 0` or `= 0`.
    pub relation: Relation,
    /// The polynomial the condition is about.
    pub poly: Poly,
}

/// Theorem 2: a pair of purely imaginary roots and the rest in the open left half-plane iff
/// (1) `a_1, .., a_n > 0` and (2) `Delta_{n-1} = 0`, `Delta_i > 0` for `i = n-3, n-5, ... >= 1`.
pub fn hopf_conditions(coefficients: &[Poly], minors: &[Poly]) -> Vec<Condition> {
    let n = coefficients.len() - 1;
    let mut out: Vec<Condition> = (1..=n)
        .map(|k| Condition {
            label: format!("a{k}"),
            relation: Relation::Positive,
            poly: coefficients[k].clone(),
        })
        .collect();
    if n >= 2 {
        out.push(Condition {
            label: format!("Delta_{}", n - 1),
            relation: Relation::Zero,
            poly: minors[n - 2].clone(),
        });
        out.extend(theorem2_minor_orders(n).map(|i| Condition {
            label: format!("Delta_{i}"),
            relation: Relation::Positive,
            poly: minors[i - 1].clone(),
        }));
    }
    out
}

/// Theorem 3: at the Hopf point `omega^2 = Delta_{n-3} / Delta_{n-2} * a_n`, with
/// `Delta_0 = Delta_{-1} = 1`. Needs `n >= 2`; `Err` if `Delta_{n-2}` vanishes identically.
pub fn hopf_frequency_squared(coefficients: &[Poly], minors: &[Poly]) -> Result<RationalFunction> {
    let n = coefficients.len() - 1;
    debug_assert!(n >= 2, "Theorem 3 needs a polynomial of degree 2 or more");
    let one = coefficients[0].one();
    let minor = |k: isize| {
        if k <= 0 {
            one.clone()
        } else {
            minors[k as usize - 1].clone()
        }
    };
    Ok(RationalFunction::new(
        &minor(n as isize - 3) * &coefficients[n],
        minor(n as isize - 2),
    )?)
}

/// Everything `hopf hurwitz` reports about a matrix: coefficients, minors, conditions.
#[derive(Clone, Debug)]
pub struct HurwitzAnalysis {
    /// `a0 .. an` of `det(lambda I - A)`.
    pub coefficients: Vec<Poly>,
    /// `Delta_1 .. Delta_n`.
    pub minors: Vec<Poly>,
    /// Theorem 2's conditions.
    pub conditions: Vec<Condition>,
    /// Theorem 3's `omega^2` (for `n >= 2` and `Delta_{n-2}` not identically zero).
    pub omega_squared: Option<RationalFunction>,
}

/// Characteristic polynomial, Hurwitz minors and the Hopf conditions of a square matrix.
pub fn analyse(a: &PolyMatrix) -> Result<HurwitzAnalysis> {
    let coefficients = crate::charpoly::characteristic_coefficients(a)?;
    let minors = hurwitz_minors(&coefficients)?;
    let conditions = hopf_conditions(&coefficients, &minors);
    let omega_squared = if coefficients.len() > 2 {
        hopf_frequency_squared(&coefficients, &minors).ok()
    } else {
        None
    };
    Ok(HurwitzAnalysis {
        coefficients,
        minors,
        conditions,
        omega_squared,
    })
}
