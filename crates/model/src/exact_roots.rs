//! The real roots of a polynomial in one parameter whose coefficients are exact polynomials in
//! the others (`Delta_(n-1)` of an exact model), at given `f64` values of those others: the
//! coefficients are computed exactly (every `f64` is a rational), each distinct root is isolated
//! by Sturm's theorem and narrowed by bisection on the exact sign to adjacent `f64`s, so that
//! every digit of a printed root is certain. Roots of even multiplicity, which no sign change
//! shows, are found too (on the square-free part) and flagged.

use hopf_poly::{BigRational, Poly};
use num_traits::Zero;
use std::cmp::Ordering;

/// A univariate polynomial with exact rational coefficients.
#[derive(Clone, Debug)]
pub(crate) struct ExactPolynomial {
    coefficients: Vec<BigRational>,
}

/// One real root: its value and whether the sign changes across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ExactRoot {
    /// The root, to within one unit in the last place of the exact one (or the nearest `f64`
    /// where the polynomial vanishes there exactly).
    pub value: f64,
    /// `false` for a root of even multiplicity (no crossing of the sign).
    pub sign_change: bool,
}

impl ExactPolynomial {
    /// `sum parts[k] mu^k` with every other variable at `values` (by name; a variable not named
    /// is 0); `None` where a value is not finite.
    pub(crate) fn new(parts: &[Poly], values: &[(&str, f64)]) -> Option<ExactPolynomial> {
        let coefficients = parts
            .iter()
            .map(|part| exact_value(part, values))
            .collect::<Option<Vec<BigRational>>>()?;
        Some(ExactPolynomial { coefficients })
    }

    /// Whether every coefficient is zero (the polynomial vanishes identically).
    pub(crate) fn is_zero(&self) -> bool {
        self.coefficients.iter().all(Zero::is_zero)
    }

    /// Every distinct real root in `(lo, hi)`, increasing: isolated by Sturm's theorem on the
    /// square-free part `p / gcd(p, p')` (exact rational arithmetic), each then narrowed by
    /// bisection on its exact sign to adjacent `f64`s; the multiplicity is odd where `p`
    /// changes sign.
    pub(crate) fn roots(&self, lo: f64, hi: f64) -> Vec<ExactRoot> {
        let p = trim(self.coefficients.clone());
        if p.len() < 2 {
            return Vec::new();
        }
        let square_free = divide(&p, &gcd(&p, &derivative(&p)));
        let chain = sturm_chain(&square_free);
        let bound = cauchy_bound(&square_free);
        let (lo, hi) = (lo.max(-bound), hi.min(bound));
        let mut roots = Vec::new();
        if lo < hi {
            isolate(&chain, lo, hi, &mut roots);
        }
        roots
            .into_iter()
            .map(|value| {
                let below = sign_at(&p, value - (value.abs() * 1e-12).max(f64::MIN_POSITIVE));
                let above = sign_at(&p, value + (value.abs() * 1e-12).max(f64::MIN_POSITIVE));
                ExactRoot {
                    value,
                    sign_change: below != above,
                }
            })
            .collect()
    }
}

/// The exact value of `p` with its variables at `values` (by name; a variable not named must
/// not occur in `p`); `None` where one does, or a value is not finite.
pub(crate) fn exact_value(p: &Poly, values: &[(&str, f64)]) -> Option<BigRational> {
    let degrees = p.degrees();
    let point: Option<Vec<BigRational>> = p
        .vars()
        .names()
        .iter()
        .zip(&degrees)
        .map(
            |(name, &degree)| match values.iter().find(|(n, _)| n == name) {
                Some((_, v)) => BigRational::from_float(*v),
                None if degree == 0 => Some(BigRational::zero()),
                None => None,
            },
        )
        .collect();
    p.eval_exact(&point?).ok()
}

type Coefficients = Vec<BigRational>;

/// Without trailing (highest) zero coefficients.
fn trim(mut p: Coefficients) -> Coefficients {
    while p.last().is_some_and(Zero::is_zero) {
        p.pop();
    }
    p
}

fn derivative(p: &[BigRational]) -> Coefficients {
    p.iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| c * BigRational::from_integer(k.into()))
        .collect()
}

/// Quotient and remainder of `a / b` (`b` non-zero).
fn divide_with_remainder(a: &[BigRational], b: &[BigRational]) -> (Coefficients, Coefficients) {
    let mut r = trim(a.to_vec());
    let d = b.len() - 1;
    let lead = &b[d];
    let mut q = vec![BigRational::zero(); r.len().saturating_sub(d).max(1)];
    while r.len() > d && !r.is_empty() {
        let shift = r.len() - 1 - d;
        let factor = &r[r.len() - 1] / lead;
        for (k, c) in b.iter().enumerate() {
            r[shift + k] -= &factor * c;
        }
        q[shift] = factor;
        r.pop();
        r = trim(r);
    }
    (q, r)
}

fn divide(a: &[BigRational], b: &[BigRational]) -> Coefficients {
    trim(divide_with_remainder(a, b).0)
}

fn gcd(a: &[BigRational], b: &[BigRational]) -> Coefficients {
    let (mut a, mut b) = (trim(a.to_vec()), trim(b.to_vec()));
    while !b.is_empty() {
        let r = divide_with_remainder(&a, &b).1;
        a = b;
        b = r;
    }
    a
}

/// `p, p', -rem(p, p'), ...` until a constant.
fn sturm_chain(p: &[BigRational]) -> Vec<Coefficients> {
    let mut chain = vec![p.to_vec(), trim(derivative(p))];
    while chain[chain.len() - 1].len() > 1 {
        let k = chain.len();
        let r = divide_with_remainder(&chain[k - 2], &chain[k - 1]).1;
        if r.is_empty() {
            break;
        }
        chain.push(r.into_iter().map(|c| -c).collect());
    }
    chain
}

/// `1 + max |c_k / c_d|`: every root's modulus is below it (as `f64`, rounded up).
fn cauchy_bound(p: &[BigRational]) -> f64 {
    let lead = &p[p.len() - 1];
    let ratio = p[..p.len() - 1]
        .iter()
        .map(|c| hopf_poly::rational_to_f64(&(c / lead)).abs())
        .fold(0.0f64, f64::max);
    (1.0 + ratio) * (1.0 + 1e-12)
}

/// The exact sign of `p` at `x`.
fn sign_at(p: &[BigRational], x: f64) -> Ordering {
    let Some(x) = BigRational::from_float(x) else {
        return Ordering::Equal;
    };
    let value = p
        .iter()
        .rev()
        .fold(BigRational::zero(), |acc, c| acc * &x + c);
    value.cmp(&BigRational::zero())
}

/// The number of sign variations of the chain at `x` (zeros skipped).
fn variations(chain: &[Coefficients], x: f64) -> usize {
    let signs: Vec<Ordering> = chain
        .iter()
        .map(|p| sign_at(p, x))
        .filter(|s| *s != Ordering::Equal)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// The roots in `(a, b]` of the square-free `chain[0]`, pushed in increasing order.
fn isolate(chain: &[Coefficients], a: f64, b: f64, roots: &mut Vec<f64>) {
    let count = variations(chain, a).saturating_sub(variations(chain, b));
    let mid = a + 0.5 * (b - a);
    if count == 0 {
        return;
    }
    if count == 1 || mid <= a || mid >= b {
        roots.push(narrow(&chain[0], a, b));
        return;
    }
    isolate(chain, a, mid, roots);
    isolate(chain, mid, b, roots);
}

/// The one simple root of `p` in `(a, b]`, by bisection on its exact sign to adjacent `f64`s.
fn narrow(p: &[BigRational], mut a: f64, mut b: f64) -> f64 {
    let sb = sign_at(p, b);
    if sb == Ordering::Equal {
        return b;
    }
    loop {
        let mid = a + 0.5 * (b - a);
        if mid <= a || mid >= b {
            return b;
        }
        match sign_at(p, mid) {
            Ordering::Equal => return mid,
            s if s == sb => b = mid,
            _ => a = mid,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hopf_poly::VarMap;

    fn univariate(roots: &[(i64, i64)]) -> ExactPolynomial {
        // prod (mu - p/q)
        let mut c = vec![BigRational::from_integer(1.into())];
        for &(p, q) in roots {
            let r = BigRational::new(p.into(), q.into());
            let mut next = vec![BigRational::zero(); c.len() + 1];
            for (k, ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= ck * &r;
            }
            c = next;
        }
        ExactPolynomial { coefficients: c }
    }

    #[test]
    fn twenty_clustered_roots_come_out_to_the_last_place() {
        // prod_(k=1..20) (mu - k/1000): the roots are k/1000, rounded to f64.
        let roots: Vec<(i64, i64)> = (1..=20).map(|k| (k, 1000)).collect();
        let found = univariate(&roots).roots(0.0, 0.5);
        assert_eq!(found.len(), 20);
        for (k, r) in found.iter().enumerate() {
            let exact = (k + 1) as f64 / 1000.0;
            assert!(
                (r.value - exact).abs() <= 2.0 * f64::EPSILON * exact,
                "{r:?}"
            );
            assert!(r.sign_change);
        }
    }

    #[test]
    fn a_double_root_is_found_without_a_sign_change() {
        // (mu - 1)^2 (mu - 3): a double root at 1, a simple one at 3.
        let found = univariate(&[(1, 1), (1, 1), (3, 1)]).roots(0.0, 10.0);
        assert_eq!(found.len(), 2, "{found:?}");
        assert_eq!(found[0].value, 1.0);
        assert!(!found[0].sign_change);
        assert_eq!(found[1].value, 3.0);
    }

    #[test]
    fn coefficients_are_exact_in_the_other_variables() {
        let vars = VarMap::new(&["a", "b"]);
        let p = Poly::parse_in("a*b - 3", &vars).unwrap();
        let parts = p.coefficients_in_var("b");
        let e = ExactPolynomial::new(&parts, &[("a", 0.1)]).unwrap();
        // 0.1 b - 3 = 0 at b = 3 / 0.1 (the f64 0.1, exactly).
        let r = e.roots(0.0, 100.0);
        assert_eq!(r.len(), 1);
        assert!((r[0].value - 30.0).abs() < 1e-13);
    }
}
