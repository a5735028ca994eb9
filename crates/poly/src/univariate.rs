//! `UniPoly`: a dense univariate polynomial over Q, with division, gcd and square-free parts.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::coeff;
use crate::error::{Error, Result};
use crate::poly::Poly;
use crate::vars::VarMap;

/// A univariate polynomial with rational coefficients, dense in ascending order:
/// `coefficients()[k]` is the coefficient of `x^k`.
///
/// **Invariant:** the last coefficient is not zero (the zero polynomial has none), so each
/// polynomial has one representation and `==` is equality of polynomials.
///
/// ```
/// use hopf_poly::{ratio, UniPoly};
/// let p = UniPoly::parse("x^3 - 2*x", "x").unwrap();
/// assert_eq!(p.degree(), 3);
/// assert_eq!(p.eval(&ratio(1, 2)), ratio(-7, 8));
/// assert_eq!(p.derivative(), UniPoly::parse("3*x^2 - 2", "x").unwrap());
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct UniPoly {
    coeffs: Vec<BigRational>,
}

impl UniPoly {
    /// The polynomial `sum coeffs[k] x^k` (trailing zeros are dropped).
    pub fn new(mut coeffs: Vec<BigRational>) -> UniPoly {
        while coeffs.last().is_some_and(Zero::is_zero) {
            coeffs.pop();
        }
        UniPoly { coeffs }
    }

    /// The polynomial with integer coefficients `coeffs` (ascending).
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// assert_eq!(UniPoly::from_integers(&[-1, 0, 1]), UniPoly::parse("x^2 - 1", "x").unwrap());
    /// ```
    pub fn from_integers(coeffs: &[i64]) -> UniPoly {
        UniPoly::new(
            coeffs
                .iter()
                .map(|&c| BigRational::from_integer(BigInt::from(c)))
                .collect(),
        )
    }

    /// The zero polynomial.
    pub fn zero() -> UniPoly {
        UniPoly { coeffs: Vec::new() }
    }

    /// The constant `c`.
    pub fn constant(c: BigRational) -> UniPoly {
        UniPoly::new(vec![c])
    }

    /// `prod (x - r)` over `roots` (one for no roots).
    ///
    /// ```
    /// use hopf_poly::{rational, UniPoly};
    /// let p = UniPoly::from_roots(&[rational(1), rational(-2)]);
    /// assert_eq!(p, UniPoly::parse("x^2 + x - 2", "x").unwrap());
    /// ```
    pub fn from_roots(roots: &[BigRational]) -> UniPoly {
        let mut c = vec![BigRational::one()];
        for r in roots {
            let mut next = vec![BigRational::zero(); c.len() + 1];
            for (k, ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= ck * r;
            }
            c = next;
        }
        UniPoly::new(c)
    }

    /// Reads `text` as a polynomial in the one variable `var`; errors as [`Poly::parse`] and
    /// [`UniPoly::from_poly`].
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// assert_eq!(UniPoly::parse("(t - 1)^2", "t").unwrap(), UniPoly::from_integers(&[1, -2, 1]));
    /// assert!(UniPoly::parse("t*s", "t").is_err());
    /// ```
    pub fn parse(text: &str, var: &str) -> Result<UniPoly> {
        let p = Poly::parse_in(text, &VarMap::new(&[var]))?;
        let index = p.vars().index_of(var).expect("the map starts with var");
        UniPoly::from_poly(&p, index)
    }

    /// `p` as a polynomial in its variable number `index`; [`Error::ExtraVariable`] when another
    /// variable occurs in `p` (unused variables of the map do not count).
    ///
    /// ```
    /// use hopf_poly::{Poly, UniPoly};
    /// let p = Poly::parse("y^2 + 3").unwrap();
    /// let y = p.vars().index_of("y").unwrap();
    /// assert_eq!(UniPoly::from_poly(&p, y).unwrap(), UniPoly::from_integers(&[3, 0, 1]));
    /// let q = Poly::parse("x*y").unwrap();
    /// assert!(UniPoly::from_poly(&q, q.vars().index_of("x").unwrap()).is_err());
    /// ```
    pub fn from_poly(p: &Poly, index: usize) -> Result<UniPoly> {
        let mut coeffs = vec![BigRational::zero(); p.degree(index) as usize + 1];
        for (c, e) in p.terms() {
            if let Some(other) = e.iter().enumerate().position(|(v, &k)| v != index && k > 0) {
                return Err(Error::ExtraVariable {
                    found: p.vars().names()[other].clone(),
                    allowed: format!("`{}`", p.vars().names()[index]),
                });
            }
            coeffs[e[index] as usize] = c.clone();
        }
        Ok(UniPoly::new(coeffs))
    }

    /// This polynomial in variable number `index` of `vars` (panics if out of range).
    ///
    /// ```
    /// use hopf_poly::{UniPoly, VarMap};
    /// let p = UniPoly::from_integers(&[1, 0, 2]);
    /// assert_eq!(p.to_poly(&VarMap::new(&["z"]), 0).to_plain(), "2*z^2 + 1");
    /// ```
    pub fn to_poly(&self, vars: &VarMap, index: usize) -> Poly {
        assert!(index < vars.len(), "variable index out of range");
        let terms = self
            .coeffs
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let mut e = vec![0u16; vars.len()];
                e[index] = u16::try_from(k).expect("degree within the exponent limit");
                (c.clone(), e)
            })
            .collect();
        Poly::from_terms(vars, terms)
    }

    /// The coefficients, ascending (empty for zero).
    pub fn coefficients(&self) -> &[BigRational] {
        &self.coeffs
    }

    /// The degree (0 for constants and for the zero polynomial; see [`UniPoly::is_zero`]).
    pub fn degree(&self) -> usize {
        self.coeffs.len().saturating_sub(1)
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// True for a constant (zero included).
    pub fn is_constant(&self) -> bool {
        self.coeffs.len() <= 1
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn leading(&self) -> BigRational {
        self.coeffs
            .last()
            .cloned()
            .unwrap_or_else(BigRational::zero)
    }

    /// The exact value at `x` (Horner).
    pub fn eval(&self, x: &BigRational) -> BigRational {
        self.coeffs
            .iter()
            .rev()
            .fold(BigRational::zero(), |acc, c| acc * x + c)
    }

    /// The derivative.
    pub fn derivative(&self) -> UniPoly {
        UniPoly::new(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * BigRational::from_integer(BigInt::from(k)))
                .collect(),
        )
    }

    /// Every coefficient times `c`.
    pub fn scale(&self, c: &BigRational) -> UniPoly {
        UniPoly::new(self.coeffs.iter().map(|x| coeff::mul(x, c)).collect())
    }

    /// The product.
    pub fn mul(&self, other: &UniPoly) -> UniPoly {
        if self.is_zero() || other.is_zero() {
            return UniPoly::zero();
        }
        let mut out = vec![BigRational::zero(); self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            for (j, b) in other.coeffs.iter().enumerate() {
                coeff::add_assign(&mut out[i + j], &coeff::mul(a, b));
            }
        }
        UniPoly::new(out)
    }

    /// The difference `self - other`.
    pub fn sub(&self, other: &UniPoly) -> UniPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        let zero = BigRational::zero();
        UniPoly::new(
            (0..n)
                .map(|k| self.coeffs.get(k).unwrap_or(&zero) - other.coeffs.get(k).unwrap_or(&zero))
                .collect(),
        )
    }

    /// Quotient and remainder of `self / divisor` (`deg remainder < deg divisor`);
    /// [`Error::DivisionByZero`] for a zero divisor.
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// let (q, r) = UniPoly::from_integers(&[1, 0, 1]).div_rem(&UniPoly::from_integers(&[1, 1])).unwrap();
    /// assert_eq!((q, r), (UniPoly::from_integers(&[-1, 1]), UniPoly::from_integers(&[2])));
    /// ```
    pub fn div_rem(&self, divisor: &UniPoly) -> Result<(UniPoly, UniPoly)> {
        let Some(lead) = divisor.coeffs.last() else {
            return Err(Error::DivisionByZero);
        };
        let d = divisor.degree();
        let mut r = self.coeffs.clone();
        if r.len() <= d {
            return Ok((UniPoly::zero(), self.clone()));
        }
        let mut q = vec![BigRational::zero(); r.len() - d];
        for shift in (0..q.len()).rev() {
            let top = &r[shift + d];
            if top.is_zero() {
                continue;
            }
            let factor = coeff::div(top, lead);
            for (k, c) in divisor.coeffs.iter().enumerate() {
                coeff::sub_assign(&mut r[shift + k], &coeff::mul(&factor, c));
            }
            q[shift] = factor;
        }
        r.truncate(d);
        Ok((UniPoly::new(q), UniPoly::new(r)))
    }

    /// The exact quotient; [`Error::NotDivisible`] when a remainder is left,
    /// [`Error::DivisionByZero`] for a zero divisor.
    pub fn div_exact(&self, divisor: &UniPoly) -> Result<UniPoly> {
        let (q, r) = self.div_rem(divisor)?;
        if r.is_zero() {
            Ok(q)
        } else {
            Err(Error::NotDivisible)
        }
    }

    /// The monic multiple (leading coefficient 1); zero stays zero.
    pub fn monic(&self) -> UniPoly {
        match self.coeffs.last() {
            None => UniPoly::zero(),
            Some(lead) => self.scale(&lead.recip()),
        }
    }

    /// The integer primitive multiple: integer coefficients with gcd 1 and a positive leading
    /// coefficient (empty for zero).
    pub fn primitive_integers(&self) -> Vec<BigInt> {
        let Some(lead) = self.coeffs.last() else {
            return Vec::new();
        };
        let l = coeff::denominator_lcm(self.coeffs.iter());
        let ints: Vec<BigInt> = self
            .coeffs
            .iter()
            .map(|c| c.numer() * (&l / c.denom()))
            .collect();
        let g = ints.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
        let sign = if lead.is_negative() { -g } else { g };
        ints.into_iter().map(|c| c / &sign).collect()
    }

    /// The integer primitive multiple as a `UniPoly` (see [`UniPoly::primitive_integers`]).
    pub fn primitive(&self) -> UniPoly {
        UniPoly::new(
            self.primitive_integers()
                .into_iter()
                .map(BigRational::from_integer)
                .collect(),
        )
    }

    /// The monic greatest common divisor (zero only when both are zero), by a primitive
    /// remainder sequence over the integers.
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// let a = UniPoly::parse("(x - 1)^2 * (x + 2)", "x").unwrap();
    /// let b = UniPoly::parse("(x - 1) * (2*x + 3)", "x").unwrap();
    /// assert_eq!(a.gcd(&b), UniPoly::parse("x - 1", "x").unwrap());
    /// ```
    pub fn gcd(&self, other: &UniPoly) -> UniPoly {
        let (mut a, mut b) = (self.primitive(), other.primitive());
        if a.degree() < b.degree() {
            std::mem::swap(&mut a, &mut b);
        }
        while !b.is_zero() {
            let r = pseudo_remainder(&a, &b);
            a = b;
            b = r.primitive();
        }
        a.monic()
    }

    /// The square-free part `p / gcd(p, p')`, monic: the product of the distinct monic
    /// irreducible factors (zero for zero).
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// let p = UniPoly::parse("3*(x - 1)^3 * (x + 2)", "x").unwrap();
    /// assert_eq!(p.square_free_part(), UniPoly::parse("(x - 1)*(x + 2)", "x").unwrap());
    /// ```
    pub fn square_free_part(&self) -> UniPoly {
        if self.is_zero() {
            return UniPoly::zero();
        }
        if self.is_square_free_modular() {
            return self.monic();
        }
        let g = self.gcd(&self.derivative());
        self.div_exact(&g).expect("the gcd divides").monic()
    }

    /// True when `self` and its derivative are coprime modulo a large prime that does not
    /// divide the leading coefficient: then `self` is square-free (the converse may fail for an
    /// unlucky prime, so `false` proves nothing). A cheap test before a gcd over Q.
    pub(crate) fn is_square_free_modular(&self) -> bool {
        let ints = self.primitive_integers();
        if ints.len() < 2 {
            return false;
        }
        let prime = crate::modular::primes()
            .next()
            .expect("primes below 2^62 exist");
        let p: Vec<u64> = ints.iter().map(|c| prime.reduce(c)).collect();
        if p[p.len() - 1] == 0 {
            return false;
        }
        let dp: Vec<u64> = p
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, &c)| prime.mul(c, k as u64 % prime.value()))
            .collect();
        modular_gcd_degree(prime, p, dp) == Some(0)
    }

    /// Yun's square-free decomposition: monic, pairwise coprime, square-free `f_1, f_2, ...`
    /// with `self = c * prod f_k^k` (`factors[k - 1] = f_k`, trailing ones dropped; empty for a
    /// constant).
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// let p = UniPoly::parse("(x - 1) * (x + 1)^3", "x").unwrap();
    /// let f = p.square_free_decomposition();
    /// assert_eq!(f, vec![UniPoly::parse("x - 1", "x").unwrap(), UniPoly::from_integers(&[1]),
    ///                    UniPoly::parse("x + 1", "x").unwrap()]);
    /// ```
    pub fn square_free_decomposition(&self) -> Vec<UniPoly> {
        if self.is_constant() {
            return Vec::new();
        }
        let d = self.derivative();
        let a = self.gcd(&d);
        let mut b = self.div_exact(&a).expect("the gcd divides");
        let mut c = d.div_exact(&a).expect("the gcd divides");
        let mut factors = Vec::new();
        loop {
            let e = c.sub(&b.derivative());
            if b.is_constant() {
                break;
            }
            let f = b.gcd(&e);
            b = b.div_exact(&f).expect("the gcd divides");
            c = e.div_exact(&f).expect("the gcd divides");
            factors.push(f.monic());
        }
        while factors.last().is_some_and(UniPoly::is_constant) {
            factors.pop();
        }
        factors
    }
}

/// The pseudo-remainder `lc(b)^(deg a - deg b + 1) a mod b` (exact over Q, scaled so integer
/// inputs stay integer).
fn pseudo_remainder(a: &UniPoly, b: &UniPoly) -> UniPoly {
    if a.degree() < b.degree() {
        return a.clone();
    }
    let lead = b.leading();
    let power = num_traits::pow::pow(lead, a.degree() - b.degree() + 1);
    a.scale(&power)
        .div_rem(b)
        .expect("b is not zero in a remainder sequence")
        .1
}

/// The degree of `gcd(a, b)` over the integers modulo `prime` (`None` if both are zero).
fn modular_gcd_degree(prime: crate::modular::Prime, a: Vec<u64>, b: Vec<u64>) -> Option<usize> {
    let trimmed = |mut p: Vec<u64>| {
        while p.last() == Some(&0) {
            p.pop();
        }
        p
    };
    let (mut a, mut b) = (trimmed(a), trimmed(b));
    while !b.is_empty() {
        let r = crate::modular_resultant::remainder(&a, &b, prime);
        a = b;
        b = r;
    }
    a.len().checked_sub(1)
}
