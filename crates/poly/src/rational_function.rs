//! `RationalFunction`: a quotient of polynomials, kept unreduced (no multivariate gcd), with the
//! same text syntax as `Poly` plus division by any non-zero polynomial.

use std::fmt;

use num_rational::BigRational;
use num_traits::One;

use crate::error::{Error, Result};
use crate::parse::{parse_algebra, Algebra};
use crate::poly::Poly;
use crate::vars::VarMap;

/// `numerator / denominator`, the denominator a non-zero polynomial.
///
/// Equality is as functions: `a/b == c/d` iff `a d == b c`.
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

    /// Reads text: `+ - * / ^`, parentheses, numbers, identifiers; any non-zero divisor.
    pub fn parse(text: &str) -> Result<RationalFunction> {
        let (f, vars): (RationalFunction, VarMap) = parse_algebra(text, &VarMap::empty(), 1, 1)?;
        f.with_vars(&vars)
    }

    /// The numerator.
    pub fn numerator(&self) -> &Poly {
        &self.numerator
    }

    /// The denominator.
    pub fn denominator(&self) -> &Poly {
        &self.denominator
    }

    /// The same function over a larger variable map.
    pub fn with_vars(&self, vars: &VarMap) -> Result<RationalFunction> {
        Ok(RationalFunction {
            numerator: self.numerator.with_vars(vars)?,
            denominator: self.denominator.with_vars(vars)?,
        })
    }

    /// `self + other`.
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

    /// `self - other`.
    pub fn sub(&self, other: &RationalFunction) -> Result<RationalFunction> {
        self.add(&other.neg())
    }

    /// `self * other`.
    pub fn mul(&self, other: &RationalFunction) -> Result<RationalFunction> {
        RationalFunction::new(
            self.numerator.checked_mul(&other.numerator)?,
            self.denominator.checked_mul(&other.denominator)?,
        )
    }

    /// `self / other`; `Err(DivisionByZero)` if `other` is zero.
    pub fn div(&self, other: &RationalFunction) -> Result<RationalFunction> {
        RationalFunction::new(
            self.numerator.checked_mul(&other.denominator)?,
            self.denominator.checked_mul(&other.numerator)?,
        )
    }

    /// `self^e`.
    pub fn pow(&self, e: u32) -> Result<RationalFunction> {
        RationalFunction::new(self.numerator.pow(e)?, self.denominator.pow(e)?)
    }

    /// `value` put in place of the variable called `name` (unchanged if absent).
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

    /// Floating-point value with values given by name.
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
    fn plus(self, rhs: RationalFunction) -> RationalFunction {
        self.add(&rhs).expect("sum of valid fractions")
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
}
