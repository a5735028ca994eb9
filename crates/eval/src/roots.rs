//! Scalar root finding for flutter searches: bracketing by doubling or by a fixed-step scan,
//! bisection and Brent's method.

use crate::error::{Error, Result};

/// Largest `p1` any search goes to.
pub const MAX_P1: f64 = 1.0e7;

/// A bracket `[lo, hi]` with `inside(lo)` true and `inside(hi)` false.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    /// Last point inside the region.
    pub lo: f64,
    /// First point outside it.
    pub hi: f64,
}

/// Doubles `x` from 1 until the region `inside` has been entered and left again; `0` counts as
/// the first point (so a region that starts at `p1 = 0` is found).
pub fn bracket_by_doubling(inside: impl FnMut(f64) -> Result<bool>) -> Result<Bracket> {
    bracket_by_doubling_from(0.0, inside)
}

/// Like `bracket_by_doubling`, starting at `from` (`from` first, then `max(1, 2 from)`, doubling).
pub fn bracket_by_doubling_from(
    from: f64,
    mut inside: impl FnMut(f64) -> Result<bool>,
) -> Result<Bracket> {
    let mut last_inside = if inside(from)? { Some(from) } else { None };
    let mut x = (2.0 * from).max(1.0);
    while x <= MAX_P1 {
        match (inside(x)?, last_inside) {
            (true, _) => last_inside = Some(x),
            (false, Some(lo)) => return Ok(Bracket { lo, hi: x }),
            (false, None) => {}
        }
        x *= 2.0;
    }
    Err(Error::NoFlutter(format!(
        "no stability boundary found for p1 up to {MAX_P1:e}"
    )))
}

/// Steps `x = 0, step, 2 step, ...` until the region has been entered and left.
pub fn bracket_by_scan(step: f64, mut inside: impl FnMut(f64) -> Result<bool>) -> Result<Bracket> {
    let mut last_inside: Option<f64> = None;
    let mut k = 0u64;
    loop {
        let x = k as f64 * step;
        if x > MAX_P1 {
            return Err(Error::NoFlutter(format!(
                "no stability boundary found for p1 up to {MAX_P1:e}"
            )));
        }
        match (inside(x)?, last_inside) {
            (true, _) => last_inside = Some(x),
            (false, Some(lo)) => return Ok(Bracket { lo, hi: x }),
            (false, None) => {}
        }
        k += 1;
    }
}

/// Bisection on the bracket until its width is below `rel_tol * hi`.
pub fn bisect(
    b: Bracket,
    rel_tol: f64,
    mut inside: impl FnMut(f64) -> Result<bool>,
) -> Result<f64> {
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
pub fn brent(mut f: impl FnMut(f64) -> Result<f64>, a: f64, b: f64, rel_tol: f64) -> Result<f64> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a)?, f(b)?);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(Error::NoConvergence(
            "Brent's method without a sign change".into(),
        ));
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
    Err(Error::NoConvergence("Brent's method".into()))
}
