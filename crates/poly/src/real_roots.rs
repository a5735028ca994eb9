//! Real root isolation of a univariate polynomial over Q (Descartes' rule of signs with
//! bisection, Vincent-Collins-Akritas), isolating intervals with rational ends refinable to any
//! width, and the exact sign of another polynomial at an isolated root.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::transform::rational_to_f64;
use crate::univariate::UniPoly;

/// One real root of a univariate polynomial, isolated.
///
/// **Invariant:** `polynomial()` is square-free and has exactly one root in the closed
/// interval `[lo, hi]`, this root. Either `lo == hi` (the root is that rational, see
/// [`RealRoot::exact`]) or `lo < hi`, the root lies strictly inside, and the polynomial is not
/// zero at `lo` nor at `hi` (so its signs there differ).
///
/// ```
/// use hopf_poly::{ratio, UniPoly};
/// // x^2 - 2: two simple roots, -sqrt 2 and sqrt 2.
/// let roots = UniPoly::parse("x^2 - 2", "x").unwrap().real_roots();
/// assert_eq!(roots.len(), 2);
/// let mut r = roots[1].clone();
/// r.refine(&ratio(1, 1_000_000));
/// let (lo, hi) = r.interval();
/// assert!(lo * lo < ratio(2, 1) && hi * hi > ratio(2, 1));
/// assert!((r.to_f64() - 2f64.sqrt()).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RealRoot {
    lo: BigRational,
    hi: BigRational,
    polynomial: UniPoly,
    multiplicity: usize,
}

impl RealRoot {
    /// The isolating interval `(lo, hi)` (closed; `lo == hi` for an exact rational root).
    pub fn interval(&self) -> (&BigRational, &BigRational) {
        (&self.lo, &self.hi)
    }

    /// The root itself when it is known to be this rational (a point interval).
    pub fn exact(&self) -> Option<&BigRational> {
        (self.lo == self.hi).then_some(&self.lo)
    }

    /// The square-free polynomial this root is isolated for: a factor of the polynomial whose
    /// roots were asked for, with exactly one root in the interval.
    pub fn polynomial(&self) -> &UniPoly {
        &self.polynomial
    }

    /// The multiplicity of the root in the polynomial whose roots were asked for.
    pub fn multiplicity(&self) -> usize {
        self.multiplicity
    }

    /// Halves the interval once (on the exact sign at the midpoint, or at 0 for an interval
    /// around 0); it may become a point.
    pub fn bisect(&mut self) {
        if self.lo == self.hi {
            return;
        }
        let mid = split_point(&self.lo, &self.hi);
        let at_mid = sign_of_value(&self.polynomial, &mid);
        if at_mid.is_eq() {
            self.lo = mid.clone();
            self.hi = mid;
        } else if at_mid == sign_of_value(&self.polynomial, &self.lo) {
            self.lo = mid;
        } else {
            self.hi = mid;
        }
    }

    /// Bisects until the interval is at most `width` wide (a point interval is width 0);
    /// `width` must be positive (nothing is done otherwise).
    ///
    /// ```
    /// use hopf_poly::{ratio, UniPoly};
    /// let mut r = UniPoly::parse("x^3 - 3", "x").unwrap().real_roots().remove(0);
    /// r.refine(&ratio(1, 1 << 40));
    /// let (lo, hi) = r.interval();
    /// assert!(hi - lo <= ratio(1, 1 << 40));
    /// ```
    pub fn refine(&mut self, width: &BigRational) {
        if !width.is_positive() {
            return;
        }
        while &self.hi - &self.lo > *width {
            self.bisect();
        }
    }

    /// The root as the nearest `f64`: the interval (of a copy) is bisected until both ends
    /// round to the same `f64`, which is then the correctly rounded root. A root that sits on
    /// a rounding boundary to within `2^-80` of its size gets its interval's midpoint instead.
    pub fn to_f64(&self) -> f64 {
        let zero = BigRational::zero();
        if self.lo <= zero && zero <= self.hi && self.polynomial.eval(&zero).is_zero() {
            // A root at 0 whose interval did not collapse would bisect towards a subnormal.
            return 0.0;
        }
        let mut r = self.clone();
        loop {
            let (lo, hi) = (rational_to_f64(&r.lo), rational_to_f64(&r.hi));
            let width = rational_to_f64(&(&r.hi - &r.lo));
            let scale = lo.abs().max(hi.abs());
            if lo == hi || width <= scale * 2f64.powi(-80) || width < f64::MIN_POSITIVE {
                return rational_to_f64(&((&r.lo + &r.hi) / BigRational::from_integer(2.into())));
            }
            r.bisect();
        }
    }

    /// The exact sign of `other` at this root: `Equal` exactly when `other` vanishes there
    /// (decided by the gcd with [`RealRoot::polynomial`]), otherwise the interval is refined
    /// (on a copy) until Descartes' rule shows `other` has no root in it.
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// use std::cmp::Ordering;
    /// let sqrt2 = UniPoly::parse("x^2 - 2", "x").unwrap().real_roots().remove(1);
    /// assert_eq!(sqrt2.sign_at(&UniPoly::parse("x^4 - 4", "x").unwrap()), Ordering::Equal);
    /// assert_eq!(sqrt2.sign_at(&UniPoly::parse("x - 1.4142", "x").unwrap()), Ordering::Greater);
    /// assert_eq!(sqrt2.sign_at(&UniPoly::parse("x - 1.4143", "x").unwrap()), Ordering::Less);
    /// ```
    pub fn sign_at(&self, other: &UniPoly) -> Ordering {
        if let Some(x) = self.exact() {
            return sign(&other.eval(x));
        }
        if self.vanishes(other) {
            return Ordering::Equal;
        }
        let mut r = self.clone();
        loop {
            if let Some(x) = r.exact() {
                return sign(&other.eval(x));
            }
            if descartes_variations(other, &r.lo, &r.hi) == 0 {
                let mid = (&r.lo + &r.hi) / BigRational::from_integer(2.into());
                return sign(&other.eval(&mid));
            }
            r.bisect();
        }
    }

    /// Whether `other` is zero at this root, exactly: the gcd with the defining polynomial has
    /// a root in the interval (it divides a square-free polynomial with one root there, so
    /// exactly when its signs at the ends differ, or it is zero at the point).
    pub fn vanishes(&self, other: &UniPoly) -> bool {
        if let Some(x) = self.exact() {
            return other.eval(x).is_zero();
        }
        let g = self.polynomial.gcd(other);
        !g.is_constant() && sign(&g.eval(&self.lo)) != sign(&g.eval(&self.hi))
    }

    /// Compares two roots exactly (refining copies until their intervals separate, or the
    /// roots are found equal by a common factor of the polynomials).
    ///
    /// ```
    /// use hopf_poly::UniPoly;
    /// use std::cmp::Ordering;
    /// let a = UniPoly::parse("x^2 - 2", "x").unwrap().real_roots().remove(1);
    /// let b = UniPoly::parse("x^2 - 3", "x").unwrap().real_roots().remove(1);
    /// assert_eq!(a.compare(&b), Ordering::Less);
    /// assert_eq!(a.compare(&a), Ordering::Equal);
    /// ```
    pub fn compare(&self, other: &RealRoot) -> Ordering {
        if self.vanishes(&other.polynomial) && self.lies_in(other) {
            return Ordering::Equal;
        }
        let (mut a, mut b) = (self.clone(), other.clone());
        separate_in_place(&mut a, &mut b)
    }

    /// Whether this root, known to be a root of `other.polynomial()`, lies in `other`'s
    /// interval (then it is `other`'s root: that interval holds only one). The ends of an
    /// interval are not roots of `other.polynomial()`, so the comparisons with them are strict.
    fn lies_in(&self, other: &RealRoot) -> bool {
        let minus = |c: &BigRational| UniPoly::new(vec![-c, BigRational::one()]);
        match other.exact() {
            Some(x) => self.sign_at(&minus(x)).is_eq(),
            None => {
                self.sign_at(&minus(&other.lo)).is_gt() && self.sign_at(&minus(&other.hi)).is_lt()
            }
        }
    }
}

/// Where to split `(a, b)`: at 0 if it lies inside (so roots at and near 0 come out exactly),
/// otherwise at the midpoint.
fn split_point(a: &BigRational, b: &BigRational) -> BigRational {
    let zero = BigRational::zero();
    if a < &zero && &zero < b {
        zero
    } else {
        (a + b) / BigRational::from_integer(2.into())
    }
}

fn sign(x: &BigRational) -> Ordering {
    x.cmp(&BigRational::zero())
}

impl UniPoly {
    /// Every distinct real root, in increasing order, each with its isolating interval and
    /// multiplicity (none for a constant, the zero polynomial included).
    ///
    /// The square-free factors of Yun's decomposition are isolated separately by Descartes'
    /// rule of signs with bisection, and the intervals refined until they are disjoint.
    ///
    /// ```
    /// use hopf_poly::{rational, UniPoly};
    /// let p = UniPoly::parse("(x - 1)^2 * (x + 1/3) * (x^2 + 1)", "x").unwrap();
    /// let roots = p.real_roots();
    /// assert_eq!(roots.len(), 2);
    /// assert_eq!(roots[1].exact(), Some(&rational(1)));
    /// assert_eq!(roots[1].multiplicity(), 2);
    /// assert_eq!(roots[0].multiplicity(), 1);
    /// ```
    pub fn real_roots(&self) -> Vec<RealRoot> {
        if self.is_constant() {
            return Vec::new();
        }
        let bound = root_bound(self);
        self.real_roots_in(&-&bound, &bound)
    }

    /// The distinct real roots in the closed interval `[lo, hi]`, increasing, as
    /// [`UniPoly::real_roots`] (none when `lo > hi`). Every interval lies within `[lo, hi]`.
    ///
    /// ```
    /// use hopf_poly::{rational, UniPoly};
    /// let p = UniPoly::parse("x*(x - 1)*(x - 2)*(x - 3)", "x").unwrap();
    /// let roots = p.real_roots_in(&rational(1), &rational(2));
    /// let values: Vec<f64> = roots.iter().map(|r| r.to_f64()).collect();
    /// assert_eq!(values, vec![1.0, 2.0]);
    /// ```
    pub fn real_roots_in(&self, lo: &BigRational, hi: &BigRational) -> Vec<RealRoot> {
        if self.is_constant() || lo > hi {
            return Vec::new();
        }
        let mut roots = Vec::new();
        let factors = if self.is_square_free_modular() {
            vec![self.clone()]
        } else {
            self.square_free_decomposition()
        };
        for (k, factor) in factors.into_iter().enumerate() {
            if !factor.is_constant() {
                roots.extend(isolate(&factor, lo, hi, k + 1));
            }
        }
        sort_roots(&mut roots);
        roots
    }
}

/// A power of two above the modulus of every root: twice Fujiwara's bound
/// `2 max_k |c_(d-k) / c_d|^(1/k)`, each ratio bounded by a power of two from bit lengths.
fn root_bound(p: &UniPoly) -> BigRational {
    let c = p.primitive_integers();
    let d = c.len() - 1;
    let lead_bits = c[d].bits() as i64;
    let exponent = (1..=d)
        .filter(|&k| !c[d - k].is_zero())
        .map(|k| {
            // |c_(d-k) / c_d| < 2^(bits - lead_bits + 1); the 1/k-th power rounded up.
            let e = c[d - k].bits() as i64 - lead_bits + 1;
            e.div_euclid(k as i64) + i64::from(e.rem_euclid(k as i64) != 0)
        })
        .max()
        .unwrap_or(0)
        .max(0)
        + 2;
    BigRational::from_integer(BigInt::one() << (exponent as usize))
}

/// Sorts roots of coprime factors, refining until their intervals are disjoint.
fn sort_roots(roots: &mut [RealRoot]) {
    for i in 1..roots.len() {
        let mut j = i;
        while j > 0 {
            let (left, right) = roots.split_at_mut(j);
            let order = separate_in_place(&mut left[j - 1], &mut right[0]);
            if order == Ordering::Greater {
                roots.swap(j - 1, j);
                j -= 1;
            } else {
                break;
            }
        }
    }
}

/// Orders two roots known to differ, bisecting both (in place) until their intervals are apart.
fn separate_in_place(a: &mut RealRoot, b: &mut RealRoot) -> Ordering {
    loop {
        if a.hi < b.lo || (a.hi == b.lo && (a.exact().is_none() || b.exact().is_none())) {
            return Ordering::Less;
        }
        if b.hi < a.lo || (b.hi == a.lo && (a.exact().is_none() || b.exact().is_none())) {
            return Ordering::Greater;
        }
        if &a.hi - &a.lo >= &b.hi - &b.lo {
            a.bisect();
        } else {
            b.bisect();
        }
    }
}

/// The roots of the square-free `p` in `[lo, hi]`, with the given multiplicity.
///
/// A linear factor's root is exact. Otherwise the ends are tested, the interval is split at 0
/// if it holds it, and each part is searched by the Vincent-Collins-Akritas bisection: a node
/// holds a multiple of `p` moved to `(0, 1)`, halved and shifted from its parent's. A midpoint
/// where `p` vanishes is an exact root and is divided out of both children, so no node's ends
/// are roots of its polynomial. The roots in intervals keep `p` divided by the exact roots
/// found, which has exactly one root in each and is non-zero at their ends.
fn isolate(p: &UniPoly, lo: &BigRational, hi: &BigRational, multiplicity: usize) -> Vec<RealRoot> {
    let mut work = p.primitive();
    if work.degree() == 1 {
        let c = work.coefficients();
        let root = -&c[0] / &c[1];
        let inside = lo <= &root && &root <= hi;
        return inside
            .then(|| RealRoot {
                lo: root.clone(),
                hi: root,
                polynomial: work.clone(),
                multiplicity,
            })
            .into_iter()
            .collect();
    }
    let mut exact: Vec<BigRational> = Vec::new();
    let note_root = |x: &BigRational, work: &mut UniPoly, exact: &mut Vec<BigRational>| {
        if !exact.contains(x) && sign_of_value(work, x).is_eq() {
            *work = deflate(work, x);
            exact.push(x.clone());
        }
    };
    note_root(lo, &mut work, &mut exact);
    note_root(hi, &mut work, &mut exact);
    let zero = BigRational::zero();
    let parts = if lo < &zero && &zero < hi {
        note_root(&zero, &mut work, &mut exact);
        vec![(lo.clone(), zero.clone()), (zero, hi.clone())]
    } else {
        vec![(lo.clone(), hi.clone())]
    };
    let mut found = Vec::new();
    for (a, b) in parts {
        if a < b && !work.is_constant() {
            search(
                moved_to_unit_interval(&work, &a, &b),
                a,
                b,
                &mut exact,
                &mut found,
            );
        }
    }
    let interval_polynomial = exact.iter().fold(work, |w, x| {
        if sign_of_value(&w, x).is_eq() {
            deflate(&w, x)
        } else {
            w
        }
    });
    let exact_roots = exact.into_iter().map(|x| RealRoot {
        polynomial: UniPoly::from_roots(std::slice::from_ref(&x)).primitive(),
        lo: x.clone(),
        hi: x,
        multiplicity,
    });
    let interval_roots = found.into_iter().map(|(lo, hi)| RealRoot {
        lo,
        hi,
        polynomial: interval_polynomial.clone(),
        multiplicity,
    });
    exact_roots.chain(interval_roots).collect()
}

/// The bisection of `(a, b)`, whose polynomial moved to `(0, 1)` is `q` (not zero at 0 or 1):
/// exact roots (midpoints) and isolating intervals are pushed.
fn search(
    q: Vec<BigInt>,
    a: BigRational,
    b: BigRational,
    exact: &mut Vec<BigRational>,
    found: &mut Vec<(BigRational, BigRational)>,
) {
    let mut stack = vec![(q, a, b)];
    let two = BigRational::from_integer(2.into());
    while let Some((q, a, b)) = stack.pop() {
        if q.len() < 2 {
            continue;
        }
        let mut reversed = q.clone();
        reversed.reverse();
        match variations(&taylor_shift_one(reversed)) {
            0 => {}
            1 => found.push((a, b)),
            _ => {
                let mid = (&a + &b) / &two;
                let mut left = halved(q);
                let mut right = taylor_shift_one(left.clone());
                if right[0].is_zero() {
                    right.remove(0);
                    left = divided_by_x_minus_one(&left);
                    exact.push(mid.clone());
                }
                stack.push((without_common_power_of_two(right), mid.clone(), b));
                stack.push((without_common_power_of_two(left), a, mid));
            }
        }
    }
}

/// `2^d q(x / 2)`: the left half of `(0, 1)` moved to `(0, 1)`.
fn halved(mut q: Vec<BigInt>) -> Vec<BigInt> {
    let d = q.len() - 1;
    for (k, c) in q.iter_mut().enumerate() {
        *c <<= d - k;
    }
    q
}

/// `q / (x - 1)` for `q(1) = 0` (synthetic division, exact over the integers).
fn divided_by_x_minus_one(q: &[BigInt]) -> Vec<BigInt> {
    let d = q.len() - 1;
    let mut out = vec![BigInt::zero(); d];
    let mut carry = BigInt::zero();
    for k in (1..=d).rev() {
        carry += &q[k];
        out[k - 1] = carry.clone();
    }
    out
}

/// `q` divided by the largest power of two dividing every coefficient.
fn without_common_power_of_two(q: Vec<BigInt>) -> Vec<BigInt> {
    let shift = q
        .iter()
        .filter_map(BigInt::trailing_zeros)
        .min()
        .unwrap_or(0);
    if shift == 0 {
        q
    } else {
        q.into_iter().map(|c| c >> shift).collect()
    }
}

/// The sign of `p(x)`, by Horner on integers when `p` has integer coefficients (no gcds).
pub(crate) fn sign_of_value(p: &UniPoly, x: &BigRational) -> Ordering {
    let c = p.coefficients();
    if c.is_empty() {
        return Ordering::Equal;
    }
    if !c.iter().all(|c| c.denom().is_one()) {
        return sign(&p.eval(x));
    }
    // d^deg p(n / d) = sum c_k n^k d^(deg - k), with d > 0.
    let (n, d) = (x.numer(), x.denom());
    let mut acc = c[c.len() - 1].numer().clone();
    let mut power = BigInt::one();
    for ck in c[..c.len() - 1].iter().rev() {
        power *= d;
        acc = acc * n + ck.numer() * &power;
    }
    acc.sign_ordering()
}

trait SignOrdering {
    fn sign_ordering(&self) -> Ordering;
}

impl SignOrdering for BigInt {
    fn sign_ordering(&self) -> Ordering {
        match self.sign() {
            num_bigint::Sign::Minus => Ordering::Less,
            num_bigint::Sign::NoSign => Ordering::Equal,
            num_bigint::Sign::Plus => Ordering::Greater,
        }
    }
}

/// `p / (x - r)` for a root `r`, primitive.
fn deflate(p: &UniPoly, r: &BigRational) -> UniPoly {
    p.div_exact(&UniPoly::from_roots(std::slice::from_ref(r)))
        .expect("r is a root")
        .primitive()
}

/// Descartes' bound for the number of roots of `p` in the open interval `(lo, hi)`: the sign
/// variations of `(x + 1)^d p((lo + hi x) / (1 + x))`. It is exact when 0 or 1, and has the
/// parity of the number of roots.
pub(crate) fn descartes_variations(p: &UniPoly, lo: &BigRational, hi: &BigRational) -> usize {
    let q = moved_to_unit_interval(p, lo, hi);
    let mut reversed = q;
    reversed.reverse();
    let shifted = taylor_shift_one(reversed);
    variations(&shifted)
}

/// Integer coefficients of a positive multiple of `p(lo + (hi - lo) x)`.
fn moved_to_unit_interval(p: &UniPoly, lo: &BigRational, hi: &BigRational) -> Vec<BigInt> {
    let d = lo.denom() * hi.denom() / num_integer::Integer::gcd(lo.denom(), hi.denom());
    let a = lo.numer() * (&d / lo.denom());
    let b = hi.numer() * (&d / hi.denom());
    let coeffs = p.primitive_integers();
    let n = coeffs.len() - 1;
    // D^n p(y / D): coefficient k times D^(n - k).
    let mut scaled: Vec<BigInt> = Vec::with_capacity(n + 1);
    let mut power = BigInt::one();
    for c in coeffs.iter().rev() {
        scaled.push(c * &power);
        power *= &d;
    }
    scaled.reverse();
    let mut shifted = taylor_shift(scaled, &a);
    let width = b - a;
    let mut power = BigInt::one();
    for c in &mut shifted {
        *c *= &power;
        power *= &width;
    }
    shifted
}

/// `p(x + s)` for integer coefficients (ascending), by the O(d^2) Horner scheme.
fn taylor_shift(mut c: Vec<BigInt>, s: &BigInt) -> Vec<BigInt> {
    if s.is_zero() {
        return c;
    }
    let n = c.len();
    for i in 0..n {
        for j in (i..n - 1).rev() {
            let t = &c[j + 1] * s;
            c[j] += t;
        }
    }
    c
}

/// `p(x + 1)` for integer coefficients (ascending), additions only.
fn taylor_shift_one(mut c: Vec<BigInt>) -> Vec<BigInt> {
    let n = c.len();
    for i in 0..n {
        for j in (i..n - 1).rev() {
            let t = c[j + 1].clone();
            c[j] += t;
        }
    }
    c
}

/// Sign variations of a coefficient sequence (zeros skipped).
fn variations(c: &[BigInt]) -> usize {
    let mut last = Ordering::Equal;
    let mut count = 0;
    for x in c {
        let s = x.sign_ordering();
        if s == Ordering::Equal {
            continue;
        }
        if last != Ordering::Equal && s != last {
            count += 1;
        }
        last = s;
    }
    count
}
