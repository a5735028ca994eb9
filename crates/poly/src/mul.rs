//! Polynomial multiplication: a monomial shortcut, schoolbook with sorting, a dense buffer and a
//! heap merge (Johnson), chosen by size.

use std::collections::BinaryHeap;
use std::ops::AddAssign;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

use crate::coeff;
use crate::error::{Error, Result};
use crate::pack::Packing;
use crate::poly::{Poly, MAX_EXPONENT};

/// How to multiply two polynomials, for [`Poly::mul_with`]. `Auto` picks by size; the others
/// exist for benchmarks and tests that compare the methods. Every method gives the same product.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MulMethod {
    /// Choose by the number of terms and the density of the product.
    Auto,
    /// Form every product, sort by packed key, combine.
    Schoolbook,
    /// Accumulate into a dense array indexed by the exponents (falls back when too large).
    Dense,
    /// Merge the rows `a_i * b` with a binary heap, producing terms in order.
    Heap,
}

/// Largest dense buffer, in entries, the dense method may allocate.
const MAX_DENSE_ENTRIES: u64 = 1 << 22;
/// Below this many term products, schoolbook is cheapest.
const SCHOOLBOOK_PRODUCTS: usize = 64;

impl Poly {
    /// The product by [`MulMethod::Auto`], or `Err(ExponentOverflow)` when a degree would pass
    /// [`MAX_EXPONENT`] (the `*` operator panics there instead).
    pub fn checked_mul(&self, other: &Poly) -> Result<Poly> {
        self.mul_with(other, MulMethod::Auto)
    }

    /// The product by the given method. The factors may have different variable maps: the
    /// product is over their union.
    ///
    /// Factors with fractions are multiplied as integer polynomials and the product divided by
    /// the denominators once; one-term factors shift the other's exponents; `Dense` falls back
    /// to `Heap` when its buffer would pass 2^22 entries.
    ///
    /// # Errors
    ///
    /// [`Error::ExponentOverflow`] when a degree of the product would pass [`MAX_EXPONENT`].
    ///
    /// ```
    /// use hopf_poly::{Error, MulMethod, Poly};
    /// let a = Poly::parse("(1 + x)^3").unwrap();
    /// let b = Poly::parse("(1 - x)^3").unwrap();
    /// // (1 + x)^3 (1 - x)^3 = (1 - x^2)^3, expanded.
    /// for method in [MulMethod::Auto, MulMethod::Schoolbook, MulMethod::Dense, MulMethod::Heap] {
    ///     assert_eq!(a.mul_with(&b, method).unwrap().to_plain(), "-x^6 + 3*x^4 - 3*x^2 + 1");
    /// }
    /// // The operator is `mul_with(.., Auto)`; maps are merged, fractions kept exact.
    /// let p = Poly::parse("x/2 + 1").unwrap() * Poly::parse("y/3 - 1").unwrap();
    /// assert_eq!(p.to_plain(), "1/6*x*y - 1/2*x + 1/3*y - 1");
    /// // A degree above 65535 is an error here, where the operator would panic.
    /// let high = Poly::parse("x^40000 + 1").unwrap();
    /// assert!(matches!(
    ///     high.checked_mul(&high),
    ///     Err(Error::ExponentOverflow { exponent: 80000, .. })
    /// ));
    /// ```
    pub fn mul_with(&self, other: &Poly, method: MulMethod) -> Result<Poly> {
        let (a, b) = Poly::aligned(self, other);
        let (a, b) = (a.as_ref(), b.as_ref());
        if a.is_zero() || b.is_zero() {
            return Ok(a.zero());
        }
        let bounds = product_degree_bounds(a, b)?;
        if a.nterms() == 1 || b.nterms() == 1 {
            return Ok(mul_by_monomial(a, b));
        }
        if let Some(product) = mul_by_integers(a, b, method)? {
            return Ok(product);
        }
        let Some(packing) = Packing::new(&bounds) else {
            return mul_unpacked(a, b);
        };
        let dense_entries: u64 = bounds
            .iter()
            .try_fold(1u64, |acc, &d| acc.checked_mul(u64::from(d) + 1))
            .unwrap_or(u64::MAX);
        let products = a.nterms() * b.nterms();
        let method = match method {
            MulMethod::Auto if products <= SCHOOLBOOK_PRODUCTS => MulMethod::Schoolbook,
            MulMethod::Auto
                if dense_entries <= 4 * products as u64 && dense_entries <= MAX_DENSE_ENTRIES =>
            {
                MulMethod::Dense
            }
            MulMethod::Auto => MulMethod::Heap,
            MulMethod::Dense if dense_entries > MAX_DENSE_ENTRIES => MulMethod::Heap,
            m => m,
        };
        let out = match method {
            MulMethod::Schoolbook => mul_schoolbook(a, b, &packing)?,
            MulMethod::Dense => mul_dense(a, b, &bounds),
            _ => mul_heap(a, b, &packing),
        };
        out.debug_check();
        Ok(out)
    }
}

/// For factors with fractions: `(A / d_a) (B / d_b)` with `A`, `B` integral, so that the term
/// products and their sums need no gcd; one division per term of the product at the end.
/// `None` when both factors are integral already.
fn mul_by_integers(a: &Poly, b: &Poly, method: MulMethod) -> Result<Option<Poly>> {
    let da = coeff::denominator_lcm(a.coeffs.iter());
    let db = coeff::denominator_lcm(b.coeffs.iter());
    if da.is_one() && db.is_one() {
        return Ok(None);
    }
    // `c d` for a multiple `d` of c's denominator: `numer (d / denom)`, no gcd.
    let integral = |p: &Poly, d: &BigInt| Poly {
        vars: p.vars.clone(),
        coeffs: p
            .coeffs
            .iter()
            .map(|c| BigRational::from_integer(c.numer() * (d / c.denom())))
            .collect(),
        exps: p.exps.clone(),
    };
    let mut product = integral(a, &da).mul_with(&integral(b, &db), method)?;
    let d = BigRational::from_integer(da * db);
    for c in &mut product.coeffs {
        *c = coeff::div(c, &d);
    }
    product.debug_check();
    Ok(Some(product))
}

/// Whether every coefficient is an integer.
fn integral(p: &Poly) -> bool {
    p.coeffs.iter().all(|c| c.denom().is_one())
}

/// Per-variable degree bounds of the product, or the overflow error.
fn product_degree_bounds(a: &Poly, b: &Poly) -> Result<Vec<u32>> {
    let da = a.degrees();
    let db = b.degrees();
    da.iter()
        .zip(&db)
        .enumerate()
        .map(|(v, (x, y))| {
            let d = x + y;
            if d > MAX_EXPONENT {
                Err(Error::ExponentOverflow {
                    variable: a.vars.names()[v].clone(),
                    exponent: u64::from(d),
                })
            } else {
                Ok(d)
            }
        })
        .collect()
}

/// Product when one factor is a single term: the order of the other factor is kept.
fn mul_by_monomial(a: &Poly, b: &Poly) -> Poly {
    let (mono, many) = if a.nterms() == 1 { (a, b) } else { (b, a) };
    let mc = &mono.coeffs[0];
    let me = mono.exponents(0);
    let mut out = many.zero();
    out.coeffs = many.coeffs.iter().map(|c| coeff::mul(c, mc)).collect();
    let n = many.nvars();
    out.exps = if n == 0 {
        Vec::new()
    } else {
        many.exps
            .chunks(n)
            .flat_map(|e| e.iter().zip(me).map(|(x, y)| x + y))
            .collect()
    };
    out
}

/// `Vec::with_capacity(n)`, or [`Error::TooLarge`] when the memory cannot be had.
fn vec_for<T>(n: usize, what: &str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        Error::TooLarge(format!(
            "{what}: the memory for {n} term products could not be allocated"
        ))
    })?;
    Ok(v)
}

/// Product over exponent vectors when packing does not fit in 64 bits.
fn mul_unpacked(a: &Poly, b: &Poly) -> Result<Poly> {
    let mut terms = vec_for(a.nterms() * b.nterms(), "a product")?;
    for (ca, ea) in a.terms() {
        for (cb, eb) in b.terms() {
            let e: Vec<u16> = ea.iter().zip(eb).map(|(x, y)| x + y).collect();
            terms.push((coeff::mul(ca, cb), e));
        }
    }
    Ok(Poly::from_terms(&a.vars, terms))
}

/// Writes `(key, integer coefficient)` pairs, sorted descending by key with like keys adjacent,
/// into a polynomial, combining like terms (summed as integers: one rational per term made).
fn collect_sorted<T: Zero + AddAssign + Into<BigInt>>(
    like: &Poly,
    packing: &Packing,
    pairs: impl Iterator<Item = (u64, T)>,
) -> Poly {
    let n = like.nvars();
    let mut out = like.zero();
    let mut e = vec![0u16; n];
    let mut current: Option<(u64, T)> = None;
    let mut push = |out: &mut Poly, (k, c): (u64, T)| {
        if !c.is_zero() {
            packing.unpack(k, &mut e);
            out.coeffs.push(BigRational::from_integer(c.into()));
            out.exps.extend_from_slice(&e);
        }
    };
    for (k, c) in pairs {
        match &mut current {
            Some((last, sum)) if *last == k => *sum += c,
            _ => {
                if let Some(done) = current.replace((k, c)) {
                    push(&mut out, done);
                }
            }
        }
    }
    if let Some(done) = current {
        push(&mut out, done);
    }
    out
}

fn packed_keys(p: &Poly, packing: &Packing) -> Vec<u64> {
    (0..p.nterms())
        .map(|i| packing.pack(p.exponents(i)))
        .collect()
}

/// Every term product, sorted by packed key and combined. Both factors are integral (the
/// caller cleared denominators): the coefficients are multiplied and summed as integers.
fn mul_schoolbook(a: &Poly, b: &Poly, packing: &Packing) -> Result<Poly> {
    debug_assert!(integral(a) && integral(b));
    let ka = packed_keys(a, packing);
    let kb = packed_keys(b, packing);
    let mut pairs = vec_for(ka.len() * kb.len(), "a product")?;
    for (i, &x) in ka.iter().enumerate() {
        for (j, &y) in kb.iter().enumerate() {
            pairs.push((x + y, a.coeffs[i].numer() * b.coeffs[j].numer()));
        }
    }
    pairs.sort_unstable_by_key(|p| std::cmp::Reverse(p.0));
    Ok(collect_sorted(a, packing, pairs.into_iter()))
}

/// Products accumulated in a dense buffer indexed by the exponents. Both factors are integral.
fn mul_dense(a: &Poly, b: &Poly, bounds: &[u32]) -> Poly {
    debug_assert!(integral(a) && integral(b));
    let n = a.nvars();
    // Mixed radix with variable 0 most significant: index order is term order.
    let radix: Vec<usize> = bounds.iter().map(|&d| d as usize + 1).collect();
    let index = |e: &[u16]| {
        e.iter()
            .zip(&radix)
            .fold(0usize, |acc, (&x, &r)| acc * r + x as usize)
    };
    let size: usize = radix.iter().product();
    let ia: Vec<usize> = (0..a.nterms()).map(|i| index(a.exponents(i))).collect();
    let ib: Vec<usize> = (0..b.nterms()).map(|j| index(b.exponents(j))).collect();
    let mut out = a.zero();
    let mut e = vec![0u16; n];
    let mut emit = |k: usize, c: BigInt| {
        let mut rest = k;
        for v in (0..n).rev() {
            e[v] = (rest % radix[v]) as u16;
            rest /= radix[v];
        }
        out.coeffs.push(BigRational::from_integer(c));
        out.exps.extend_from_slice(&e);
    };
    // Machine words where every sum fits, else big integers (a zero takes no heap memory: the
    // buffer costs no allocation per entry either way).
    match word_coefficients(a, b) {
        Some((wa, wb)) => {
            let buf = dense_sums(size, &ia, &ib, |i, j| wa[i] * wb[j]);
            for (k, c) in buf.into_iter().enumerate().rev().filter(|(_, c)| *c != 0) {
                emit(k, BigInt::from(c));
            }
        }
        None => {
            let buf = dense_sums(size, &ia, &ib, |i, j| {
                a.coeffs[i].numer() * b.coeffs[j].numer()
            });
            for (k, c) in buf
                .into_iter()
                .enumerate()
                .rev()
                .filter(|(_, c)| !c.is_zero())
            {
                emit(k, c);
            }
        }
    }
    out
}

/// `buf[x + y] += product(i, j)` for every pair of term indices, into a buffer of `size`.
fn dense_sums<T: Clone + Zero + AddAssign>(
    size: usize,
    ia: &[usize],
    ib: &[usize],
    product: impl Fn(usize, usize) -> T,
) -> Vec<T> {
    let mut buf = vec![T::zero(); size];
    for (i, &x) in ia.iter().enumerate() {
        for (j, &y) in ib.iter().enumerate() {
            buf[x + y] += product(i, j);
        }
    }
    buf
}

/// The coefficients of two integral factors as `i128`, when every sum of products of their
/// product fits: each output coefficient sums at most `min(terms)` products, so
/// `bits(a) + bits(b) + bits(min(terms)) <= 126` suffices.
fn word_coefficients(a: &Poly, b: &Poly) -> Option<(Vec<i128>, Vec<i128>)> {
    let bits = |p: &Poly| p.coeffs.iter().map(|c| c.numer().bits()).max().unwrap_or(0);
    let count = a.nterms().min(b.nterms()) as u64;
    if bits(a) + bits(b) + u64::from(64 - count.leading_zeros()) > 126 {
        return None;
    }
    let words =
        |p: &Poly| -> Option<Vec<i128>> { p.coeffs.iter().map(|c| c.numer().to_i128()).collect() };
    Some((words(a)?, words(b)?))
}

/// The rows `a_i * b` merged by a binary heap, in term order. Both factors are integral.
fn mul_heap(a: &Poly, b: &Poly, packing: &Packing) -> Poly {
    debug_assert!(integral(a) && integral(b));
    let ka = packed_keys(a, packing);
    let kb = packed_keys(b, packing);
    // Max-heap of (key, row i, column j): the next product of row i is a_i * b_j.
    let mut heap: BinaryHeap<(u64, u32, u32)> = ka
        .iter()
        .enumerate()
        .map(|(i, &x)| (x + kb[0], i as u32, 0u32))
        .collect();
    let mut next = move || {
        let (key, i, j) = heap.pop()?;
        if (j as usize) + 1 < kb.len() {
            heap.push((ka[i as usize] + kb[j as usize + 1], i, j + 1));
        }
        Some((key, i as usize, j as usize))
    };
    match word_coefficients(a, b) {
        Some((wa, wb)) => {
            let pairs = std::iter::from_fn(|| next().map(|(k, i, j)| (k, wa[i] * wb[j])));
            collect_sorted(a, packing, pairs)
        }
        None => {
            let pairs = std::iter::from_fn(|| {
                next().map(|(k, i, j)| (k, a.coeffs[i].numer() * b.coeffs[j].numer()))
            });
            collect_sorted(a, packing, pairs)
        }
    }
}
