//! `Poly`: a sparse multivariate polynomial over Q in flat, sorted form.

use std::borrow::Cow;
use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::error::{Error, Result};
use crate::vars::VarMap;

/// Largest exponent a variable may carry in one term.
pub const MAX_EXPONENT: u32 = u16::MAX as u32;

/// A multivariate polynomial with rational coefficients.
///
/// Terms are stored flat: `coeffs[i]` is the coefficient of the monomial whose exponents are
/// `exps[i * n .. (i + 1) * n]` with `n = vars.len()`.
///
/// **Invariant:** terms are in strictly decreasing lexicographic order of their exponent vectors
/// (variable 0 most significant), and no coefficient is zero, so each polynomial has one
/// representation over a given map. [`Poly::check_invariants`] verifies it (debug builds check
/// it after every operation).
///
/// Equality is as polynomials: two polynomials over different maps are equal when they agree
/// after writing both over the union of the maps (unused variables do not count).
///
/// Read one with [`Poly::parse`]; `+`, `-`, `*` work on references and values (see
/// [`Poly::mul_with`] for multiplication, [`Poly::div_exact`] for exact division).
#[derive(Clone, Debug)]
pub struct Poly {
    pub(crate) vars: VarMap,
    pub(crate) coeffs: Vec<BigRational>,
    pub(crate) exps: Vec<u16>,
}

impl Poly {
    /// The zero polynomial over `vars`.
    pub fn zero_in(vars: &VarMap) -> Poly {
        Poly {
            vars: vars.clone(),
            coeffs: Vec::new(),
            exps: Vec::new(),
        }
    }

    /// The constant `c` over `vars`.
    pub fn constant_in(vars: &VarMap, c: BigRational) -> Poly {
        let mut p = Poly::zero_in(vars);
        if !c.is_zero() {
            p.coeffs.push(c);
            p.exps.resize(vars.len(), 0);
        }
        p
    }

    /// The variable number `index` of `vars` as a polynomial. Panics if out of range.
    pub fn var_in(vars: &VarMap, index: usize) -> Poly {
        assert!(index < vars.len(), "variable index out of range");
        let mut exps = vec![0u16; vars.len()];
        exps[index] = 1;
        Poly {
            vars: vars.clone(),
            coeffs: vec![BigRational::one()],
            exps,
        }
    }

    /// A polynomial from unordered terms `(coefficient, exponents)`; like terms are combined and
    /// zero terms dropped. Every exponent vector must have `vars.len()` entries (checked in
    /// debug builds).
    pub fn from_terms(vars: &VarMap, mut terms: Vec<(BigRational, Vec<u16>)>) -> Poly {
        let n = vars.len();
        debug_assert!(terms.iter().all(|(_, e)| e.len() == n));
        // Unstable: no scratch buffer as large as the terms (like terms are summed exactly, in
        // any order).
        terms.sort_unstable_by(|a, b| b.1.cmp(&a.1));
        let mut p = Poly::zero_in(vars);
        for (c, e) in terms {
            let last = p.coeffs.len();
            if last > 0 && p.exps[(last - 1) * n..] == e[..] {
                p.coeffs[last - 1] += c;
                if p.coeffs[last - 1].is_zero() {
                    p.coeffs.pop();
                    p.exps.truncate((last - 1) * n);
                }
            } else if !c.is_zero() {
                p.coeffs.push(c);
                p.exps.extend_from_slice(&e);
            }
        }
        p.debug_check();
        p
    }

    /// The zero polynomial over the same variables.
    pub fn zero(&self) -> Poly {
        Poly::zero_in(&self.vars)
    }

    /// The one polynomial over the same variables.
    pub fn one(&self) -> Poly {
        Poly::constant_in(&self.vars, BigRational::one())
    }

    /// A constant over the same variables.
    pub fn constant(&self, c: BigRational) -> Poly {
        Poly::constant_in(&self.vars, c)
    }

    /// An integer constant over the same variables.
    pub fn integer(&self, c: i64) -> Poly {
        Poly::constant_in(&self.vars, BigRational::from_integer(BigInt::from(c)))
    }

    /// Variable number `index` over the same variables. Panics if out of range.
    pub fn var(&self, index: usize) -> Poly {
        Poly::var_in(&self.vars, index)
    }

    /// The variable called `name` as a polynomial, over this map with `name` appended if it is
    /// new.
    pub fn var_named(&self, name: &str) -> Poly {
        let vars = self.vars.with_var(name);
        let index = vars.index_of(name).expect("just added");
        Poly::var_in(&vars, index)
    }

    /// The variable map.
    pub fn vars(&self) -> &VarMap {
        &self.vars
    }

    /// Number of variables in the map.
    pub fn nvars(&self) -> usize {
        self.vars.len()
    }

    /// Number of (non-zero) terms.
    pub fn nterms(&self) -> usize {
        self.coeffs.len()
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// The constant value, if the polynomial is a constant (zero included).
    pub fn constant_value(&self) -> Option<BigRational> {
        match self.coeffs.len() {
            0 => Some(BigRational::zero()),
            1 if self.exponents(0).iter().all(|&e| e == 0) => Some(self.coeffs[0].clone()),
            _ => None,
        }
    }

    /// True when the polynomial is a constant (zero included).
    pub fn is_constant(&self) -> bool {
        self.constant_value().is_some()
    }

    /// The coefficient of term `i` (terms in the order of the invariant). Panics if `i` is not
    /// below [`Poly::nterms`].
    pub fn coefficient(&self, i: usize) -> &BigRational {
        &self.coeffs[i]
    }

    /// The exponent vector of term `i`, one entry per variable of the map. Panics if `i` is not
    /// below [`Poly::nterms`].
    pub fn exponents(&self, i: usize) -> &[u16] {
        let n = self.vars.len();
        &self.exps[i * n..(i + 1) * n]
    }

    /// The terms in order (decreasing lexicographic), as `(coefficient, exponents)`.
    pub fn terms(&self) -> impl Iterator<Item = (&BigRational, &[u16])> + '_ {
        (0..self.nterms()).map(move |i| (&self.coeffs[i], self.exponents(i)))
    }

    /// The coefficients in term order.
    pub fn coefficients(&self) -> &[BigRational] {
        &self.coeffs
    }

    /// Degree in variable `index` (0 for the zero polynomial). `index` must be below
    /// [`Poly::nvars`].
    pub fn degree(&self, index: usize) -> u32 {
        (0..self.nterms())
            .map(|i| u32::from(self.exponents(i)[index]))
            .max()
            .unwrap_or(0)
    }

    /// Degree in the variable called `name` (0 if the map does not have it).
    pub fn degree_in(&self, name: &str) -> u32 {
        self.vars.index_of(name).map_or(0, |i| self.degree(i))
    }

    /// Degrees in every variable, in map order.
    pub fn degrees(&self) -> Vec<u32> {
        let mut d = vec![0u32; self.nvars()];
        for (_, e) in self.terms() {
            for (dv, &ev) in d.iter_mut().zip(e) {
                *dv = (*dv).max(u32::from(ev));
            }
        }
        d
    }

    /// Total degree (0 for the zero polynomial).
    pub fn total_degree(&self) -> u32 {
        self.terms()
            .map(|(_, e)| e.iter().map(|&x| u32::from(x)).sum())
            .max()
            .unwrap_or(0)
    }

    /// Names of the variables that occur in some term, in map order.
    pub fn used_variables(&self) -> Vec<String> {
        let d = self.degrees();
        self.vars
            .names()
            .iter()
            .zip(d)
            .filter(|(_, d)| *d > 0)
            .map(|(n, _)| n.clone())
            .collect()
    }

    /// Checks the representation invariant (see [`Poly`]); returns a description of the first
    /// violation. Always `Ok` for a polynomial made by this crate.
    pub fn check_invariants(&self) -> std::result::Result<(), String> {
        let n = self.vars.len();
        if self.exps.len() != self.coeffs.len() * n {
            return Err(format!(
                "{} exponents for {} terms of {} variables",
                self.exps.len(),
                self.coeffs.len(),
                n
            ));
        }
        if let Some(i) = self.coeffs.iter().position(Zero::is_zero) {
            return Err(format!("term {i} has a zero coefficient"));
        }
        for i in 1..self.nterms() {
            if self.exponents(i - 1).cmp(self.exponents(i)) != Ordering::Greater {
                return Err(format!("terms {} and {i} are out of order", i - 1));
            }
        }
        Ok(())
    }

    /// Debug-build check of the invariant.
    #[inline]
    pub(crate) fn debug_check(&self) {
        #[cfg(debug_assertions)]
        if let Err(e) = self.check_invariants() {
            panic!("polynomial invariant broken: {e}");
        }
    }

    /// The same polynomial written over `target`; [`Error::UnknownVariable`] when `target` lacks
    /// a variable the polynomial uses (unused ones may be dropped).
    pub fn with_vars(&self, target: &VarMap) -> Result<Poly> {
        if self.vars.same_as(target) {
            return Ok(Poly {
                vars: target.clone(),
                ..self.clone()
            });
        }
        let positions = self.vars.positions_in(target);
        let degrees = self.degrees();
        for (k, pos) in positions.iter().enumerate() {
            if pos.is_none() && degrees[k] > 0 {
                return Err(Error::UnknownVariable(self.vars.names()[k].clone()));
            }
        }
        let m = target.len();
        let terms = self
            .terms()
            .map(|(c, e)| {
                let mut t = vec![0u16; m];
                for (k, pos) in positions.iter().enumerate() {
                    if let Some(p) = pos {
                        t[*p] = e[k];
                    }
                }
                (c.clone(), t)
            })
            .collect();
        Ok(Poly::from_terms(target, terms))
    }

    /// Both polynomials written over one map (the union), borrowing when they already agree.
    pub(crate) fn aligned<'a>(a: &'a Poly, b: &'a Poly) -> (Cow<'a, Poly>, Cow<'a, Poly>) {
        if a.vars.same_as(&b.vars) {
            return (Cow::Borrowed(a), Cow::Borrowed(b));
        }
        let u = a.vars.union(&b.vars);
        let wa = a.with_vars(&u).expect("union holds every variable");
        let wb = b.with_vars(&u).expect("union holds every variable");
        (Cow::Owned(wa), Cow::Owned(wb))
    }
}

impl PartialEq for Poly {
    /// Equality as polynomials: the variable maps may differ (unused variables are ignored).
    fn eq(&self, other: &Poly) -> bool {
        let (a, b) = Poly::aligned(self, other);
        a.coeffs == b.coeffs && a.exps == b.exps
    }
}

impl Eq for Poly {}

/// A rational from an integer.
pub fn rational(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// A rational `n / d` in lowest terms. Panics if `d` is zero.
pub fn ratio(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}
