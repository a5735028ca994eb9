//! Exact division of polynomials (the quotient or `Err(NotDivisible)`).

use std::collections::BTreeMap;

use num_rational::BigRational;
use num_traits::Zero;

use crate::coeff;
use crate::error::{Error, Result};
use crate::pack::Packing;
use crate::poly::Poly;

impl Poly {
    /// The exact quotient `self / divisor`: the polynomial `q` with `q * divisor == self`. The
    /// two may have different variable maps: the quotient is over their union.
    ///
    /// Works term by term from the leading term (lexicographic order), keeping the running
    /// remainder in an ordered map of packed keys, so the cost is about
    /// `terms(quotient) * terms(divisor)` coefficient operations.
    ///
    /// # Errors
    ///
    /// [`Error::DivisionByZero`] for a zero divisor, [`Error::NotDivisible`] when `divisor` does
    /// not divide `self` (a remainder would be left).
    ///
    /// ```
    /// use hopf_poly::{Error, Poly};
    /// let p = Poly::parse("x^3 - y^3").unwrap();
    /// let q = p.div_exact(&Poly::parse("x - y").unwrap()).unwrap();
    /// assert_eq!(q.to_plain(), "x^2 + x*y + y^2");
    /// // Rational coefficients divide exactly too.
    /// let r = Poly::parse("x^2/4 - 1").unwrap().div_exact(&Poly::parse("x + 2").unwrap());
    /// assert_eq!(r.unwrap().to_plain(), "1/4*x - 1/2");
    /// // x^3 - y^3 = (x + y)(x^2 - x y + y^2) - 2 y^3: a remainder, so no quotient.
    /// assert_eq!(p.div_exact(&Poly::parse("x + y").unwrap()), Err(Error::NotDivisible));
    /// assert_eq!(p.div_exact(&p.zero()), Err(Error::DivisionByZero));
    /// ```
    pub fn div_exact(&self, divisor: &Poly) -> Result<Poly> {
        if divisor.is_zero() {
            return Err(Error::DivisionByZero);
        }
        let (a, b) = Poly::aligned(self, divisor);
        let (a, b) = (a.as_ref(), b.as_ref());
        if a.is_zero() {
            return Ok(a.zero());
        }
        if let Some(c) = b.constant_value() {
            return a.div_scalar(&c);
        }
        let da = a.degrees();
        let db = b.degrees();
        if da.iter().zip(&db).any(|(x, y)| y > x) {
            return Err(Error::NotDivisible);
        }
        let Some(packing) = Packing::new(&da) else {
            return div_exact_unpacked(a, b);
        };
        let n = a.nvars();
        let kb: Vec<u64> = (0..b.nterms())
            .map(|j| packing.pack(b.exponents(j)))
            .collect();
        let mut remainder: BTreeMap<u64, BigRational> = (0..a.nterms())
            .map(|i| (packing.pack(a.exponents(i)), a.coeffs[i].clone()))
            .collect();
        let lead = &b.coeffs[0];
        let mut quotient = a.zero();
        let mut e = vec![0u16; n];
        while let Some((key, c)) = remainder.pop_last() {
            if !packing.divides(kb[0], key) {
                return Err(Error::NotDivisible);
            }
            let qkey = key - kb[0];
            // Every product q_t * b_j must stay within the dividend's degrees.
            if (0..n).any(|v| packing.field(qkey, v) + db[v] > da[v]) {
                return Err(Error::NotDivisible);
            }
            let qc = coeff::div(&c, lead);
            for (j, &bk) in kb.iter().enumerate().skip(1) {
                let entry = remainder.entry(qkey + bk).or_insert_with(BigRational::zero);
                coeff::sub_assign(entry, &coeff::mul(&qc, &b.coeffs[j]));
                if entry.is_zero() {
                    remainder.remove(&(qkey + bk));
                }
            }
            packing.unpack(qkey, &mut e);
            quotient.coeffs.push(qc);
            quotient.exps.extend_from_slice(&e);
        }
        quotient.debug_check();
        Ok(quotient)
    }
}

/// Division on exponent vectors, for degrees too large to pack in 64 bits.
fn div_exact_unpacked(a: &Poly, b: &Poly) -> Result<Poly> {
    let mut remainder: BTreeMap<Vec<u16>, BigRational> =
        a.terms().map(|(c, e)| (e.to_vec(), c.clone())).collect();
    let lead = b.exponents(0).to_vec();
    let lead_inverse = b.coeffs[0].recip();
    let mut terms = Vec::new();
    while let Some((key, c)) = remainder.pop_last() {
        if key.iter().zip(&lead).any(|(x, y)| x < y) {
            return Err(Error::NotDivisible);
        }
        let qe: Vec<u16> = key.iter().zip(&lead).map(|(x, y)| x - y).collect();
        let qc = c * &lead_inverse;
        for (bc, be) in b.terms().skip(1) {
            let mut k: Vec<u16> = Vec::with_capacity(qe.len());
            for (x, y) in qe.iter().zip(be) {
                k.push(x.checked_add(*y).ok_or(Error::NotDivisible)?);
            }
            let entry = remainder.entry(k.clone()).or_insert_with(BigRational::zero);
            *entry -= &qc * bc;
            if entry.is_zero() {
                remainder.remove(&k);
            }
        }
        terms.push((qc, qe));
    }
    Ok(Poly::from_terms(&a.vars, terms))
}
