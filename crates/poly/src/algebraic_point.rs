//! The exact sign of a bivariate polynomial at a real algebraic point `(x0, y0)` whose
//! coordinates are isolated roots of univariate polynomials: interval arithmetic on refined
//! boxes, and an exact zero test by a gcd over `Q(x0)` (dynamic evaluation: arithmetic modulo a
//! factor of `x0`'s polynomial, split whenever a zero divisor shows up).

use std::cmp::Ordering;

use num_rational::BigRational;
use num_traits::Zero;

use crate::error::{Error, Result};
use crate::poly::Poly;
use crate::real_roots::RealRoot;
use crate::univariate::UniPoly;

/// Rounds of bisection tried on interval arithmetic alone before the exact zero test.
const CHEAP_ROUNDS: usize = 48;

/// The sign of `f(x0, y0)`, exactly, where `x0` is the root `x` of its polynomial and `y0` the
/// root `y` (variables number `x_index` and `y_index` of `f`'s map; no other variable may occur
/// in `f`).
///
/// **Guarantee:** the answer is the true sign, never a guess. `Equal` is returned only when
/// `f(x0, y0) = 0` exactly: `y0` is a root of `gcd(f(x0, y), S(y))` (`S` is `y`'s square-free
/// polynomial), computed over `Q(x0)` with every zero test at `x0` decided by a gcd with `x`'s
/// polynomial. `Less` or `Greater` is returned only when interval arithmetic on rational
/// boxes holding `(x0, y0)` excludes zero. The boxes are bisected (on copies; `x` and `y` are
/// not changed) until one of these holds, which always happens, since a non-zero value is
/// eventually separated from zero. The cost grows with the degrees and with how close to zero
/// the value is.
///
/// # Errors
///
/// [`Error::UnknownVariable`] for an index outside `f`'s map, [`Error::ExtraVariable`] when
/// the indices are equal or another variable occurs in `f`.
///
/// ```
/// use hopf_poly::{sign_at_point, Poly, UniPoly};
/// use std::cmp::Ordering;
/// // (sqrt 2, sqrt 3): x^2 + y^2 - 5 vanishes there, x*y - 2.449 is positive (sqrt 6 = 2.4494...).
/// let x = UniPoly::parse("x^2 - 2", "x").unwrap().real_roots().remove(1);
/// let y = UniPoly::parse("y^2 - 3", "y").unwrap().real_roots().remove(1);
/// let circle = Poly::parse("x^2 + y^2 - 5").unwrap();
/// assert_eq!(sign_at_point(&circle, 0, &x, 1, &y).unwrap(), Ordering::Equal);
/// let product = Poly::parse_in("x*y - 2.449", circle.vars()).unwrap();
/// assert_eq!(sign_at_point(&product, 0, &x, 1, &y).unwrap(), Ordering::Greater);
/// ```
pub fn sign_at_point(
    f: &Poly,
    x_index: usize,
    x: &RealRoot,
    y_index: usize,
    y: &RealRoot,
) -> Result<Ordering> {
    let coefficients = coefficients_in_y(f, x_index, y_index)?;
    let (mut bx, mut by) = (x.clone(), y.clone());
    for _ in 0..CHEAP_ROUNDS {
        if let Some(s) = certain_sign(&coefficients, &bx, &by) {
            return Ok(s);
        }
        bx.bisect();
        by.bisect();
    }
    if vanishes_at(&coefficients, x, y) {
        return Ok(Ordering::Equal);
    }
    loop {
        if let Some(s) = certain_sign(&coefficients, &bx, &by) {
            return Ok(s);
        }
        bx.bisect();
        by.bisect();
    }
}

/// `f` as `sum_j c_j(x) y^j`: the univariate `c_j` in variable `x_index`.
fn coefficients_in_y(f: &Poly, x_index: usize, y_index: usize) -> Result<Vec<UniPoly>> {
    for index in [x_index, y_index] {
        if index >= f.nvars() {
            return Err(Error::UnknownVariable(format!("number {index}")));
        }
    }
    let names = f.vars().names();
    if x_index == y_index {
        return Err(Error::ExtraVariable {
            found: names[x_index].clone(),
            allowed: "two different variables".to_string(),
        });
    }
    if let Some(v) = f
        .degrees()
        .iter()
        .enumerate()
        .position(|(v, &d)| d > 0 && v != x_index && v != y_index)
    {
        return Err(Error::ExtraVariable {
            found: names[v].clone(),
            allowed: format!("`{}` and `{}`", names[x_index], names[y_index]),
        });
    }
    f.coefficients_in(y_index)
        .iter()
        .map(|c| UniPoly::from_poly(c, x_index))
        .collect()
}

/// A closed rational interval.
#[derive(Clone, Debug)]
struct Interval {
    lo: BigRational,
    hi: BigRational,
}

impl Interval {
    fn point(x: BigRational) -> Interval {
        Interval {
            lo: x.clone(),
            hi: x,
        }
    }

    fn of(root: &RealRoot) -> Interval {
        let (lo, hi) = root.interval();
        Interval {
            lo: lo.clone(),
            hi: hi.clone(),
        }
    }

    fn times(&self, other: &Interval) -> Interval {
        let products = [
            &self.lo * &other.lo,
            &self.lo * &other.hi,
            &self.hi * &other.lo,
            &self.hi * &other.hi,
        ];
        let lo = products.iter().min().expect("four products").clone();
        let hi = products.iter().max().expect("four products").clone();
        Interval { lo, hi }
    }

    fn plus(&self, other: &Interval) -> Interval {
        Interval {
            lo: &self.lo + &other.lo,
            hi: &self.hi + &other.hi,
        }
    }

    fn sign(&self) -> Option<Ordering> {
        let zero = BigRational::zero();
        if self.lo > zero {
            Some(Ordering::Greater)
        } else if self.hi < zero {
            Some(Ordering::Less)
        } else if self.lo == zero && self.hi == zero {
            Some(Ordering::Equal)
        } else {
            None
        }
    }
}

/// The sign of `sum c_j(x) y^j` over the boxes, if interval arithmetic (Horner) decides it.
fn certain_sign(coefficients: &[UniPoly], x: &RealRoot, y: &RealRoot) -> Option<Ordering> {
    let (bx, by) = (Interval::of(x), Interval::of(y));
    let horner = |coefficients: &mut dyn Iterator<Item = Interval>, at: &Interval| {
        coefficients.fold(Interval::point(BigRational::zero()), |acc, c| {
            acc.times(at).plus(&c)
        })
    };
    let mut values = coefficients.iter().rev().map(|c| {
        horner(
            &mut c.coefficients().iter().rev().cloned().map(Interval::point),
            &bx,
        )
    });
    horner(&mut values, &by).sign()
}

/// Whether `sum c_j(x0) y0^j = 0`, exactly (see [`sign_at_point`]).
fn vanishes_at(coefficients: &[UniPoly], x: &RealRoot, y: &RealRoot) -> bool {
    let mut field = Extension::new(x);
    let s: Vec<UniPoly> = y
        .polynomial()
        .coefficients()
        .iter()
        .map(|c| UniPoly::constant(c.clone()))
        .collect();
    let f = field.normalized(coefficients.to_vec());
    let g = field.gcd(f, s);
    if g.len() < 2 {
        return false;
    }
    let value_at = |t: &BigRational| -> UniPoly {
        g.iter().rev().fold(UniPoly::zero(), |acc, c| {
            let scaled = acc.scale(t);
            UniPoly::new(add(scaled.coefficients(), c.coefficients()))
        })
    };
    match y.exact() {
        Some(t) => field.is_zero(&value_at(t)),
        None => {
            let (lo, hi) = y.interval();
            x.sign_at(&value_at(lo)) != x.sign_at(&value_at(hi))
        }
    }
}

fn add(a: &[BigRational], b: &[BigRational]) -> Vec<BigRational> {
    let zero = BigRational::zero();
    (0..a.len().max(b.len()))
        .map(|k| a.get(k).unwrap_or(&zero) + b.get(k).unwrap_or(&zero))
        .collect()
}

/// `Q(x0)` as `Q[x]/(m)` for a square-free `m` with `m(x0) = 0`, narrowed to a factor of `m`
/// whenever an element turns out to be a zero divisor.
struct Extension<'a> {
    root: &'a RealRoot,
    modulus: UniPoly,
}

impl<'a> Extension<'a> {
    fn new(root: &'a RealRoot) -> Extension<'a> {
        Extension {
            root,
            modulus: root.polynomial().clone(),
        }
    }

    fn reduced(&self, c: &UniPoly) -> UniPoly {
        c.div_rem(&self.modulus).expect("the modulus is not zero").1
    }

    /// Whether `c(x0) = 0`; narrows the modulus to the factor holding `x0` on the way.
    fn is_zero(&mut self, c: &UniPoly) -> bool {
        let c = self.reduced(c);
        if c.is_zero() {
            return true;
        }
        let g = c.gcd(&self.modulus);
        if g.is_constant() {
            return false;
        }
        if self.root.vanishes(&g) {
            self.modulus = g;
            true
        } else {
            self.modulus = self.modulus.div_exact(&g).expect("the gcd divides");
            false
        }
    }

    /// The inverse of `c`, which must not vanish at `x0` (after [`Extension::is_zero`] said so,
    /// `c` is coprime to the modulus).
    fn inverse(&self, c: &UniPoly) -> UniPoly {
        let (mut r0, mut r1) = (self.modulus.clone(), self.reduced(c));
        let (mut s0, mut s1) = (
            UniPoly::zero(),
            UniPoly::constant(BigRational::from_integer(1.into())),
        );
        while !r1.is_constant() {
            let (q, r) = r0.div_rem(&r1).expect("r1 is not zero");
            let s = s0.sub(&q.mul(&s1));
            (r0, r1) = (r1, r);
            (s0, s1) = (s1, s);
        }
        self.reduced(&s1.scale(&r1.leading().recip()))
    }

    fn times(&self, a: &UniPoly, b: &UniPoly) -> UniPoly {
        self.reduced(&a.mul(b))
    }

    /// Reduced coefficients, without leading ones that vanish at `x0`.
    fn normalized(&mut self, mut p: Vec<UniPoly>) -> Vec<UniPoly> {
        while let Some(last) = p.last() {
            let last = last.clone();
            if self.is_zero(&last) {
                p.pop();
            } else {
                break;
            }
        }
        p.iter().map(|c| self.reduced(c)).collect()
    }

    /// The gcd in `Q(x0)[y]` of normalized `a` and `b` (Euclid's algorithm).
    fn gcd(&mut self, mut a: Vec<UniPoly>, mut b: Vec<UniPoly>) -> Vec<UniPoly> {
        while !b.is_empty() {
            let r = self.remainder(a, &b);
            a = b;
            b = r;
        }
        a
    }

    fn remainder(&mut self, mut a: Vec<UniPoly>, b: &[UniPoly]) -> Vec<UniPoly> {
        let inverse = self.inverse(b.last().expect("b is not empty"));
        while a.len() >= b.len() {
            let top = a.last().expect("a is longer than b");
            let factor = self.times(top, &inverse);
            let shift = a.len() - b.len();
            for (k, bk) in b.iter().enumerate() {
                a[shift + k] = self.reduced(&a[shift + k].sub(&factor.mul(bk)));
            }
            a.pop();
            a = self.normalized(a);
        }
        a
    }
}
