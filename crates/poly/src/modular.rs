//! Arithmetic modulo word-sized primes, the Chinese remainder theorem, and dense multivariate
//! interpolation modulo a prime: the pieces of multi-modular evaluation-interpolation algorithms.

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::error::{Error, Result};

/// A prime modulus below 2^63, with Montgomery constants for fast multiplication.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Prime {
    p: u64,
    /// `-p^-1 mod 2^64`.
    p_neg_inv: u64,
    /// `2^128 mod p`, to leave Montgomery form after a product.
    r2: u64,
}

impl Prime {
    /// The prime `p` (odd and below 2^63, checked in debug builds; not checked for primality:
    /// the arithmetic is only meaningful for a prime).
    pub fn new(p: u64) -> Prime {
        debug_assert!(!p.is_multiple_of(2) && p < 1 << 63);
        // Newton iteration for p^-1 mod 2^64.
        let mut inv: u64 = 1;
        for _ in 0..6 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(inv)));
        }
        let r = (u128::MAX % u128::from(p) + 1) % u128::from(p); // 2^128 mod p
        Prime {
            p,
            p_neg_inv: inv.wrapping_neg(),
            r2: r as u64,
        }
    }

    /// The modulus.
    pub fn value(self) -> u64 {
        self.p
    }

    /// Montgomery reduction: `t 2^-64 mod p` for `t < p 2^64`.
    #[inline(always)]
    fn redc(self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.p_neg_inv);
        let u = ((t + u128::from(m) * u128::from(self.p)) >> 64) as u64;
        if u >= self.p {
            u - self.p
        } else {
            u
        }
    }

    /// `a + b mod p` for reduced operands.
    #[inline]
    pub fn add(self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }

    /// `a - b mod p` for reduced operands.
    #[inline]
    pub fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }

    /// `a * b mod p` for reduced operands (two Montgomery reductions, no division).
    #[inline(always)]
    pub fn mul(self, a: u64, b: u64) -> u64 {
        let t = self.redc(u128::from(a) * u128::from(b));
        self.redc(u128::from(t) * u128::from(self.r2))
    }

    /// `a` in Montgomery form (`a 2^64 mod p`), for chains of `mul_montgomery`.
    #[inline(always)]
    pub fn to_montgomery(self, a: u64) -> u64 {
        self.redc(u128::from(a) * u128::from(self.r2))
    }

    /// Back from Montgomery form.
    #[inline(always)]
    pub fn from_montgomery(self, a: u64) -> u64 {
        self.redc(u128::from(a))
    }

    /// The product of two numbers in Montgomery form, in Montgomery form (one reduction).
    #[inline(always)]
    pub fn mul_montgomery(self, a: u64, b: u64) -> u64 {
        self.redc(u128::from(a) * u128::from(b))
    }

    /// `a b - c d` in Montgomery form from operands in Montgomery form, with one reduction
    /// (`p < 2^62`, so the sum stays below `p 2^64`).
    #[inline(always)]
    pub fn mul_sub_montgomery(self, a: u64, b: u64, c: u64, d: u64) -> u64 {
        debug_assert!(self.p < 1 << 62);
        self.redc(u128::from(a) * u128::from(b) + u128::from(self.p - c) * u128::from(d))
    }

    /// `sum_k a_k b_k 2^-64 mod p` (the Montgomery dot product: in Montgomery form when both
    /// sides are, plain when one side is), with one reduction per four products.
    /// Needs `p < 2^62`, as every prime from [`primes`] is.
    #[inline]
    pub fn dot_montgomery(self, a: &[u64], b: &[u64]) -> u64 {
        debug_assert!(self.p < 1 << 62);
        a.chunks(LAZY_PRODUCTS)
            .zip(b.chunks(LAZY_PRODUCTS))
            .fold(0u64, |acc, (x, y)| {
                let t: u128 = x
                    .iter()
                    .zip(y)
                    .map(|(&u, &v)| u128::from(u) * u128::from(v))
                    .sum();
                self.add(acc, self.redc(t))
            })
    }

    /// `a^e mod p`.
    pub fn pow(self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1 % self.p;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }

    /// `a^-1 mod p` (`None` for `a = 0`), as `a^(p-2)` in Montgomery form (no division).
    pub fn inverse(self, a: u64) -> Option<u64> {
        let a = a % self.p;
        if a == 0 {
            return None;
        }
        let mut base = self.to_montgomery(a);
        let mut result = self.to_montgomery(1);
        let mut e = self.p - 2;
        while e > 0 {
            if e & 1 == 1 {
                result = self.mul_montgomery(result, base);
            }
            base = self.mul_montgomery(base, base);
            e >>= 1;
        }
        Some(self.from_montgomery(result))
    }

    /// A big integer reduced modulo p.
    pub fn reduce(self, n: &BigInt) -> u64 {
        let r = (n.magnitude() % self.p)
            .to_u64()
            .expect("reduced below the modulus");
        if n.is_negative() && r != 0 {
            self.p - r
        } else {
            r
        }
    }

    /// `n / d mod p` for a rational with `d` not divisible by p.
    pub fn reduce_ratio(self, n: &BigInt, d: &BigInt) -> Option<u64> {
        Some(self.mul(self.reduce(n), self.inverse(self.reduce(d))?))
    }
}

/// Deterministic Miller-Rabin for 64-bit integers.
fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for p in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        if n.is_multiple_of(p) {
            return n == p;
        }
    }
    let (mut d, mut s) = (n - 1, 0);
    while d.is_multiple_of(2) {
        d /= 2;
        s += 1;
    }
    let field = Prime::new(n);
    'witness: for a in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        let mut x = field.pow(a, d);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = field.mul(x, x);
            if x == n - 1 {
                continue 'witness;
            }
        }
        return false;
    }
    true
}

/// The primes below 2^62, in decreasing order.
pub fn primes() -> impl Iterator<Item = Prime> {
    let mut candidate = (1u64 << 62) - 1;
    std::iter::from_fn(move || {
        while candidate > 3 {
            let c = candidate;
            candidate -= 2;
            if is_prime(c) {
                return Some(Prime::new(c));
            }
        }
        None
    })
}

/// The primes of a multi-modular computation, with what Garner's algorithm needs:
/// `(p_0 .. p_(k-1))^-1 mod p_k` and `p_j mod p_k`.
#[derive(Clone, Debug, Default)]
pub struct CrtBasis {
    primes: Vec<Prime>,
    /// `inverse_of_product[k] = (p_0 .. p_(k-1))^-1 mod p_k`.
    inverse_of_product: Vec<u64>,
    /// `radix[k][j] = p_j mod p_k` for `j < k`.
    radix: Vec<Vec<u64>>,
}

impl CrtBasis {
    /// Adds the next prime. Panics if it equals one of the others.
    pub fn push(&mut self, p: Prime) {
        let radix: Vec<u64> = self.primes.iter().map(|q| q.value() % p.value()).collect();
        let product = radix.iter().fold(1 % p.value(), |acc, &q| p.mul(acc, q));
        self.inverse_of_product
            .push(p.inverse(product).expect("distinct primes"));
        self.radix.push(radix);
        self.primes.push(p);
    }

    /// Number of primes.
    pub fn len(&self) -> usize {
        self.primes.len()
    }

    /// True before the first prime.
    pub fn is_empty(&self) -> bool {
        self.primes.is_empty()
    }
}

/// How close to 0 or `p - 1` the newest mixed-radix digit must be for [`Crt::settled`]: a value
/// takes no prime beyond the ones that determine it, unless it comes within 24 bits of their
/// product.
pub const SETTLED_TOP_DIGIT: u64 = 1 << 24;

/// One integer in mixed radix over a `CrtBasis`: `x = d_0 + d_1 p_0 + d_2 p_0 p_1 + ...`, built
/// from its residues one prime at a time (Garner), with no big integers until `value`.
#[derive(Clone, Debug, Default)]
pub struct Crt {
    digits: Vec<u64>,
}

impl Crt {
    /// Adds the residue `r` (reduced) modulo the next prime of the basis. Panics if the basis
    /// does not hold that prime yet.
    pub fn push(&mut self, r: u64, basis: &CrtBasis) {
        let k = self.digits.len();
        let p = basis.primes[k];
        // The mixed-radix number so far, modulo p (Horner from the top digit).
        let radix = &basis.radix[k];
        let mut acc = 0u64;
        for j in (0..k).rev() {
            acc = p.add(p.mul(acc, radix[j]), self.digits[j] % p.value());
        }
        self.digits
            .push(p.mul(p.sub(r, acc), basis.inverse_of_product[k]));
    }

    /// True when the newest digit says the symmetric value is complete: within
    /// [`SETTLED_TOP_DIGIT`] of 0 (a non-negative value) or of `p - 1` (a negative one). Were the
    /// value not yet determined by these primes, that digit would be a pseudo-random residue, so
    /// a wrong answer has probability about `2^-37` per coefficient; callers verify their result
    /// independently (as the modular Hurwitz minors do at a random point).
    pub fn settled(&self, basis: &CrtBasis) -> bool {
        match self.digits.last() {
            None => false,
            Some(&top) => {
                let p = basis.primes[self.digits.len() - 1].value();
                top < SETTLED_TOP_DIGIT || top > p - 1 - SETTLED_TOP_DIGIT
            }
        }
    }

    /// True when every residue so far is zero (the value is zero if it is settled).
    pub fn is_zero(&self) -> bool {
        self.digits.iter().all(|&d| d == 0)
    }

    /// The value of least absolute value with these residues.
    pub fn value(&self, basis: &CrtBasis) -> BigInt {
        let mut value = BigInt::zero();
        let mut modulus = BigInt::one();
        for (d, p) in self.digits.iter().zip(&basis.primes) {
            value += &modulus * BigInt::from(*d);
            modulus *= BigInt::from(p.value());
        }
        let half: BigInt = &modulus >> 1u32;
        if value > half {
            value - modulus
        } else {
            value
        }
    }
}

/// The exponents one axis of a grid interpolation solves for: `low, low + stride, ..,
/// low + stride (count - 1)`, from the values at the `count` nodes `x0, x0 + 1, ..` of that axis.
/// A polynomial whose exponents in a variable all lie in such a progression is interpolated from
/// `count` nodes on that axis instead of `degree + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AxisExponents {
    /// The smallest exponent.
    pub low: usize,
    /// The step between exponents (at least 1).
    pub stride: usize,
    /// How many exponents (and nodes).
    pub count: usize,
}

impl AxisExponents {
    /// Every exponent `0..=degree`.
    pub fn dense(degree: usize) -> AxisExponents {
        AxisExponents {
            low: 0,
            stride: 1,
            count: degree + 1,
        }
    }

    /// The shortest progression holding every position of a non-zero entry of `coefficients`
    /// (index = exponent); one exponent, 0, for all-zero coefficients.
    ///
    /// ```
    /// use hopf_poly::modular::AxisExponents;
    /// let a = AxisExponents::covering(&[0, 0, 5, 0, 0, 0, 7, 0, 1]);
    /// assert_eq!((a.low, a.stride, a.count), (2, 2, 4));
    /// assert_eq!(a.exponent(3), 8);
    /// ```
    pub fn covering(coefficients: &[u64]) -> AxisExponents {
        let mut nonzero = coefficients
            .iter()
            .enumerate()
            .filter(|(_, &c)| c != 0)
            .map(|(e, _)| e);
        let Some(low) = nonzero.next() else {
            return AxisExponents::dense(0);
        };
        let (high, stride) = nonzero.fold((low, 0), |(_, g), e| (e, gcd(g, e - low)));
        let stride = stride.max(1);
        AxisExponents {
            low,
            stride,
            count: (high - low) / stride + 1,
        }
    }

    /// The `i`-th exponent, `low + stride i`.
    pub fn exponent(&self, i: usize) -> usize {
        self.low + self.stride * i
    }
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Grid interpolation modulo one prime on a lower set of grid indices (a box, or any set that
/// holds every index below each of its members), keeping the tables of each axis shape it has
/// met, so that many grids modulo the same prime share them.
///
/// The nodes are `x_v = x0, x0 + 1, ..` in each variable (`x0` is `first_node`), `count` of them
/// on an axis. The values are in row-major order over the box of the axes' counts (variable 0
/// slowest), given at the indices of the lower set (entries outside it are ignored and left
/// alone). On return entry `(i_0, .., i_k)` of the set is the coefficient of
/// `x_0^e_0 .. x_k^e_k`, `e_v` the `i_v`-th exponent of axis `v` ([`AxisExponents`]), in the
/// unique polynomial with exponents in the set through the values.
///
/// Newton's scheme, which lower sets admit (the Newton basis polynomial of index `a` vanishes at
/// every node of an index not above `a`): divided differences along each axis in turn, then the
/// Newton form to monomials along each axis; each line of an axis is cut at the set's boundary.
/// `p` must be below 2^62 (as every prime from [`primes`] is).
pub struct GridInterpolator {
    p: Prime,
    first_node: u64,
    tables: Vec<(AxisExponents, AxisTables)>,
    line: Vec<u64>,
    scratch: Vec<u64>,
}

impl GridInterpolator {
    /// An interpolator modulo `p` on the nodes `first_node, first_node + 1, ..` of every axis.
    pub fn new(p: Prime, first_node: u64) -> GridInterpolator {
        debug_assert!(p.value() < 1 << 62);
        GridInterpolator {
            p,
            first_node,
            tables: Vec::new(),
            line: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// Interpolates `values` on the whole box of `axes` in place; `Err(NodesCoincide)` when two
    /// nodes' `stride`-th powers agree modulo the prime (never for strides 1 and 2, where the
    /// nodes are distinct and below p / 2).
    pub fn interpolate(&mut self, values: &mut [u64], axes: &[AxisExponents]) -> Result<()> {
        self.interpolate_on(values, axes, |_| true)
    }

    /// Interpolates the values at the indices of the lower set `contains` (a test of a
    /// multi-index of the box) in place; otherwise as [`GridInterpolator::interpolate`].
    pub fn interpolate_on(
        &mut self,
        values: &mut [u64],
        axes: &[AxisExponents],
        contains: impl Fn(&[usize]) -> bool,
    ) -> Result<()> {
        let dims: Vec<usize> = axes.iter().map(|a| a.count).collect();
        debug_assert_eq!(values.len(), dims.iter().product::<usize>());
        let tables: Vec<usize> = axes
            .iter()
            .map(|axis| self.tables_of(*axis))
            .collect::<Result<_>>()?;
        let p = self.p;
        for pass in [Pass::DividedDifferences, Pass::ToMonomials] {
            for (v, &t) in tables.iter().enumerate() {
                let table = &self.tables[t].1;
                for_each_line(&dims, v, &contains, |offsets| {
                    self.line.clear();
                    self.line.extend(offsets.clone().map(|o| values[o]));
                    match pass {
                        Pass::DividedDifferences => table.divided_differences(&mut self.line, p),
                        Pass::ToMonomials => {
                            table.to_monomials(&mut self.line, &mut self.scratch, p)
                        }
                    }
                    for (o, &c) in offsets.zip(&self.line) {
                        values[o] = c;
                    }
                });
            }
        }
        Ok(())
    }

    /// The index in `self.tables` of the tables of `axis`, made on first use.
    fn tables_of(&mut self, axis: AxisExponents) -> Result<usize> {
        if let Some(i) = self.tables.iter().position(|(a, _)| *a == axis) {
            return Ok(i);
        }
        let t = AxisTables::new(axis, self.first_node, self.p).ok_or(Error::NodesCoincide {
            stride: axis.stride,
        })?;
        self.tables.push((axis, t));
        Ok(self.tables.len() - 1)
    }
}

/// The two sweeps of Newton's scheme.
#[derive(Clone, Copy)]
enum Pass {
    DividedDifferences,
    ToMonomials,
}

/// Calls `f` with the flat offsets of every line along axis `v` of the box `dims`, each cut
/// where it leaves the lower set `contains` (lines that start outside it are skipped).
fn for_each_line(
    dims: &[usize],
    v: usize,
    contains: &impl Fn(&[usize]) -> bool,
    mut f: impl FnMut(std::iter::StepBy<std::ops::Range<usize>>),
) {
    let inner: usize = dims[v + 1..].iter().product();
    let outer: usize = dims[..v].iter().product();
    let mut index = vec![0usize; dims.len()];
    for o in 0..outer {
        for i in 0..inner {
            let base = o * dims[v] * inner + i;
            let mut rest = base;
            for (u, d) in dims.iter().enumerate().rev() {
                index[u] = rest % d;
                rest /= d;
            }
            let mut len = 0;
            while len < dims[v] && {
                index[v] = len;
                contains(&index)
            } {
                len += 1;
            }
            if len > 0 {
                f((base..base + len * inner).step_by(inner));
            }
        }
    }
}

/// One axis's nodes `y_j = x_j^stride` (`x_j = x0 + j`), in Montgomery form, the inverses of
/// their differences and of `x_j^low`.
struct AxisTables {
    nodes: Vec<u64>,
    /// `1 / (y_i - y_(i-j))` at `i (i - 1) / 2 + j - 1` for `1 <= j <= i`, Montgomery form.
    inverse_differences: Vec<u64>,
    /// `x_j^-low`, Montgomery form; empty for `low = 0`.
    inverse_low_powers: Vec<u64>,
}

impl AxisTables {
    /// `None` when two `y_j` coincide.
    fn new(axis: AxisExponents, first_node: u64, p: Prime) -> Option<AxisTables> {
        let n = axis.count;
        let x: Vec<u64> = (0..n as u64)
            .map(|j| (first_node + j) % p.value())
            .collect();
        let y: Vec<u64> = x.iter().map(|&x| p.pow(x, axis.stride as u64)).collect();
        let differences: Vec<u64> = (1..n)
            .flat_map(|i| (1..=i).map(move |j| (i, j)))
            .map(|(i, j)| p.sub(y[i], y[i - j]))
            .collect();
        let low_powers: Vec<u64> = if axis.low == 0 {
            Vec::new()
        } else {
            x.iter().map(|&x| p.pow(x, axis.low as u64)).collect()
        };
        let montgomery = |v: Vec<u64>| v.into_iter().map(|c| p.to_montgomery(c)).collect();
        Some(AxisTables {
            nodes: montgomery(y),
            inverse_differences: montgomery(batch_inverses(&differences, p)?),
            inverse_low_powers: montgomery(batch_inverses(&low_powers, p)?),
        })
    }

    /// Values at the first `f.len()` nodes in, divided differences out (`f` divided by `x^low`
    /// first).
    fn divided_differences(&self, f: &mut [u64], p: Prime) {
        for (value, &w) in f.iter_mut().zip(&self.inverse_low_powers) {
            *value = p.mul_montgomery(*value, w);
        }
        for j in 1..f.len() {
            for i in (j..f.len()).rev() {
                let w = self.inverse_differences[i * (i - 1) / 2 + j - 1];
                f[i] = p.mul_montgomery(p.sub(f[i], f[i - 1]), w);
            }
        }
    }

    /// Newton coefficients on the first `f.len()` nodes in, monomial coefficients out:
    /// `c(y) = f_0 + (y - y_0)(f_1 + (y - y_1)(f_2 + ..))` by Horner's rule. `c` is scratch.
    fn to_monomials(&self, f: &mut [u64], c: &mut Vec<u64>, p: Prime) {
        let n = f.len();
        c.clear();
        c.resize(n, 0);
        for k in (0..n).rev() {
            // c <- c (y - y_k) + f_k; the degree of c is n - 1 - k before the step.
            let node = self.nodes[k];
            for i in (1..n - k).rev() {
                c[i] = p.sub(c[i - 1], p.mul_montgomery(c[i], node));
            }
            c[0] = p.add(p.sub(0, p.mul_montgomery(c[0], node)), f[k]);
        }
        f.copy_from_slice(c);
    }
}

/// Products of two reduced residues that can be summed before one Montgomery reduction: four
/// products below `p^2` stay below `p 2^64` when `p < 2^62`.
const LAZY_PRODUCTS: usize = 4;

/// Every `a_k^-1 mod p` with one inversion (Montgomery's trick); `None` if some `a_k` is 0.
fn batch_inverses(a: &[u64], p: Prime) -> Option<Vec<u64>> {
    let mut prefixes = Vec::with_capacity(a.len());
    let mut running = 1u64;
    for &x in a {
        prefixes.push(running);
        running = p.mul(running, x);
    }
    let mut inverse = p.inverse(running)?;
    let mut out = vec![0u64; a.len()];
    for k in (0..a.len()).rev() {
        out[k] = p.mul(inverse, prefixes[k]);
        inverse = p.mul(inverse, a[k]);
    }
    Some(out)
}
