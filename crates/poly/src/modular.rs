//! Arithmetic modulo word-sized primes, the Chinese remainder theorem, and dense multivariate
//! interpolation modulo a prime: the pieces of multi-modular evaluation-interpolation algorithms.

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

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
        // Horner over the words from the top: r 2^64 is one Montgomery product by 2^128 mod p.
        let r = n.magnitude().iter_u64_digits().rev().fold(0u64, |r, word| {
            self.add(self.mul_montgomery(r, self.r2), word % self.p)
        });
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
/// `(p_0 .. p_(k-1))^-1 mod p_k` and `p_j mod p_k`, and half of each product of the first
/// primes (for the symmetric value).
#[derive(Clone, Debug, Default)]
pub struct CrtBasis {
    primes: Vec<Prime>,
    /// `inverse_of_product[k] = (p_0 .. p_(k-1))^-1 mod p_k`, Montgomery form.
    inverse_of_product: Vec<u64>,
    /// `radix[k][j] = p_j mod p_k` for `j < k`, Montgomery form.
    radix: Vec<Vec<u64>>,
    /// `half_product[k] = (p_0 .. p_k) / 2`, rounded down.
    half_product: Vec<BigInt>,
}

impl CrtBasis {
    /// Adds the next prime. Panics if it equals one of the others.
    pub fn push(&mut self, p: Prime) {
        let radix: Vec<u64> = self.primes.iter().map(|q| q.value() % p.value()).collect();
        let product = radix.iter().fold(1 % p.value(), |acc, &q| p.mul(acc, q));
        let inverse = p.inverse(product).expect("distinct primes");
        self.inverse_of_product.push(p.to_montgomery(inverse));
        self.radix
            .push(radix.into_iter().map(|q| p.to_montgomery(q)).collect());
        self.primes.push(p);
        let product = self
            .primes
            .iter()
            .fold(BigInt::one(), |acc, q| acc * q.value());
        self.half_product.push(product >> 1u32);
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
        // The mixed-radix number so far, modulo p (Horner from the top digit; the radix is in
        // Montgomery form, so each step takes one reduction).
        let radix = &basis.radix[k];
        let mut acc = 0u64;
        for (&digit, &q) in self.digits.iter().zip(radix).rev() {
            acc = p.add(p.mul_montgomery(acc, q), reduce_digit(digit, p));
        }
        self.digits
            .push(p.mul_montgomery(p.sub(r, acc), basis.inverse_of_product[k]));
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
        let Some(top) = self.digits.len().checked_sub(1) else {
            return BigInt::zero();
        };
        // Horner from the top digit, in place.
        let mut value = BigInt::from(self.digits[top]);
        for (d, p) in self.digits[..top].iter().zip(&basis.primes).rev() {
            value *= p.value();
            value += *d;
        }
        let half = &basis.half_product[top];
        if value > *half {
            // The product is odd: modulus = 2 half + 1.
            value - half - half - 1u32
        } else {
            value
        }
    }
}

/// A digit below an earlier (larger) prime of the basis, reduced modulo `p`: the primes lie
/// between 2^61 and 2^62, so one subtraction is enough (a remainder otherwise).
#[inline(always)]
fn reduce_digit(d: u64, p: Prime) -> u64 {
    let q = p.value();
    if d < q {
        d
    } else if d - q < q {
        d - q
    } else {
        d % q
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
        self.interpolate_set(values, axes, &LowerSet::new(&dims, contains))
    }

    /// Interpolates the values at the indices of `set` (a lower set of the box of `axes`, its
    /// lines found once for many primes) in place; otherwise as
    /// [`GridInterpolator::interpolate`].
    ///
    /// ```
    /// use hopf_poly::modular::{primes, AxisExponents, GridInterpolator, LowerSet};
    /// // 1 + 2x + 3y on the triangle i + j <= 1 of the 2 x 2 box, nodes 5, 6 on both axes:
    /// // the values at (5, 5), (5, 6), (6, 5); the fourth entry is outside the set.
    /// let p = primes().next().unwrap();
    /// let set = LowerSet::new(&[2, 2], |i| i[0] + i[1] <= 1);
    /// let mut values = [26, 29, 28, 0];
    /// let axes = [AxisExponents::dense(1), AxisExponents::dense(1)];
    /// GridInterpolator::new(p, 5).interpolate_set(&mut values, &axes, &set).unwrap();
    /// assert_eq!(values[..3], [1, 3, 2]);
    /// ```
    pub fn interpolate_set(
        &mut self,
        values: &mut [u64],
        axes: &[AxisExponents],
        set: &LowerSet,
    ) -> Result<()> {
        debug_assert_eq!(
            values.len(),
            axes.iter().map(|a| a.count).product::<usize>()
        );
        debug_assert_eq!(set.lines.len(), axes.len());
        let tables: Vec<usize> = axes
            .iter()
            .map(|axis| self.tables_of(*axis))
            .collect::<Result<_>>()?;
        let p = self.p;
        for pass in [Pass::DividedDifferences, Pass::ToMonomials] {
            for (v, &t) in tables.iter().enumerate() {
                let table = &self.tables[t].1;
                let stride = set.strides[v];
                for &(base, len) in &set.lines[v] {
                    let offsets = (base..base + len * stride).step_by(stride);
                    self.line.clear();
                    self.line.extend(offsets.clone().map(|o| values[o]));
                    self.scratch.clear();
                    self.scratch.resize(len, 0);
                    match pass {
                        Pass::DividedDifferences => {
                            table.divided_differences(&self.line, &mut self.scratch, p)
                        }
                        Pass::ToMonomials => table.to_monomials(&self.line, &mut self.scratch, p),
                    }
                    for (o, &c) in offsets.zip(&self.scratch) {
                        values[o] = c;
                    }
                }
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

/// The lines of a lower set of grid indices along each axis of its box, each cut where it leaves
/// the set: found once, they serve the interpolations modulo every prime.
#[derive(Clone, Debug)]
pub struct LowerSet {
    /// `strides[v]`: the flat distance between neighbours along axis `v` (row-major box).
    strides: Vec<usize>,
    /// `lines[v]`: `(first flat offset, length)` of every line along axis `v` that starts in
    /// the set.
    lines: Vec<Vec<(usize, usize)>>,
}

impl LowerSet {
    /// The lower set `contains` (a test of a multi-index) of the box `dims` (row-major,
    /// variable 0 slowest).
    ///
    /// ```
    /// use hopf_poly::modular::LowerSet;
    /// // The triangle i + j <= 2 in the 3 x 3 box: 6 indices, 3 lines along each axis.
    /// let set = LowerSet::new(&[3, 3], |i| i[0] + i[1] <= 2);
    /// assert_eq!(set.len(), 6);
    /// ```
    pub fn new(dims: &[usize], contains: impl Fn(&[usize]) -> bool) -> LowerSet {
        let strides: Vec<usize> = (0..dims.len())
            .map(|v| dims[v + 1..].iter().product())
            .collect();
        let lines = (0..dims.len())
            .map(|v| lines_along(dims, v, &contains))
            .collect();
        LowerSet { strides, lines }
    }

    /// The number of indices in the set.
    pub fn len(&self) -> usize {
        self.lines
            .first()
            .map_or(0, |lines| lines.iter().map(|&(_, len)| len).sum())
    }

    /// True when the set holds no index.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// `(first flat offset, length)` of every line along axis `v` of the box `dims` that starts in
/// the lower set `contains`, cut where it leaves it.
fn lines_along(
    dims: &[usize],
    v: usize,
    contains: &impl Fn(&[usize]) -> bool,
) -> Vec<(usize, usize)> {
    let inner: usize = dims[v + 1..].iter().product();
    let outer: usize = dims[..v].iter().product();
    let mut index = vec![0usize; dims.len()];
    let mut lines = Vec::new();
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
                lines.push((base, len));
            }
        }
    }
    lines
}

/// One axis's two triangular matrices, in Montgomery form, for the nodes `y_j = x_j^stride`
/// (`x_j = x0 + j`) and the values divided by `x_j^low`: the leading block of each serves a
/// line cut to that length.
struct AxisTables {
    count: usize,
    /// Row `i` (entries `0..=i`, at `i (i + 1) / 2`): `f[y_0 .. y_i] = sum_j D[i][j] f_j`,
    /// `D[i][j] = x_j^-low / prod_(k <= i, k != j) (y_j - y_k)`.
    divided: Vec<u64>,
    /// Row `k` (entries `j = k..count`, at `k count - k (k - 1) / 2`): `T[k][j]`, the
    /// coefficient of `y^k` in the Newton basis polynomial `prod_(i < j) (y - y_i)`.
    monomial: Vec<u64>,
}

impl AxisTables {
    /// `None` when two `y_j` coincide.
    fn new(axis: AxisExponents, first_node: u64, p: Prime) -> Option<AxisTables> {
        let n = axis.count;
        let x: Vec<u64> = (0..n as u64)
            .map(|j| (first_node + j) % p.value())
            .collect();
        let y: Vec<u64> = x.iter().map(|&x| p.pow(x, axis.stride as u64)).collect();
        // 1 / (y_i - y_j) for j < i, at i (i - 1) / 2 + j.
        let differences: Vec<u64> = (1..n)
            .flat_map(|i| (0..i).map(move |j| (i, j)))
            .map(|(i, j)| p.sub(y[i], y[j]))
            .collect();
        let inverse_differences = batch_inverses(&differences, p)?;
        let inverse_low: Vec<u64> = if axis.low == 0 {
            vec![1; n]
        } else {
            let low_powers: Vec<u64> = x.iter().map(|&x| p.pow(x, axis.low as u64)).collect();
            batch_inverses(&low_powers, p)?
        };
        let inverse = |i: usize, j: usize| inverse_differences[i * (i - 1) / 2 + j];
        let mut divided = Vec::with_capacity(n * (n + 1) / 2);
        for i in 0..n {
            let start = divided.len();
            if i == 0 {
                divided.push(inverse_low[0]);
                continue;
            }
            let previous = start - i;
            for j in 0..i {
                // D[i][j] = D[i-1][j] / (y_j - y_i) = -D[i-1][j] / (y_i - y_j).
                let d = p.mul(divided[previous + j], inverse(i, j));
                divided.push(p.sub(0, d));
            }
            let diagonal = (0..i).fold(inverse_low[i], |acc, k| p.mul(acc, inverse(i, k)));
            divided.push(diagonal);
        }
        // Columns of T: n_0 = 1, n_(j+1) = n_j (y - y_j).
        let mut column = vec![0u64; n];
        let mut columns = Vec::with_capacity(n);
        if n > 0 {
            column[0] = 1;
        }
        for j in 0..n {
            columns.push(column[..=j].to_vec());
            for k in (0..=j + 1).rev() {
                if k >= n {
                    continue;
                }
                let shifted = if k == 0 { 0 } else { column[k - 1] };
                column[k] = p.sub(shifted, p.mul(column[k], y[j]));
            }
        }
        let mut monomial = Vec::with_capacity(n * (n + 1) / 2);
        for k in 0..n {
            monomial.extend(columns[k..].iter().map(|c| c[k]));
        }
        let montgomery = |v: Vec<u64>| v.into_iter().map(|c| p.to_montgomery(c)).collect();
        Some(AxisTables {
            count: n,
            divided: montgomery(divided),
            monomial: montgomery(monomial),
        })
    }

    /// Values at the first `f.len()` nodes in `f`, divided differences out in `out`.
    fn divided_differences(&self, f: &[u64], out: &mut [u64], p: Prime) {
        for (i, o) in out.iter_mut().enumerate() {
            let row = &self.divided[i * (i + 1) / 2..][..=i];
            *o = p.dot_montgomery(row, &f[..=i]);
        }
    }

    /// Newton coefficients on the first `f.len()` nodes in `f`, monomial coefficients out in
    /// `out`: `c_k = sum_(j >= k) T[k][j] f_j`.
    fn to_monomials(&self, f: &[u64], out: &mut [u64], p: Prime) {
        let (n, len) = (self.count, f.len());
        for (k, o) in out.iter_mut().enumerate() {
            let start = k * n - k * k.saturating_sub(1) / 2;
            let row = &self.monomial[start..][..len - k];
            *o = p.dot_montgomery(row, &f[k..]);
        }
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
