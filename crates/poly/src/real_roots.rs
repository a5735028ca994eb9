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

    /// Halves the interval once (on the exact sign at the midpoint); it may become a point.
    pub fn bisect(&mut self) {
        if self.lo == self.hi {
            return;
        }
        let mid = (&self.lo + &self.hi) / BigRational::from_integer(2.into());
        let at_mid = self.polynomial.eval(&mid);
        if at_mid.is_zero() {
            self.lo = mid.clone();
            self.hi = mid;
        } else if sign(&at_mid) == sign(&self.polynomial.eval(&self.lo)) {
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

    /// The root as the nearest `f64` (within about one unit in the last place).
    pub fn to_f64(&self) -> f64 {
        let mut r = self.clone();
        loop {
            let (lo, hi) = (rational_to_f64(&r.lo), rational_to_f64(&r.hi));
            let width = &r.hi - &r.lo;
            let scale = r.lo.abs().max(r.hi.abs());
            if lo == hi
                || width.is_zero()
                || rational_to_f64(&width) <= rational_to_f64(&scale) * f64::EPSILON / 4.0
                || rational_to_f64(&width) < f64::MIN_POSITIVE
            {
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
        for (k, factor) in self.square_free_decomposition().into_iter().enumerate() {
            if !factor.is_constant() {
                roots.extend(isolate(&factor, lo, hi, k + 1));
            }
        }
        sort_roots(&mut roots);
        roots
    }
}

/// A power of two above the modulus of every root (Cauchy's bound `1 + max |c_k / c_d|`).
fn root_bound(p: &UniPoly) -> BigRational {
    let lead = p.leading();
    let max = p.coefficients()[..p.degree()]
        .iter()
        .map(|c| (c / &lead).abs())
        .fold(BigRational::zero(), |m, c| if c > m { c } else { m });
    let cauchy = max + BigRational::one();
    let mut bound = BigRational::one();
    while bound <= cauchy {
        bound *= BigRational::from_integer(2.into());
    }
    bound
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
/// A linear factor's root is exact. Intervals are bisected at midpoints; a midpoint (or end) where `p` vanishes is an exact
/// root and is divided out of the working polynomial, so the ends of every interval still to
/// be searched are not roots of it. The roots in intervals keep the final working polynomial,
/// which has exactly one root in each and is non-zero at their ends.
fn isolate(p: &UniPoly, lo: &BigRational, hi: &BigRational, multiplicity: usize) -> Vec<RealRoot> {
    let mut work = p.primitive();
    let mut exact = Vec::new();
    if work.degree() == 1 {
        let c = work.coefficients();
        let root = -&c[0] / &c[1];
        if lo <= &root && &root <= hi {
            work = UniPoly::constant(BigRational::one());
            exact.push(root);
        }
    }
    let mut found = Vec::new();
    for end in [lo, hi] {
        if work.eval(end).is_zero() && !exact.contains(end) {
            work = deflate(&work, end);
            exact.push(end.clone());
        }
    }
    let mut stack = vec![(lo.clone(), hi.clone())];
    while let Some((a, b)) = stack.pop() {
        if a >= b || work.is_constant() {
            continue;
        }
        match descartes_variations(&work, &a, &b) {
            0 => {}
            1 => found.push((a, b)),
            _ => {
                let mid = (&a + &b) / BigRational::from_integer(2.into());
                if work.eval(&mid).is_zero() {
                    work = deflate(&work, &mid);
                    exact.push(mid.clone());
                }
                stack.push((mid.clone(), b));
                stack.push((a, mid));
            }
        }
    }
    let exact_roots = exact.into_iter().map(|x| RealRoot {
        lo: x.clone(),
        hi: x.clone(),
        polynomial: UniPoly::from_roots(&[x]),
        multiplicity,
    });
    let interval_roots = found.into_iter().map(|(lo, hi)| RealRoot {
        lo,
        hi,
        polynomial: work.clone(),
        multiplicity,
    });
    exact_roots.chain(interval_roots).collect()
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
        let s = x.sign();
        let s = match s {
            num_bigint::Sign::Minus => Ordering::Less,
            num_bigint::Sign::NoSign => continue,
            num_bigint::Sign::Plus => Ordering::Greater,
        };
        if last != Ordering::Equal && s != last {
            count += 1;
        }
        last = s;
    }
    count
}
