//! Additive arithmetic, scalars, powers and the operator traits of `Poly`.

use std::cmp::Ordering;
use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use num_rational::BigRational;
use num_traits::Zero;

use crate::coeff;
use crate::error::{Error, Result};
use crate::poly::{Poly, MAX_EXPONENT};

/// Most terms a power may be expected to produce before it is refused as too large.
const MAX_POWER_TERMS: f64 = 5.0e6;
/// Most machine-word operations a power may take (a few seconds here: `(1+x)^2000`, 2.6e8 by
/// the estimate, takes 0.3 s): its last squaring multiplies about `(T/2)^2` pairs of
/// coefficients of about `B/2` bits.
pub(crate) const MAX_POWER_WORK: f64 = 5.0e9;
/// What one product of two small coefficients (multiply, add into the sum, the term's
/// bookkeeping) costs in machine-word operations, beyond the words multiplied: about 60 ns
/// against about 1 ns a word operation by the calibration of [`MAX_POWER_WORK`].
const PAIR_WORK: f64 = 64.0;
/// Most bits a constant power may produce before it is refused as too large.
const MAX_CONSTANT_BITS: u64 = 1 << 20;

impl Poly {
    /// `self + sign * other`, merging the two sorted term lists.
    fn merge_add(&self, other: &Poly, negate_other: bool) -> Poly {
        let (a, b) = Poly::aligned(self, other);
        let n = a.nvars();
        let mut out = a.zero();
        out.coeffs.reserve(a.nterms() + b.nterms());
        let (mut i, mut j) = (0, 0);
        let push = |out: &mut Poly, c: BigRational, e: &[u16]| {
            if !c.is_zero() {
                out.coeffs.push(c);
                out.exps.extend_from_slice(e);
            }
        };
        let signed = |c: &BigRational| if negate_other { -c } else { c.clone() };
        while i < a.nterms() && j < b.nterms() {
            match a.exponents(i).cmp(b.exponents(j)) {
                Ordering::Greater => {
                    push(&mut out, a.coeffs[i].clone(), a.exponents(i));
                    i += 1;
                }
                Ordering::Less => {
                    push(&mut out, signed(&b.coeffs[j]), b.exponents(j));
                    j += 1;
                }
                Ordering::Equal => {
                    let mut c = a.coeffs[i].clone();
                    if negate_other {
                        coeff::sub_assign(&mut c, &b.coeffs[j]);
                    } else {
                        coeff::add_assign(&mut c, &b.coeffs[j]);
                    }
                    push(&mut out, c, a.exponents(i));
                    i += 1;
                    j += 1;
                }
            }
        }
        for k in i..a.nterms() {
            push(&mut out, a.coeffs[k].clone(), a.exponents(k));
        }
        for k in j..b.nterms() {
            push(&mut out, signed(&b.coeffs[k]), b.exponents(k));
        }
        debug_assert_eq!(out.exps.len(), out.coeffs.len() * n);
        out.debug_check();
        out
    }

    /// Every coefficient multiplied by `c`.
    pub fn scale(&self, c: &BigRational) -> Poly {
        if c.is_zero() {
            return self.zero();
        }
        Poly {
            vars: self.vars.clone(),
            coeffs: self.coeffs.iter().map(|x| coeff::mul(x, c)).collect(),
            exps: self.exps.clone(),
        }
    }

    /// Every coefficient divided by `c`; `Err(DivisionByZero)` for `c = 0`.
    pub fn div_scalar(&self, c: &BigRational) -> Result<Poly> {
        if c.is_zero() {
            return Err(Error::DivisionByZero);
        }
        Ok(self.scale(&c.recip()))
    }

    /// `self^e` by repeated squaring (`self^0` is one, also for the zero polynomial).
    ///
    /// # Errors
    ///
    /// [`Error::ExponentOverflow`] when a degree would pass [`MAX_EXPONENT`];
    /// [`Error::TooLarge`] when the power would be unreasonably large: more than about 5e6 terms
    /// or 5e9 machine-word operations by estimate, or a constant of more than 2^20 bits.
    pub fn pow(&self, e: u32) -> Result<Poly> {
        if e == 0 {
            return Ok(self.one());
        }
        if let Some(c) = self.constant_value() {
            return constant_pow(&c, e).map(|v| self.constant(v));
        }
        for (v, d) in self.degrees().into_iter().enumerate() {
            let reached = u64::from(d) * u64::from(e);
            if reached > u64::from(MAX_EXPONENT) {
                return Err(Error::ExponentOverflow {
                    variable: self.vars.names()[v].clone(),
                    exponent: reached,
                });
            }
        }
        if self.nterms() > 1 && estimated_power_terms(self, e) > MAX_POWER_TERMS {
            return Err(Error::TooLarge(format!(
                "a power ^{e} of a polynomial with {} terms",
                self.nterms()
            )));
        }
        let (work, terms, bits) = estimated_power_work(self, e);
        if self.nterms() > 1 && work > MAX_POWER_WORK {
            return Err(Error::TooLarge(format!(
                "a power ^{e} of a polynomial with {} terms: about {work:.1e} word operations \
                 (about {terms:.0} terms of {bits:.0} bits), more than the {MAX_POWER_WORK:.0e} allowed",
                self.nterms()
            )));
        }
        let mut result = self.one();
        let mut base = self.clone();
        let mut k = e;
        loop {
            if k & 1 == 1 {
                result = result.checked_mul(&base)?;
            }
            k >>= 1;
            if k == 0 {
                break;
            }
            base = base.checked_mul(&base)?;
        }
        Ok(result)
    }
}

/// `c^e` for a rational constant, refusing results of more than `MAX_CONSTANT_BITS` bits.
fn constant_pow(c: &BigRational, e: u32) -> Result<BigRational> {
    let bits = c.numer().bits().max(c.denom().bits());
    if bits.saturating_mul(u64::from(e)) > MAX_CONSTANT_BITS {
        return Err(Error::TooLarge(format!(
            "a {bits}-bit number to the power {e}"
        )));
    }
    let n = num_traits::pow::pow(c.numer().clone(), e as usize);
    let d = num_traits::pow::pow(c.denom().clone(), e as usize);
    Ok(BigRational::new(n, d))
}

/// Machine-word operations of the product `a * b` by the estimate powers use: every pair of
/// terms multiplies coefficients of `bits_a` and `bits_b` bits, plus [`PAIR_WORK`] a pair.
pub(crate) fn estimated_product_work(a: &Poly, b: &Poly) -> f64 {
    if a.nterms() <= 1 || b.nterms() <= 1 {
        return (a.nterms() + b.nterms()) as f64;
    }
    let words = |p: &Poly| -> f64 {
        let bits = p
            .coefficients()
            .iter()
            .map(|c| c.numer().bits().max(c.denom().bits()))
            .max()
            .unwrap_or(0);
        (bits as f64 / 64.0).max(1.0)
    };
    a.nterms() as f64 * b.nterms() as f64 * (words(a) * words(b) + PAIR_WORK)
}

/// Machine-word operations of `p^e` by [`estimated_power_work`] (0 for a single term).
pub(crate) fn estimated_power_work_of(p: &Poly, e: u32) -> f64 {
    if p.nterms() <= 1 || e <= 1 {
        0.0
    } else {
        estimated_power_work(p, e).0
    }
}

/// An upper bound for the number of terms of `p^e`: monomials of bounded degree in each
/// variable and in total.
/// `(word operations, terms, coefficient bits)` of `p^e`: the coefficients grow by about
/// `log2(sum |c|)` bits (and the denominators' bits) a power, and rational coefficients cost
/// about 150 times more (gcds; `(x + 1/2)^1000` takes 9.8 s against 0.3 s for `(1 + x)^2000`).
fn estimated_power_work(p: &Poly, e: u32) -> (f64, f64, f64) {
    let terms = estimated_power_terms(p, e);
    let log_norm = log2_abs_sum(p.coefficients());
    let denominators: f64 = p
        .coefficients()
        .iter()
        .map(|c| c.denom().bits().saturating_sub(1) as f64)
        .sum();
    let bits = f64::from(e) * (log_norm.max(1.0) + denominators) + 64.0;
    let rational = if denominators > 0.0 { 150.0 } else { 1.0 };
    let words = bits / 128.0;
    (
        rational * (terms / 2.0).powi(2) * words * words,
        terms,
        bits,
    )
}

/// `log2(sum |c|)` in logarithms, finite for coefficients beyond the range of `f64` (each
/// `|c|` from its bit lengths where it does not fit, floored at `f64::MIN_POSITIVE`).
fn log2_abs_sum(coefficients: &[BigRational]) -> f64 {
    let logs: Vec<f64> = coefficients
        .iter()
        .map(|c| {
            let v = crate::transform::rational_to_f64(c).abs();
            if v.is_finite() {
                v.max(f64::MIN_POSITIVE).log2()
            } else {
                c.numer().bits() as f64 - c.denom().bits() as f64
            }
        })
        .collect();
    let top = logs.iter().copied().fold(f64::MIN, f64::max);
    top + logs.iter().map(|l| (l - top).exp2()).sum::<f64>().log2()
}

fn estimated_power_terms(p: &Poly, e: u32) -> f64 {
    let degrees = p.degrees();
    let box_bound: f64 = degrees
        .iter()
        .map(|&d| f64::from(d) * f64::from(e) + 1.0)
        .product();
    let used = degrees.iter().filter(|&&d| d > 0).count() as u32;
    let total = f64::from(p.total_degree()) * f64::from(e);
    let simplex_bound: f64 = (1..=used)
        .map(|k| (total + f64::from(k)) / f64::from(k))
        .product();
    box_bound.min(simplex_bound)
}

impl Add<&Poly> for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        self.merge_add(rhs, false)
    }
}

impl Sub<&Poly> for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        self.merge_add(rhs, true)
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly {
            vars: self.vars.clone(),
            coeffs: self.coeffs.iter().map(|c| -c).collect(),
            exps: self.exps.clone(),
        }
    }
}

/// The product by [`MulMethod::Auto`](crate::MulMethod::Auto) (see [`Poly::mul_with`]).
///
/// # Panics
///
/// When a degree of the product would pass [`MAX_EXPONENT`]; use [`Poly::checked_mul`] where
/// the degrees come from user input.
impl Mul<&Poly> for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        self.checked_mul(rhs)
            .expect("exponent overflow in polynomial multiplication")
    }
}

macro_rules! forward_owned {
    ($tr:ident, $method:ident) => {
        impl $tr<Poly> for Poly {
            type Output = Poly;
            fn $method(self, rhs: Poly) -> Poly {
                (&self).$method(&rhs)
            }
        }
        impl $tr<&Poly> for Poly {
            type Output = Poly;
            fn $method(self, rhs: &Poly) -> Poly {
                (&self).$method(rhs)
            }
        }
        impl $tr<Poly> for &Poly {
            type Output = Poly;
            fn $method(self, rhs: Poly) -> Poly {
                self.$method(&rhs)
            }
        }
    };
}
forward_owned!(Add, add);
forward_owned!(Sub, sub);
forward_owned!(Mul, mul);

impl Neg for Poly {
    type Output = Poly;
    fn neg(mut self) -> Poly {
        for c in &mut self.coeffs {
            *c = -std::mem::take(c);
        }
        self
    }
}

impl AddAssign<&Poly> for Poly {
    fn add_assign(&mut self, rhs: &Poly) {
        *self = &*self + rhs;
    }
}

impl SubAssign<&Poly> for Poly {
    fn sub_assign(&mut self, rhs: &Poly) {
        *self = &*self - rhs;
    }
}
