//! The Hopf conditions for any degree n (Liu 1994, a0 = 1): a pair of purely imaginary roots
//! with all other roots in the open left half-plane iff `a_n > 0`, `Delta_1 > 0`, ...,
//! `Delta_(n-2) > 0` and `Delta_(n-1) = 0`; there `omega^2 = a_n Delta_(n-3) / Delta_(n-2)`,
//! with `Delta_0 = Delta_(-1) = 1`. For n = 1 there is no such pair.

use hopf_poly::{Poly, RationalFunction};

/// A coefficient `a_k` or a Hurwitz minor `Delta_k` of a characteristic polynomial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// `a_k`, `0 <= k <= n`.
    Coefficient(usize),
    /// `Delta_k`, `1 <= k <= n`.
    Minor(usize),
}

impl Quantity {
    /// Its name: `a3`, `Delta_2`.
    pub fn label(self) -> String {
        match self {
            Quantity::Coefficient(k) => format!("a{k}"),
            Quantity::Minor(k) => format!("Delta_{k}"),
        }
    }

    /// Its value in `coefficients` (`a0..an`) and `minors` (`Delta_1..Delta_n`).
    pub fn of<'a, T>(self, coefficients: &'a [T], minors: &'a [T]) -> &'a T {
        match self {
            Quantity::Coefficient(k) => &coefficients[k],
            Quantity::Minor(k) => &minors[k - 1],
        }
    }
}

/// Which quantities Liu's conditions constrain for degree `n >= 2`: `(zero, positive)` with
/// `zero = Delta_(n-1)` and `positive = [a_n, Delta_1, .., Delta_(n-2)]`; `None` for `n < 2`.
///
/// ```
/// use hopf_derive::{liu_quantities, Quantity};
/// let (zero, positive) = liu_quantities(4).unwrap();
/// assert_eq!(zero, Quantity::Minor(3));
/// assert_eq!(positive, [Quantity::Coefficient(4), Quantity::Minor(1), Quantity::Minor(2)]);
/// assert!(liu_quantities(1).is_none());
/// ```
pub fn liu_quantities(n: usize) -> Option<(Quantity, Vec<Quantity>)> {
    if n < 2 {
        return None;
    }
    let mut positive = vec![Quantity::Coefficient(n)];
    positive.extend((1..=n - 2).map(Quantity::Minor));
    Some((Quantity::Minor(n - 1), positive))
}

/// `omega^2 = a_n Delta_(n-3) / Delta_(n-2)` as `(numerator, denominator)` quantities, where
/// `None` stands for `Delta_0 = Delta_(-1) = 1`; `None` for `n < 2`.
pub fn omega_squared_quantities(n: usize) -> Option<(Vec<Quantity>, Option<Quantity>)> {
    if n < 2 {
        return None;
    }
    let minor = |k: usize| (k >= 1).then_some(Quantity::Minor(k));
    let mut numerator = vec![Quantity::Coefficient(n)];
    numerator.extend(minor(n.saturating_sub(3)));
    Some((numerator, minor(n - 2)))
}

/// Liu's conditions of one polynomial, with `omega^2` at the Hopf point.
#[derive(Clone, Debug)]
pub struct HopfConditions {
    /// `Delta_(n-1)`, which must vanish.
    pub zero: Poly,
    /// `a_n, Delta_1, .., Delta_(n-2)`, each of which must be positive, with their labels.
    pub positive: Vec<(String, Poly)>,
    /// `omega^2 = a_n Delta_(n-3) / Delta_(n-2)`; `None` if `Delta_(n-2)` vanishes identically
    /// (then the conditions can never hold).
    pub omega_squared: Option<RationalFunction>,
}

/// Liu's conditions for `a0 .. an` (`a0 = 1`) and `Delta_1 .. Delta_n`; `None` for `n < 2`,
/// where no pair of purely imaginary roots exists.
///
/// ```
/// use hopf_derive::{characteristic_coefficients, hopf_conditions, hurwitz_minors};
/// use hopf_poly::PolyMatrix;
/// // The damped oscillator x'' + c x' + k x = 0: a Hopf pair iff k > 0 and c = 0, omega^2 = k.
/// let a = PolyMatrix::parse_text("0, 1\n-k, -c", &["lambda"]).unwrap();
/// let coefficients = characteristic_coefficients(&a).unwrap();
/// let minors = hurwitz_minors(&coefficients).unwrap();
/// let hopf = hopf_conditions(&coefficients, &minors).unwrap();
/// assert_eq!(hopf.zero.to_plain(), "c");
/// assert_eq!(hopf.positive[0].1.to_plain(), "k");
/// assert_eq!(hopf.omega_squared.unwrap().numerator().to_plain(), "k");
/// ```
pub fn hopf_conditions(coefficients: &[Poly], minors: &[Poly]) -> Option<HopfConditions> {
    let n = coefficients.len() - 1;
    let (numerator, _) = omega_squared_quantities(n)?;
    let product = numerator.iter().fold(coefficients[0].one(), |acc, q| {
        &acc * q.of(coefficients, minors)
    });
    hopf_conditions_with(coefficients, minors, product)
}

/// [`hopf_conditions`] with the numerator of `omega^2`, `a_n Delta_(n-3)`, already multiplied
/// (the modular route forms it in integers).
pub(crate) fn hopf_conditions_with(
    coefficients: &[Poly],
    minors: &[Poly],
    omega_numerator: Poly,
) -> Option<HopfConditions> {
    let n = coefficients.len() - 1;
    let (zero, positive) = liu_quantities(n)?;
    let (_, denominator) = omega_squared_quantities(n)?;
    let denominator = denominator.map_or(coefficients[0].one(), |q| {
        q.of(coefficients, minors).clone()
    });
    Some(HopfConditions {
        zero: zero.of(coefficients, minors).clone(),
        positive: positive
            .iter()
            .map(|q| (q.label(), q.of(coefficients, minors).clone()))
            .collect(),
        omega_squared: RationalFunction::new(omega_numerator, denominator).ok(),
    })
}
