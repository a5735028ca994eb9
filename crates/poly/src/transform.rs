//! Derivatives, substitution, coefficients in one variable, content and primitive part.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::error::{Error, Result};
use crate::poly::Poly;

impl Poly {
    /// The partial derivative with respect to variable number `index` (below
    /// [`Poly::nvars`]), over the same map.
    pub fn derivative(&self, index: usize) -> Poly {
        let n = self.nvars();
        let mut out = self.zero();
        for (c, e) in self.terms() {
            if e[index] == 0 {
                continue;
            }
            out.coeffs
                .push(c * BigRational::from_integer(BigInt::from(e[index])));
            out.exps.extend_from_slice(e);
            let last = out.exps.len() - n + index;
            out.exps[last] -= 1;
        }
        // Lowering one exponent in every kept term keeps their relative order.
        out.debug_check();
        out
    }

    /// The partial derivative with respect to the variable called `name` (zero if absent).
    pub fn derivative_by(&self, name: &str) -> Poly {
        self.vars
            .index_of(name)
            .map_or_else(|| self.zero(), |i| self.derivative(i))
    }

    /// The coefficients of `self` as a polynomial in variable `index` (below [`Poly::nvars`]):
    /// element `k` is the coefficient of `x^k` (free of `x`, over the same variable map), for
    /// `k` from 0 to the degree in `x`.
    pub fn coefficients_in(&self, index: usize) -> Vec<Poly> {
        let mut parts: Vec<Vec<(BigRational, Vec<u16>)>> =
            vec![Vec::new(); self.degree(index) as usize + 1];
        for (c, e) in self.terms() {
            let mut rest = e.to_vec();
            let k = std::mem::take(&mut rest[index]) as usize;
            parts[k].push((c.clone(), rest));
        }
        parts
            .into_iter()
            .map(|terms| Poly::from_terms(&self.vars, terms))
            .collect()
    }

    /// Coefficients in the variable called `name` (a single entry `[self]` if absent).
    pub fn coefficients_in_var(&self, name: &str) -> Vec<Poly> {
        match self.vars.index_of(name) {
            Some(i) => self.coefficients_in(i),
            None => vec![self.clone()],
        }
    }

    /// `self` with `value` put in place of variable number `index` (Horner in that variable),
    /// over the union of the two maps; [`Error::ExponentOverflow`] when a degree would pass
    /// [`MAX_EXPONENT`](crate::MAX_EXPONENT).
    pub fn substitute(&self, index: usize, value: &Poly) -> Result<Poly> {
        let parts = self.coefficients_in(index);
        let mut acc = parts.last().cloned().unwrap_or_else(|| self.zero());
        for part in parts.iter().rev().skip(1) {
            acc = &acc.checked_mul(value)? + part;
        }
        Ok(acc)
    }

    /// `self` with `value` in place of the variable called `name` (unchanged if absent); errors
    /// as [`Poly::substitute`].
    pub fn substitute_by(&self, name: &str, value: &Poly) -> Result<Poly> {
        match self.vars.index_of(name) {
            Some(i) => self.substitute(i, value),
            None => Ok(self.clone()),
        }
    }

    /// The content: the positive rational `c` such that `self / c` has coprime integer
    /// coefficients; the sign is chosen so the primitive part's leading coefficient is positive.
    /// Zero for the zero polynomial.
    pub fn content(&self) -> BigRational {
        if self.is_zero() {
            return BigRational::zero();
        }
        let mut g = BigInt::zero();
        for c in &self.coeffs {
            if !g.is_one() {
                g = g.gcd(c.numer());
            }
        }
        // g and the denominators' lcm are coprime (each coefficient is in lowest terms).
        let l = crate::coeff::denominator_lcm(self.coeffs.iter());
        let c = BigRational::new_raw(g, l);
        if self.coeffs[0].is_negative() {
            -c
        } else {
            c
        }
    }

    /// `self / content()`: integer coefficients with gcd 1 and a positive leading coefficient.
    pub fn primitive_part(&self) -> Poly {
        if self.is_zero() {
            return self.clone();
        }
        self.scale(&self.content().recip())
    }

    /// Exact value at rational `values`, one per variable in map order;
    /// [`Error::ArityMismatch`] for another number of values.
    pub fn eval_exact(&self, values: &[BigRational]) -> Result<BigRational> {
        self.check_arity(values.len())?;
        let mut sum = BigRational::zero();
        for (c, e) in self.terms() {
            let mut t = c.clone();
            for (x, &k) in values.iter().zip(e) {
                if k > 0 {
                    t *= num_traits::pow::pow(x.clone(), k as usize);
                }
            }
            sum += t;
        }
        Ok(sum)
    }

    /// Floating-point value at `values`, one per variable in map order (each coefficient rounded
    /// to `f64`, then the terms summed); [`Error::ArityMismatch`] for another number of values.
    pub fn eval_f64(&self, values: &[f64]) -> Result<f64> {
        self.check_arity(values.len())?;
        Ok(self
            .terms()
            .map(|(c, e)| {
                let m: f64 = values
                    .iter()
                    .zip(e)
                    .map(|(x, &k)| x.powi(i32::from(k)))
                    .product();
                rational_to_f64(c) * m
            })
            .sum())
    }

    /// Floating-point value with values given by name: [`Error::MissingValue`] for a variable the
    /// polynomial uses that `values` does not name. Unused variables may be left out and extra
    /// names are ignored.
    pub fn eval_f64_named(&self, values: &[(&str, f64)]) -> Result<f64> {
        let used = self.degrees();
        let mut point = vec![0.0; self.nvars()];
        for (v, name) in self.vars.names().iter().enumerate() {
            match values.iter().find(|(n, _)| n == name) {
                Some((_, x)) => point[v] = *x,
                None if used[v] > 0 => return Err(Error::MissingValue(name.clone())),
                None => {}
            }
        }
        self.eval_f64(&point)
    }

    fn check_arity(&self, found: usize) -> Result<()> {
        if found == self.nvars() {
            Ok(())
        } else {
            Err(Error::ArityMismatch {
                expected: self.nvars(),
                found,
            })
        }
    }
}

/// The nearest `f64` to a rational (correctly rounded for ordinary sizes; infinite or zero
/// beyond `f64`'s range).
pub fn rational_to_f64(c: &BigRational) -> f64 {
    num_traits::ToPrimitive::to_f64(c).unwrap_or(f64::NAN)
}
