//! Size bounds before any expansion: an upper bound on the number of terms of every
//! coefficient of `det(lambda I - A)` and every Hurwitz minor, from the entries alone, so that
//! a derivation that would not fit in memory is refused with its estimate instead of aborting.

use hopf_poly::{Poly, PolyMatrix};

use crate::error::{Error, Result};
use crate::hurwitz::hurwitz_entry;

/// Upper bounds on the terms of `a0..an` of `det(lambda I - A)`, from the entries alone: for
/// each `a_k` the smaller of the box bound `prod_v (k D_v + 1)` (`D_v` the largest degree of `v`
/// in an entry) and the Leibniz bound `C(n, k) k! t^k` (`a_k` is a sum of `C(n, k)` principal
/// minors; `t` the most terms of an entry of `lambda I - A`).
///
/// ```
/// let a = hopf_poly::PolyMatrix::parse_text("x, y\nz, w", &[]).unwrap();
/// let bounds = hopf_derive::coefficient_term_bounds(&a).unwrap();
/// // det = x w - y z has 2 terms; the Leibniz bound 2! (1 + 1)^2 = 8 covers them.
/// assert_eq!(bounds[2], 8.0);
/// ```
pub fn coefficient_term_bounds(a: &PolyMatrix) -> Result<Vec<f64>> {
    let n = a.require_square()?;
    let vars = a.vars().len();
    let entries = a.entries();
    let max_degree: Vec<usize> = (0..vars)
        .map(|v| {
            entries
                .iter()
                .map(|p| p.degree(v) as usize)
                .max()
                .unwrap_or(0)
        })
        .collect();
    let t = entries.iter().map(|p| p.nterms()).max().unwrap_or(0) as f64 + 1.0;
    Ok((0..=n)
        .map(|k| {
            let boxed: f64 = max_degree.iter().map(|&d| (k * d) as f64 + 1.0).product();
            let leibniz = binomial(n, k) * factorial(k) * t.powi(k as i32);
            boxed.min(leibniz).max(1.0)
        })
        .collect())
}

/// Upper bounds on the terms of `Delta_1..Delta_n` from the actual coefficients, each the
/// smaller of two: a term of a determinant takes one entry from each row, so `Delta_m` has at
/// most the product over its rows of the row's total number of terms; and its degree in each
/// variable is at most the sum over its rows of the row's largest degree (a box bound).
pub fn minor_term_bounds(coefficients: &[Poly]) -> Vec<f64> {
    let n = coefficients.len() - 1;
    let vars = coefficients[0].nvars();
    let in_row = |r: usize, m: usize| (0..m).filter_map(move |c| hurwitz_entry(r, c, n));
    (1..=n)
        .map(|m| {
            let products: f64 = (0..m)
                .map(|r| {
                    in_row(r, m)
                        .map(|k| coefficients[k].nterms() as f64)
                        .sum::<f64>()
                        .max(1.0)
                })
                .product();
            let boxed: f64 = (0..vars)
                .map(|v| {
                    let degree: u32 = (0..m)
                        .map(|r| {
                            in_row(r, m)
                                .map(|k| coefficients[k].degree(v))
                                .max()
                                .unwrap_or(0)
                        })
                        .sum();
                    f64::from(degree) + 1.0
                })
                .product();
            products.min(boxed)
        })
        .collect()
}

/// `Err(TooLarge)` naming the first of `bounds` (labelled by `label`) above `max_terms`.
pub fn check_bounds(bounds: &[f64], label: impl Fn(usize) -> String, max_terms: f64) -> Result<()> {
    match bounds.iter().position(|&b| b > max_terms) {
        Some(k) => Err(Error::TooLarge {
            what: label(k),
            bound: bounds[k],
            budget: max_terms,
        }),
        None => Ok(()),
    }
}

/// The least bytes a term of a polynomial in `vars` variables takes: its `u16` exponents and a
/// rational coefficient (two big integers, each a header and at least one heap word).
pub fn bytes_per_term(vars: usize) -> f64 {
    2.0 * vars as f64 + 64.0
}

/// The least estimated need (bytes) for which [`check_memory`] asks how much memory there is:
/// smaller derivations are never refused for memory, and cost no look-up.
pub const MEMORY_TO_ASK: f64 = 1e8;

/// The memory this process may still take, in bytes, where the system says (Linux: the smaller
/// of `MemAvailable` and the address-space limit); `None` elsewhere.
pub fn available_memory() -> Option<f64> {
    let field = |text: &str, key: &str| -> Option<f64> {
        let line = text.lines().find(|l| l.starts_with(key))?;
        line[key.len()..].split_whitespace().next()?.parse().ok()
    };
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok();
    let available = meminfo
        .as_deref()
        .and_then(|t| field(t, "MemAvailable:"))
        .map(|kib| kib * 1024.0);
    let limit = std::fs::read_to_string("/proc/self/limits")
        .ok()
        .as_deref()
        .and_then(|t| field(t, "Max address space"));
    match (available, limit) {
        (Some(a), Some(l)) => Some(a.min(l)),
        (a, l) => a.or(l),
    }
}

/// `Err(OutOfMemory)` naming the first of `bounds` (labelled by `label`) whose terms, at
/// [`bytes_per_term`] each, would not fit in the memory `available()` says (bytes): a
/// derivation the machine cannot hold is refused before it starts, not aborted by a failed
/// allocation. `available` is asked only when some bound needs more than [`MEMORY_TO_ASK`].
///
/// ```
/// use hopf_derive::{bytes_per_term, check_memory, Error};
/// let bounds = [10.0, 4e7];
/// let label = |m: usize| format!("Delta_{}", m + 1);
/// let e = check_memory(&bounds, label, 25, || Some(4e9)).unwrap_err();
/// assert!(matches!(e, Error::OutOfMemory { ref what, .. } if what == "Delta_2"));
/// assert!(check_memory(&bounds, label, 25, || Some(4e7 * bytes_per_term(25))).is_ok());
/// assert!(check_memory(&bounds, label, 25, || None).is_ok()); // nothing known: not refused
/// assert!(check_memory(&[10.0], label, 25, || unreachable!()).is_ok()); // small: not asked
/// ```
pub fn check_memory(
    bounds: &[f64],
    label: impl Fn(usize) -> String,
    vars: usize,
    available: impl FnOnce() -> Option<f64>,
) -> Result<()> {
    let bytes = |b: f64| b * bytes_per_term(vars);
    if bounds.iter().all(|&b| bytes(b) <= MEMORY_TO_ASK) {
        return Ok(());
    }
    let Some(available) = available() else {
        return Ok(());
    };
    match bounds.iter().position(|&b| bytes(b) > available) {
        Some(k) => Err(Error::OutOfMemory {
            what: label(k),
            bytes: bytes(bounds[k]),
            available,
        }),
        None => Ok(()),
    }
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

fn factorial(k: usize) -> f64 {
    (1..=k).fold(1.0, |acc, i| acc * i as f64)
}
