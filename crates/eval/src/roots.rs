//! Scalar root finding: bracketing by a geometric or a fixed-step scan, bisection, Brent's
//! method, and every real root of a univariate polynomial in an interval.

use nalgebra::DMatrix;

use crate::error::{Error, Result};

/// A bracket `[lo, hi]` with `inside(lo)` true and `inside(hi)` false.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    /// Last point inside the region.
    pub lo: f64,
    /// First point outside it.
    pub hi: f64,
}

/// Where a bracketing search may go, and the name of its variable (for errors).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchRange<'a> {
    /// The searched variable's name.
    pub parameter: &'a str,
    /// The largest value tried.
    pub limit: f64,
}

impl SearchRange<'_> {
    fn exhausted(&self) -> Error {
        Error::NoBoundary {
            parameter: self.parameter.to_string(),
            limit: self.limit,
        }
    }
}

/// Steps `x = 0, step, 2 step, ...` until the region has been entered and left; past
/// `1000 step` the step grows with `x` (a tenth of a percent of it), so that a search to a far
/// limit takes thousands of steps, not millions.
pub fn bracket_by_scan<E: From<Error>>(
    step: f64,
    range: SearchRange,
    mut inside: impl FnMut(f64) -> Result<bool, E>,
) -> Result<Bracket, E> {
    let mut last_inside: Option<f64> = None;
    let mut x = 0.0;
    loop {
        if x > range.limit {
            return Err(range.exhausted().into());
        }
        match (inside(x)?, last_inside) {
            (true, _) => last_inside = Some(x),
            (false, Some(lo)) => return Ok(Bracket { lo, hi: x }),
            (false, None) => {}
        }
        x += step.max(1e-3 * x);
    }
}

/// Steps through `0` and then `x_k = 2^(k / per_octave)` (`x_0 = 2^-20`), `per_octave` points an
/// octave, until the region `inside` has been entered and left: a geometric scan that finds
/// regions down to a relative width of about `2^(1 / per_octave) - 1`.
pub fn bracket_by_geometric_scan<E: From<Error>>(
    per_octave: u32,
    range: SearchRange,
    mut inside: impl FnMut(f64) -> Result<bool, E>,
) -> Result<Bracket, E> {
    let mut last_inside = if inside(0.0)? { Some(0.0) } else { None };
    let ratio = 2f64.powf(1.0 / f64::from(per_octave.max(1)));
    let mut x = 2f64.powi(-20);
    while x <= range.limit {
        match (inside(x)?, last_inside) {
            (true, _) => last_inside = Some(x),
            (false, Some(lo)) => return Ok(Bracket { lo, hi: x }),
            (false, None) => {}
        }
        x *= ratio;
    }
    Err(range.exhausted().into())
}

/// Bisection on the bracket until its width is below `rel_tol * hi`.
pub fn bisect<E>(
    b: Bracket,
    rel_tol: f64,
    mut inside: impl FnMut(f64) -> Result<bool, E>,
) -> Result<f64, E> {
    let (mut lo, mut hi) = (b.lo, b.hi);
    while hi - lo > rel_tol * hi.abs() {
        let mid = 0.5 * (lo + hi);
        if inside(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}
/// Brent's method for `f(x) = 0` on `[a, b]` with `f(a)`, `f(b)` of opposite signs, to absolute
/// tolerance `rel_tol * |x|` (inverse quadratic interpolation, secant, bisection).
pub fn brent<E: From<Error>>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    rel_tol: f64,
) -> Result<f64, E> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a)?, f(b)?);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(Error::NoConvergence("Brent's method without a sign change").into());
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * rel_tol * b.abs();
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
    }
    Err(Error::NoConvergence("Brent's method").into())
}

/// `sum c_k x^k` by Horner's rule (`coefficients[k]` is `c_k`).
pub fn polynomial_value(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// Every real root of `sum c_k x^k` in `(lo, hi)` at which the sign changes, in increasing
/// order, each to relative tolerance `rel_tol`.
///
/// The variable is scaled, `x = s z`, so that every root has `|z| <= 2` and the coefficients
/// stay within floating-point range however widely they spread (10^50 to 10^260 occur in the
/// panel's minors). Candidates are the real parts of the eigenvalues of the balanced companion
/// matrix; the midpoints between neighbouring candidates, with a log-spaced grid (16 points a
/// decade between the root bounds), cut the interval into pieces that hold one root each, and
/// Brent's method refines every piece whose ends differ in sign. Degrees 1 and 2 are solved in
/// closed form. Non-finite coefficients (an overflow upstream) give no roots.
/// A root of even multiplicity (no sign change) is not one.
///
/// ```
/// // (x - 1)(x - 2)(x - 300) = x^3 - 303 x^2 + 902 x - 600
/// let roots = hopf_eval::real_roots(&[-600.0, 902.0, -303.0, 1.0], 0.0, 1000.0, 1e-14);
/// assert_eq!(roots.len(), 3);
/// assert!((roots[2] - 300.0).abs() < 1e-9);
/// ```
pub fn real_roots(coefficients: &[f64], lo: f64, hi: f64, rel_tol: f64) -> Vec<f64> {
    // Overflowed coefficients carry no roots; eigenvalue iterations on them would not stop.
    if !coefficients.iter().all(|c| c.is_finite()) {
        return Vec::new();
    }
    let Some(scaled) = ScaledPolynomial::new(coefficients) else {
        return Vec::new();
    };
    if let Some(roots) = scaled.low_degree_roots() {
        let inside = |x: &f64| *x > lo && *x < hi;
        return roots
            .into_iter()
            .map(|z| z * scaled.scale)
            .filter(inside)
            .collect();
    }
    let s = scaled.scale;
    let (z_lo, z_hi) = (lo / s, (hi / s).min(2.0));
    // Each candidate approximates one root; the midpoints between neighbouring candidates
    // separate close roots, and the grid cuts the long stretches between them.
    let mut candidates = scaled.companion_real_parts();
    candidates.retain(|z| z.is_finite());
    candidates.sort_by(f64::total_cmp);
    let mut breaks: Vec<f64> = candidates
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .chain(scaled.grid(z_lo, z_hi))
        .filter(|z| *z > z_lo && *z < z_hi)
        .collect();
    breaks.push(z_lo);
    breaks.push(z_hi);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let f = |z: f64| polynomial_value(&scaled.b, z);
    let mut roots = Vec::new();
    for w in breaks.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (fa, fb) = (f(a), f(b));
        if fa == 0.0 && a > z_lo {
            roots.push(a * s);
        } else if fa * fb < 0.0 {
            if let Ok(z) = brent::<Error>(|z| Ok(f(z)), a, b, rel_tol) {
                roots.push(z * s);
            }
        }
    }
    roots
}

/// `sum c_k x^k` as `sum b_k z^k` with `x = scale z`, every root in `|z| <= 2` and
/// `max |b_k| = 1`.
struct ScaledPolynomial {
    b: Vec<f64>,
    scale: f64,
}

impl ScaledPolynomial {
    /// `None` for the zero polynomial or a non-zero constant (no roots).
    fn new(c: &[f64]) -> Option<ScaledPolynomial> {
        let degree = c.iter().rposition(|&x| x != 0.0)?;
        if degree == 0 {
            return None;
        }
        let c = &c[..=degree];
        // Fujiwara's bound: every root has |x| <= 2 max_k |c_k / c_d|^(1 / (d - k)).
        let ln_ratio = |k: usize| (c[k].abs().ln() - c[degree].abs().ln()) / (degree - k) as f64;
        let ln_s = (0..degree)
            .filter(|&k| c[k] != 0.0)
            .map(ln_ratio)
            .fold(f64::NEG_INFINITY, f64::max);
        let ln_s = if ln_s.is_finite() { ln_s } else { 0.0 };
        let logs: Vec<f64> = (0..=degree)
            .map(|k| c[k].abs().ln() + k as f64 * ln_s)
            .collect();
        let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let b = (0..=degree)
            .map(|k| {
                if c[k] == 0.0 {
                    0.0
                } else {
                    (logs[k] - top).exp().copysign(c[k])
                }
            })
            .collect();
        Some(ScaledPolynomial {
            b,
            scale: ln_s.exp(),
        })
    }

    /// A lower bound of the smallest non-zero root modulus (Fujiwara's bound of the reversed
    /// polynomial), or 0 if 0 is a root.
    fn smallest_root_bound(&self) -> f64 {
        let Some(low) = self.b.iter().position(|&x| x != 0.0) else {
            return 0.0;
        };
        let rest = &self.b[low..];
        let d = rest.len() - 1;
        let bound = (1..=d)
            .filter(|&k| rest[k] != 0.0)
            .map(|k| (rest[k] / rest[0]).abs().powf(1.0 / k as f64))
            .fold(0.0f64, f64::max);
        if bound == 0.0 {
            0.0
        } else {
            0.5 / bound
        }
    }

    /// The real roots where the sign changes, increasing, in closed form for degree 1 and 2
    /// (the stable form of the quadratic formula); `None` for higher degrees.
    fn low_degree_roots(&self) -> Option<Vec<f64>> {
        match *self.b.as_slice() {
            [b0, b1] => Some(vec![-b0 / b1]),
            [c, b, a] => {
                let discriminant = b * b - 4.0 * a * c;
                if discriminant <= 0.0 {
                    return Some(Vec::new());
                }
                let q = -0.5 * (b + discriminant.sqrt().copysign(b));
                let mut roots = if c == 0.0 {
                    vec![0.0, -b / a]
                } else {
                    vec![q / a, c / q]
                };
                roots.sort_by(f64::total_cmp);
                Some(roots)
            }
            _ => None,
        }
    }

    /// 16 points a decade from the smallest root bound (or `from`) to `to`.
    fn grid(&self, from: f64, to: f64) -> Vec<f64> {
        let start = from.max(self.smallest_root_bound()).max(to * 1e-300);
        if !(start > 0.0 && to > start) {
            return Vec::new();
        }
        let decades = (to / start).log10();
        let points = ((decades * 16.0).ceil() as usize).clamp(2, 5_000);
        (0..=points)
            .map(|k| start * 10f64.powf(decades * k as f64 / points as f64))
            .collect()
    }

    /// The real parts of the eigenvalues of the balanced companion matrix.
    fn companion_real_parts(&self) -> Vec<f64> {
        let d = self.b.len() - 1;
        let lead = self.b[d];
        let mut m = DMatrix::<f64>::zeros(d, d);
        for k in 0..d {
            m[(0, k)] = -self.b[d - 1 - k] / lead;
            if k + 1 < d {
                m[(k + 1, k)] = 1.0;
            }
        }
        balance(&mut m);
        if !m.iter().all(|x| x.is_finite()) {
            return Vec::new();
        }
        m.complex_eigenvalues().iter().map(|z| z.re).collect()
    }
}

/// Parlett-Reinsch balancing by powers of 2: a diagonal similarity that makes each row and
/// column of `m` of comparable norm, so that the eigenvalues are computed accurately.
fn balance(m: &mut DMatrix<f64>) {
    let n = m.nrows();
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| m[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut c2, mut f) = (c, 1.0);
            let total = c + r;
            while c2 < r / 2.0 {
                f *= 2.0;
                c2 *= 4.0;
            }
            while c2 > r * 2.0 {
                f /= 2.0;
                c2 /= 4.0;
            }
            if (c2 + r) / f < 0.95 * total {
                converged = false;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
}
