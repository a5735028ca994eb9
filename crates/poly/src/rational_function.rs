//! `RationalFunction`: a quotient of polynomials, kept unreduced (no multivariate gcd), with the
//! same text syntax as `Poly` plus division by any non-zero polynomial.

use std::fmt;

use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::error::{Error, Result};
use crate::parse::{parse_algebra, Algebra};
use crate::poly::Poly;
use crate::vars::VarMap;

/// `numerator / denominator`, the denominator a non-zero polynomial.
///
/// **Invariant:** the denominator is not zero, and numerator and denominator share one variable
/// map. The quotient is not reduced (no multivariate gcd); [`RationalFunction::cancel`] removes
/// known factors. Equality is as functions: `a/b == c/d` iff `a d == b c`.
#[derive(Clone, Debug)]
pub struct RationalFunction {
    numerator: Poly,
    denominator: Poly,
}

impl RationalFunction {
    /// `numerator / denominator`; `Err(DivisionByZero)` for a zero denominator.
    pub fn new(numerator: Poly, denominator: Poly) -> Result<RationalFunction> {
        if denominator.is_zero() {
            return Err(Error::DivisionByZero);
        }
        let vars = numerator.vars().union(denominator.vars());
        Ok(RationalFunction {
            numerator: numerator.with_vars(&vars)?,
            denominator: denominator.with_vars(&vars)?,
        })
    }

    /// A polynomial as a rational function.
    pub fn from_poly(p: Poly) -> RationalFunction {
        let one = p.one();
        RationalFunction {
            numerator: p,
            denominator: one,
        }
    }

    /// Reads text in the syntax of [`Poly::parse`], with division by any non-zero polynomial.
    /// Every failure is [`Error::Parse`] with the 1-based line and column (division by zero
    /// among them).
    pub fn parse(text: &str) -> Result<RationalFunction> {
        let (f, vars): (RationalFunction, VarMap) =
            parse_algebra(text, &VarMap::empty(), (1, 1), false)?;
        f.with_vars(&vars)
    }

    /// Reads text in a closed vocabulary: every name must be one of `vars` (otherwise a
    /// `Parse` error at the name, listing the known ones); positions count from `line`,
    /// `column`. The result is over `vars`.
    ///
    /// ```
    /// use hopf_poly::{RationalFunction, VarMap};
    /// let vars = VarMap::new(&["x", "a"]);
    /// let f = RationalFunction::parse_over("a/(1 + x)", &vars, 1, 1).unwrap();
    /// assert_eq!(f.to_string(), "(a) / (x + 1)");
    /// assert!(RationalFunction::parse_over("a*q", &vars, 1, 1).is_err());
    /// assert!(RationalFunction::parse_over("exp(x)", &vars, 1, 1).is_err());
    /// ```
    pub fn parse_over(
        text: &str,
        vars: &VarMap,
        line: usize,
        column: usize,
    ) -> Result<RationalFunction> {
        let (f, _): (RationalFunction, VarMap) = parse_algebra(text, vars, (line, column), true)?;
        f.with_vars(vars)
    }

    /// The polynomial this function is, if its denominator is a constant.
    pub fn as_polynomial(&self) -> Option<Poly> {
        let c = self.denominator.constant_value()?;
        Some(self.numerator.scale(&c.recip()))
    }

    /// The partial derivative by the variable called `name` (zero if absent):
    /// `(n' d - n d') / d^2`, with `d^2` kept as `d` where `d` is constant.
    /// [`Error::ExponentOverflow`] when a degree would pass [`MAX_EXPONENT`](crate::MAX_EXPONENT).
    pub fn derivative_by(&self, name: &str) -> Result<RationalFunction> {
        let (n, d) = (&self.numerator, &self.denominator);
        if d.is_constant() {
            return RationalFunction::new(n.derivative_by(name), d.clone());
        }
        let top =
            &n.derivative_by(name).checked_mul(d)? - &n.checked_mul(&d.derivative_by(name))?;
        RationalFunction::new(top, d.checked_mul(d)?)
    }

    /// The same function with every `candidate` factor that divides both numerator and
    /// denominator cancelled (as often as it divides), the rational content cancelled, and the
    /// denominator made primitive with a positive leading coefficient. Without a multivariate
    /// gcd this is what keeps quotients small: the candidates are the factors the caller knows
    /// (the divisors written in the input, the variables). [`Error::UnknownVariable`] when a
    /// candidate uses a variable the function's map lacks.
    pub fn cancel(&self, candidates: &[Poly]) -> Result<RationalFunction> {
        let mut n = self.numerator.clone();
        let mut d = self.denominator.clone();
        if n.is_zero() {
            return Ok(RationalFunction::from_poly(n.zero()));
        }
        for c in candidates.iter().filter(|c| !c.is_constant()) {
            let c = c.with_vars(d.vars())?;
            while let (Ok(qn), Ok(qd)) = (n.div_exact(&c), d.div_exact(&c)) {
                n = qn;
                d = qd;
            }
        }
        let content = d.content();
        let lead = d.coefficient(0).clone();
        let unit = if lead < BigRational::zero() {
            -content
        } else {
            content
        };
        RationalFunction::new(n.div_scalar(&unit)?, d.div_scalar(&unit)?)
    }

    /// The numerator.
    pub fn numerator(&self) -> &Poly {
        &self.numerator
    }

    /// The denominator.
    pub fn denominator(&self) -> &Poly {
        &self.denominator
    }

    /// The same function over another variable map; [`Error::UnknownVariable`] when `vars`
    /// lacks a variable the function uses.
    pub fn with_vars(&self, vars: &VarMap) -> Result<RationalFunction> {
        Ok(RationalFunction {
            numerator: self.numerator.with_vars(vars)?,
            denominator: self.denominator.with_vars(vars)?,
        })
    }

    /// `self + other` (over the union of the maps); [`Error::ExponentOverflow`] when a degree
    /// would pass [`MAX_EXPONENT`](crate::MAX_EXPONENT).
    pub fn add(&self, other: &RationalFunction) -> Result<RationalFunction> {
        if self.denominator == other.denominator {
            return RationalFunction::new(
                &self.numerator + &other.numerator,
                self.denominator.clone(),
            );
        }
        RationalFunction::new(
            &self.numerator.checked_mul(&other.denominator)?
                + &other.numerator.checked_mul(&self.denominator)?,
            self.denominator.checked_mul(&other.denominator)?,
        )
    }

    /// `-self`.
    pub fn neg(&self) -> RationalFunction {
        RationalFunction {
            numerator: -&self.numerator,
            denominator: self.denominator.clone(),
        }
    }

    /// `self - other`; errors as [`RationalFunction::add`].
    pub fn sub(&self, other: &RationalFunction) -> Result<RationalFunction> {
        self.add(&other.neg())
    }

    /// `self * other`; errors as [`RationalFunction::add`].
    pub fn mul(&self, other: &RationalFunction) -> Result<RationalFunction> {
        RationalFunction::new(
            self.numerator.checked_mul(&other.numerator)?,
            self.denominator.checked_mul(&other.denominator)?,
        )
    }

    /// `self / other`; [`Error::DivisionByZero`] if `other` is zero, otherwise errors as
    /// [`RationalFunction::add`].
    pub fn div(&self, other: &RationalFunction) -> Result<RationalFunction> {
        RationalFunction::new(
            self.numerator.checked_mul(&other.denominator)?,
            self.denominator.checked_mul(&other.numerator)?,
        )
    }

    /// `self^e`; errors as [`Poly::pow`].
    pub fn pow(&self, e: u32) -> Result<RationalFunction> {
        RationalFunction::new(self.numerator.pow(e)?, self.denominator.pow(e)?)
    }

    /// `value` put in place of the variable called `name` (unchanged if absent);
    /// [`Error::DivisionByZero`] when the denominator becomes zero, otherwise errors as
    /// [`RationalFunction::add`].
    pub fn substitute_by(&self, name: &str, value: &RationalFunction) -> Result<RationalFunction> {
        let Some(index) = self.numerator.vars().index_of(name) else {
            return Ok(self.clone());
        };
        let over = |p: &Poly| -> Result<RationalFunction> {
            // Horner in the substituted variable over rational functions.
            let parts = p.coefficients_in(index);
            let mut acc =
                RationalFunction::from_poly(parts.last().cloned().unwrap_or_else(|| p.zero()));
            for part in parts.iter().rev().skip(1) {
                acc = acc
                    .mul(value)?
                    .add(&RationalFunction::from_poly(part.clone()))?;
            }
            Ok(acc)
        };
        over(&self.numerator)?.div(&over(&self.denominator)?)
    }

    /// Floating-point value with values given by name, as [`Poly::eval_f64_named`] for the
    /// numerator and the denominator (infinite or NaN where the denominator vanishes).
    pub fn eval_f64_named(&self, values: &[(&str, f64)]) -> Result<f64> {
        Ok(self.numerator.eval_f64_named(values)? / self.denominator.eval_f64_named(values)?)
    }

    /// True when the function is identically zero.
    pub fn is_zero(&self) -> bool {
        self.numerator.is_zero()
    }
}

impl PartialEq for RationalFunction {
    fn eq(&self, other: &RationalFunction) -> bool {
        &self.numerator * &other.denominator == &other.numerator * &self.denominator
    }
}

impl fmt::Display for RationalFunction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self
            .denominator
            .constant_value()
            .is_some_and(|c| c.is_one())
        {
            write!(f, "{}", self.numerator)
        } else {
            write!(f, "({}) / ({})", self.numerator, self.denominator)
        }
    }
}

impl Algebra for RationalFunction {
    fn constant(vars: &VarMap, c: BigRational) -> RationalFunction {
        RationalFunction::from_poly(Poly::constant_in(vars, c))
    }
    fn variable(vars: &VarMap, name: &str) -> RationalFunction {
        RationalFunction::from_poly(Poly::zero_in(vars).var_named(name))
    }
    fn var_map(&self) -> &VarMap {
        self.numerator.vars()
    }
    fn as_constant(&self) -> Option<BigRational> {
        let n = self.numerator.constant_value()?;
        let d = self.denominator.constant_value()?;
        Some(n / d)
    }
    fn plus(self, rhs: RationalFunction) -> Result<RationalFunction> {
        self.add(&rhs)
    }
    fn negated(self) -> RationalFunction {
        self.neg()
    }
    fn times(self, rhs: RationalFunction) -> Result<RationalFunction> {
        self.mul(&rhs)
    }
    fn divided_by(self, rhs: RationalFunction) -> std::result::Result<RationalFunction, String> {
        if rhs.numerator.is_zero() {
            return Err("division by zero".into());
        }
        self.div(&rhs).map_err(|e| e.to_string())
    }
    fn power(self, e: u32) -> Result<RationalFunction> {
        self.pow(e)
    }
    fn product_work(&self, rhs: &RationalFunction) -> f64 {
        use crate::arith::estimated_product_work as work;
        work(&self.numerator, &rhs.numerator)
            + work(&self.denominator, &rhs.denominator)
            + work(&self.numerator, &rhs.denominator)
            + work(&self.denominator, &rhs.numerator)
    }
    fn power_work(&self, e: u32) -> f64 {
        crate::arith::estimated_power_work_of(&self.numerator, e)
            + crate::arith::estimated_power_work_of(&self.denominator, e)
    }
}
