//! Resultants and greatest common divisors of multivariate polynomials by subresultant
//! remainder sequences, with square-free parts and the split into constant, monomial and the
//! rest.

use std::borrow::Cow;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::error::{Error, Result};
use crate::modular_resultant::bivariate_resultant;
use crate::poly::Poly;
use crate::univariate::UniPoly;

/// `a` and `b` over the union of their variables, with the new number of `a`'s variable
/// number `index`.
pub(crate) fn aligned_at<'a>(
    a: &'a Poly,
    b: &'a Poly,
    index: usize,
) -> Result<(Cow<'a, Poly>, Cow<'a, Poly>, usize)> {
    let name = a
        .vars()
        .names()
        .get(index)
        .ok_or_else(|| Error::UnknownVariable(format!("number {index}")))?
        .clone();
    let (a, b) = Poly::aligned(a, b);
    let index = a
        .vars()
        .index_of(&name)
        .expect("the union holds a's variables");
    Ok((a, b, index))
}

/// A polynomial as its coefficients in one variable, ascending; each coefficient is free of
/// that variable. Trimmed: the last coefficient is not zero.
type Dense = Vec<Poly>;

fn dense(p: &Poly, index: usize) -> Dense {
    trimmed(p.coefficients_in(index))
}

fn trimmed(mut d: Dense) -> Dense {
    while d.last().is_some_and(Poly::is_zero) {
        d.pop();
    }
    d
}

fn undense(d: &[Poly], index: usize, zero: &Poly) -> Result<Poly> {
    let x = zero.var(index);
    let mut acc = zero.clone();
    for c in d.iter().rev() {
        acc = &acc.checked_mul(&x)? + c;
    }
    Ok(acc)
}

fn degree(d: &Dense) -> usize {
    d.len().saturating_sub(1)
}

/// The pseudo-remainder `lc(b)^(deg a - deg b + 1) a mod b` (`deg a >= deg b`, `b` non-zero).
fn pseudo_remainder(a: &Dense, b: &Dense) -> Result<Dense> {
    let db = degree(b);
    let lead = &b[db];
    let mut r = a.clone();
    let mut steps = degree(a) + 1 - db;
    while !r.is_empty() && degree(&r) >= db {
        let top = r[degree(&r)].clone();
        let shift = degree(&r) - db;
        for c in r.iter_mut() {
            *c = c.checked_mul(lead)?;
        }
        for (k, bk) in b.iter().enumerate() {
            r[shift + k] -= &top.checked_mul(bk)?;
        }
        r = trimmed(r);
        steps -= 1;
    }
    // Scale for the steps a cancellation skipped, so the result is the pseudo-remainder.
    if steps > 0 {
        let factor = lead.pow(steps as u32)?;
        for c in r.iter_mut() {
            *c = c.checked_mul(&factor)?;
        }
    }
    Ok(r)
}

fn divided(d: Dense, by: &Poly) -> Result<Dense> {
    d.into_iter().map(|c| c.div_exact(by)).collect()
}

/// The resultant of `a` and `b` with respect to their variable number `index` (over the
/// union of their maps, `index` counted in `a`'s map): a polynomial free of that variable,
/// zero exactly when `a` and `b` have a common factor of positive degree in it. The resultant
/// with a polynomial free of the variable `b = c` is `c^deg a`; with a zero polynomial, zero.
///
/// The degrees in the eliminated variable are the actual degrees (the leading coefficients
/// are those of `a` and `b`), as in the determinant of the Sylvester matrix.
///
/// When at most one other variable occurs, by evaluation at points and interpolation modulo
/// word-sized primes, as many as a Hadamard bound on the coefficients needs (exact; 94 ms for
/// two dense polynomials of degree 15 in each variable, `cargo bench -p hopf-benches --bench
/// poly -- resultant` on a shared 2-core machine under load); otherwise by the subresultant
/// remainder sequence (Collins, Brown; Cohen's Algorithm 3.3.7).
///
/// # Errors
///
/// [`Error::UnknownVariable`] if `index` is not below `a.nvars()`; [`Error::ExponentOverflow`]
/// or [`Error::TooLarge`] where a product or power would be too large.
///
/// ```
/// use hopf_poly::{resultant, Poly};
/// // The circle and the line y = x meet where 2 x^2 = 1.
/// let circle = Poly::parse("x^2 + y^2 - 1").unwrap();
/// let line = Poly::parse_in("y - x", circle.vars()).unwrap();
/// let y = circle.vars().index_of("y").unwrap();
/// assert_eq!(resultant(&circle, &line, y).unwrap().to_plain(), "2*x^2 - 1");
/// ```
pub fn resultant(a: &Poly, b: &Poly, index: usize) -> Result<Poly> {
    let (a, b, index) = aligned_at(a, b, index)?;
    let zero = a.zero();
    if a.degree(index) > 0 && b.degree(index) > 0 {
        let (da, db) = (a.degrees(), b.degrees());
        let others: Vec<usize> = (0..a.nvars())
            .filter(|&v| v != index && (da[v] > 0 || db[v] > 0))
            .collect();
        if others.len() <= 1 {
            return Ok(bivariate_resultant(&a, &b, index, others.first().copied()));
        }
    }
    let (mut a, mut b) = (dense(&a, index), dense(&b, index));
    if a.is_empty() || b.is_empty() {
        return Ok(zero);
    }
    let mut negate = false;
    if degree(&a) < degree(&b) {
        std::mem::swap(&mut a, &mut b);
        negate = degree(&a) % 2 == 1 && degree(&b) % 2 == 1;
    }
    if degree(&b) == 0 {
        return with_sign(b[0].pow(degree(&a) as u32)?, negate);
    }
    let (mut g, mut h) = (zero.one(), zero.one());
    loop {
        let delta = degree(&a) - degree(&b);
        if degree(&a) % 2 == 1 && degree(&b) % 2 == 1 {
            negate = !negate;
        }
        let r = pseudo_remainder(&a, &b)?;
        if r.is_empty() {
            return Ok(zero);
        }
        a = b;
        b = divided(r, &g.checked_mul(&h.pow(delta as u32)?)?)?;
        g = a[degree(&a)].clone();
        h = next_h(&g, &h, delta)?;
        if degree(&b) == 0 {
            let da = degree(&a) as u32;
            let last = b[0].pow(da)?;
            let value = if da == 0 {
                last
            } else {
                last.div_exact(&h.pow(da - 1)?)?
            };
            return with_sign(value, negate);
        }
    }
}

/// `h^(1 - delta) g^delta`, an exact division for `delta >= 1`.
fn next_h(g: &Poly, h: &Poly, delta: usize) -> Result<Poly> {
    if delta == 0 {
        return Ok(h.clone());
    }
    g.pow(delta as u32)?.div_exact(&h.pow(delta as u32 - 1)?)
}

fn with_sign(p: Poly, negate: bool) -> Result<Poly> {
    Ok(if negate { -p } else { p })
}

impl Poly {
    /// The greatest common divisor, normalised by [`Poly::primitive_part`] (integer
    /// coefficients with gcd 1, positive leading term); zero only when both are zero, one when
    /// they are coprime. Recursive: contents in the first variable either uses, and a
    /// subresultant remainder sequence (Cohen's Algorithm 3.3.1) for the primitive parts.
    ///
    /// # Errors
    ///
    /// [`Error::ExponentOverflow`] or [`Error::TooLarge`] where an intermediate result would
    /// be too large.
    ///
    /// ```
    /// use hopf_poly::Poly;
    /// let a = Poly::parse("(x + y)^2 * (x - 2)").unwrap();
    /// let b = Poly::parse("(x + y) * (x*y + 1) * 3").unwrap();
    /// assert_eq!(a.gcd(&b).unwrap().to_plain(), "x + y");
    /// ```
    pub fn gcd(&self, other: &Poly) -> Result<Poly> {
        let (a, b) = Poly::aligned(self, other);
        if a.is_zero() {
            return Ok(b.primitive_part());
        }
        if b.is_zero() {
            return Ok(a.primitive_part());
        }
        let degrees_a = a.degrees();
        let degrees_b = b.degrees();
        let Some(index) = (0..a.nvars()).find(|&v| degrees_a[v] > 0 || degrees_b[v] > 0) else {
            return Ok(a.one());
        };
        let (ca, cb) = (a.content_in(index)?, b.content_in(index)?);
        let content = ca.gcd(&cb)?;
        let (mut pa, mut pb) = (
            dense(&a.div_exact(&ca)?, index),
            dense(&b.div_exact(&cb)?, index),
        );
        if degree(&pa) < degree(&pb) {
            std::mem::swap(&mut pa, &mut pb);
        }
        let zero = a.zero();
        let primitive = if degree(&pb) == 0 {
            zero.one()
        } else {
            let last = subresultant_gcd_chain(pa, pb, &zero)?;
            let p = undense(&last, index, &zero)?;
            p.div_exact(&p.content_in(index)?)?
        };
        Ok(content.checked_mul(&primitive)?.primitive_part())
    }

    /// The content in variable number `index`: the gcd of the coefficients of `self` as a
    /// polynomial in that variable (free of it; normalised as [`Poly::gcd`]).
    ///
    /// ```
    /// use hopf_poly::Poly;
    /// let p = Poly::parse("(y^2 - 1) * x^2 + (2*y + 2) * x").unwrap();
    /// let x = p.vars().index_of("x").unwrap();
    /// assert_eq!(p.content_in(x).unwrap().to_plain(), "y + 1");
    /// ```
    pub fn content_in(&self, index: usize) -> Result<Poly> {
        let mut g = self.zero();
        for c in dense(self, index) {
            g = g.gcd(&c)?;
            if g.is_constant() && !g.is_zero() {
                break;
            }
        }
        Ok(g)
    }

    /// The square-free part with respect to variable number `index`: `self / gcd(self,
    /// d self / d x)`, primitive. It is the product of the distinct irreducible factors that
    /// contain the variable, each once (factors free of it are dropped).
    ///
    /// ```
    /// use hopf_poly::Poly;
    /// let p = Poly::parse("y^3 * (x - y)^2 * (x + 1)").unwrap();
    /// let x = p.vars().index_of("x").unwrap();
    /// let expected = Poly::parse_in("(x - y)*(x + 1)", p.vars()).unwrap().primitive_part();
    /// assert_eq!(p.square_free_part_in(x).unwrap(), expected);
    /// ```
    pub fn square_free_part_in(&self, index: usize) -> Result<Poly> {
        if self.is_zero() {
            return Ok(self.clone());
        }
        if self.degree(index) == 0 {
            return Ok(self.one());
        }
        // Factors free of the variable divide both `self` and its derivative: drop them first.
        let primitive = self.div_exact(&self.content_in(index)?)?;
        if primitive.is_square_free_in_modular(index)? {
            return Ok(primitive.primitive_part());
        }
        let g = primitive.gcd(&primitive.derivative(index))?;
        Ok(primitive.div_exact(&g)?.primitive_part())
    }

    /// True when `self` is certainly square-free in variable number `index`: at a point of
    /// the other variables that keeps its degree in that one, the univariate image is
    /// square-free modulo a prime ([`UniPoly::is_square_free_modular`]; a square factor would
    /// survive both maps). `false` proves nothing. A cheap test before a gcd.
    fn is_square_free_in_modular(&self, index: usize) -> Result<bool> {
        let degree = self.degree(index);
        for attempt in 0..3 {
            let mut image = self.clone();
            for v in (0..self.nvars()).filter(|&v| v != index) {
                let at = BigRational::from_integer(BigInt::from(2 + v + 7 * attempt));
                image = image.substitute(v, &image.constant(at))?;
            }
            if image.degree(index) == degree {
                return Ok(UniPoly::from_poly(&image, index)?.is_square_free_modular());
            }
        }
        Ok(false)
    }

    /// The square-free part: `self / gcd(self, all partial derivatives)`, primitive, the
    /// product of the distinct irreducible factors of `self`, each once (a constant for a
    /// constant).
    ///
    /// ```
    /// use hopf_poly::Poly;
    /// let p = Poly::parse("-4 * y^3 * (x - y)^2 * (x + 1)").unwrap();
    /// let expected = Poly::parse_in("y*(x - y)*(x + 1)", p.vars()).unwrap().primitive_part();
    /// assert_eq!(p.square_free_part().unwrap(), expected);
    /// ```
    pub fn square_free_part(&self) -> Result<Poly> {
        if self.is_constant() {
            return Ok(self.primitive_part());
        }
        let mut g = self.clone();
        for v in 0..self.nvars() {
            if g.is_constant() {
                break;
            }
            g = g.gcd(&self.derivative(v))?;
        }
        Ok(self.div_exact(&g)?.primitive_part())
    }

    /// `self = constant * monomial * rest`: the rational [`Poly::content`] (its sign makes the
    /// rest's leading coefficient positive), the exponents of the largest monomial dividing
    /// every term (one per variable of the map), and the rest, a primitive polynomial with
    /// integer coefficients that no variable divides. Zero splits into `(0, zeros, 0)`.
    ///
    /// ```
    /// use hopf_poly::{ratio, Poly};
    /// let p = Poly::parse("-6*x^2*y^3 + 3/2*x^3*y^2").unwrap();
    /// let (c, monomial, rest) = p.split_monomial_content();
    /// assert_eq!(c, ratio(3, 2));
    /// assert_eq!(monomial, vec![2, 2]);
    /// assert_eq!(rest.to_plain(), "x - 4*y");
    /// ```
    pub fn split_monomial_content(&self) -> (BigRational, Vec<u16>, Poly) {
        let (content, low) = self.monomial_content();
        if self.is_zero() {
            return (content, low, self.clone());
        }
        // rest = numerator * (lcm / denominator) / gcd, in integers (no rational gcds).
        let (g, l) = (content.numer().abs(), content.denom());
        let negative = content.is_negative();
        let terms = self
            .terms()
            .map(|(c, e)| {
                let mut n = c.numer() * (l / c.denom()) / &g;
                if negative {
                    n = -n;
                }
                let e = e.iter().zip(&low).map(|(x, l)| x - l).collect();
                (BigRational::new_raw(n, BigInt::one()), e)
            })
            .collect();
        (content, low, Poly::from_terms(self.vars(), terms))
    }

    /// The constant and the monomial of [`Poly::split_monomial_content`], without forming the
    /// rest (one pass of integer gcds over the coefficients).
    ///
    /// ```
    /// use hopf_poly::{ratio, Poly};
    /// let (c, monomial) = Poly::parse("-6*x^2*y^3 + 3/2*x^3*y^2").unwrap().monomial_content();
    /// assert_eq!((c, monomial), (ratio(3, 2), vec![2, 2]));
    /// ```
    pub fn monomial_content(&self) -> (BigRational, Vec<u16>) {
        let n = self.nvars();
        if self.is_zero() {
            return (BigRational::zero(), vec![0; n]);
        }
        let mut low = self.exponents(0).to_vec();
        for (_, e) in self.terms() {
            for (l, &x) in low.iter_mut().zip(e) {
                *l = (*l).min(x);
            }
        }
        (self.content(), low)
    }
}

/// The last non-zero polynomial of the subresultant sequence of primitive `a`, `b` (`deg a
/// >= deg b >= 1`): a multiple of their gcd by a factor free of the variable.
fn subresultant_gcd_chain(mut a: Dense, mut b: Dense, zero: &Poly) -> Result<Dense> {
    let (mut g, mut h) = (zero.one(), zero.one());
    loop {
        let delta = degree(&a) - degree(&b);
        let r = pseudo_remainder(&a, &b)?;
        if r.is_empty() {
            return Ok(b);
        }
        if degree(&r) == 0 {
            return Ok(vec![zero.one()]);
        }
        a = b;
        b = divided(r, &g.checked_mul(&h.pow(delta as u32)?)?)?;
        g = a[degree(&a)].clone();
        h = next_h(&g, &h, delta)?;
    }
}
