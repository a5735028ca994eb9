//! The Hopf conditions for any degree n (Liu 1994, a0 = 1): a pair of purely imaginary roots
//! with all other roots in the open left half-plane iff `a_n > 0`, `Delta_1 > 0`, ...,
//! `Delta_(n-2) > 0` and `Delta_(n-1) = 0`; there `omega^2 = a_n Delta_(n-3) / Delta_(n-2)`,
//! with `Delta_0 = Delta_(-1) = 1`. For n = 1 there is no such pair.

use std::cmp::Ordering;

use hopf_poly::{BigRational, Poly, RationalFunction};
use num_traits::{One, Signed};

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

impl HopfConditions {
    /// Every condition without its constant and monomial factors: `Delta_(n-1)`, then the
    /// positive ones with their labels (see [`StrippedCondition`]), the rests formed when
    /// `with_rests`. Computed on demand (a pass over each polynomial's coefficients, and one
    /// more for the rests), not with the conditions.
    ///
    /// ```
    /// use hopf_derive::{characteristic_coefficients, hopf_conditions, hurwitz_minors};
    /// use hopf_poly::PolyMatrix;
    /// // lambda^2 + 2 c^3 lambda + 3 k: Delta_1 = 2 c^3 = 0 iff c = 0.
    /// let a = PolyMatrix::parse_text("0, 1\n-3*k, -2*c^3", &["lambda"]).unwrap();
    /// let coefficients = characteristic_coefficients(&a).unwrap();
    /// let hopf = hopf_conditions(&coefficients, &hurwitz_minors(&coefficients).unwrap()).unwrap();
    /// let (zero, positive) = hopf.stripped(true);
    /// assert_eq!(zero.monomial.to_plain(), "c^3");
    /// assert!(zero.rest.unwrap().is_constant());
    /// assert_eq!(positive[0].1.constant, hopf_poly::rational(3));
    /// assert!(hopf.stripped(false).0.rest.is_none());
    /// ```
    pub fn stripped(
        &self,
        with_rests: bool,
    ) -> (StrippedCondition, Vec<(String, StrippedCondition)>) {
        (
            StrippedCondition::of(&self.zero, with_rests),
            self.positive
                .iter()
                .map(|(label, p)| (label.clone(), StrippedCondition::of(p, with_rests)))
                .collect(),
        )
    }
}

/// A condition's polynomial `p = constant * monomial * rest`, the constant and monomial split
/// off ([`Poly::split_monomial_content`]): `rest` has coprime integer coefficients, a positive
/// leading coefficient, and no variable divides it.
///
/// Where the monomial is not zero (no variable in it is zero), `p = 0` iff `rest = 0`, and
/// `p > 0` iff `odd * rest` has the constant's sign, `odd` being the product of the variables
/// with an odd exponent in the monomial (even powers are positive there).
#[derive(Clone, Debug)]
pub struct StrippedCondition {
    /// The rational constant (non-zero for a non-zero polynomial).
    pub constant: BigRational,
    /// The largest monomial dividing every term (one when there is none).
    pub monomial: Poly,
    /// The variables of `monomial` with an odd exponent, multiplied (one when none).
    pub odd: Poly,
    /// What is left, `p / (constant * monomial)`, when it was asked for.
    pub rest: Option<Poly>,
    /// The number of terms of `p` (and of the rest): 1 when the rest is a constant.
    pub terms: usize,
}

impl StrippedCondition {
    /// The split of `p`, with the rest when `with_rest`.
    pub fn of(p: &Poly, with_rest: bool) -> StrippedCondition {
        let (constant, exponents, rest) = if with_rest {
            let (c, e, rest) = p.split_monomial_content();
            (c, e, Some(rest))
        } else {
            let (c, e) = p.monomial_content();
            (c, e, None)
        };
        let one = BigRational::one();
        let odd: Vec<u16> = exponents.iter().map(|e| e % 2).collect();
        StrippedCondition {
            constant,
            monomial: Poly::from_terms(p.vars(), vec![(one.clone(), exponents)]),
            odd: Poly::from_terms(p.vars(), vec![(one, odd)]),
            rest,
            terms: p.nterms(),
        }
    }

    /// True when nothing was split off (constant one, no monomial).
    pub fn is_trivial(&self) -> bool {
        self.constant.is_one() && self.monomial.is_constant()
    }

    /// The sign `odd * rest` must have for `p > 0` (that of the constant; `Equal` for zero).
    pub fn positive_sign(&self) -> Ordering {
        if self.constant.is_positive() {
            Ordering::Greater
        } else if self.constant.is_negative() {
            Ordering::Less
        } else {
            Ordering::Equal
        }
    }
}
