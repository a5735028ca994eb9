//! The exact check that a map's denominator `D` does not vanish on its grid lines: each factor
//! of `D`, with the other parameters at their (exactly converted) values, is restricted to
//! every row and every column of the grid, and Sturm's theorem over the rationals counts its
//! real roots on the closed segment. A zero set of `D` that meets the map's rectangle only
//! strictly inside one cell is not seen (the numeric sign check of every grid point remains).

use hopf_eval::MapAxis;
use hopf_poly::{BigRational, Poly};
use num_traits::{Signed, Zero};

/// A univariate polynomial over Q, coefficients by ascending power, no trailing zeros.
type Univariate = Vec<BigRational>;

fn exact(v: f64) -> BigRational {
    BigRational::from_float(v).expect("map values are finite")
}

fn trimmed(mut p: Univariate) -> Univariate {
    while p.last().is_some_and(Zero::is_zero) {
        p.pop();
    }
    p
}

fn value_at(p: &[BigRational], t: &BigRational) -> BigRational {
    p.iter()
        .rev()
        .fold(BigRational::zero(), |acc, c| acc * t + c)
}

/// The remainder of `a` divided by `b` (`b` non-zero).
fn remainder(a: &[BigRational], b: &[BigRational]) -> Univariate {
    let mut r = a.to_vec();
    let lead = b.last().expect("non-zero divisor");
    while r.len() >= b.len() {
        let q = r.last().expect("non-empty") / lead;
        let shift = r.len() - b.len();
        for (k, c) in b.iter().enumerate() {
            r[shift + k] -= &q * c;
        }
        r.pop();
        r = trimmed(r);
    }
    r
}

/// The sign variations of the Sturm sequence `chain` at `t`, zeros skipped.
fn variations(chain: &[Univariate], t: &BigRational) -> usize {
    let signs: Vec<bool> = chain
        .iter()
        .map(|p| value_at(p, t))
        .filter(|v| !v.is_zero())
        .map(|v| v.is_positive())
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// Whether `p` has a real root in `[lo, hi]` (`lo < hi`), exactly: the zero polynomial has
/// every point as a root.
fn has_root_in(p: Univariate, lo: &BigRational, hi: &BigRational) -> bool {
    let p = trimmed(p);
    if p.is_empty() || value_at(&p, lo).is_zero() || value_at(&p, hi).is_zero() {
        return true;
    }
    if p.len() == 1 {
        return false;
    }
    let derivative: Univariate = p
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| c * BigRational::from_integer(k.into()))
        .collect();
    let mut chain = vec![p, derivative];
    loop {
        let n = chain.len();
        let r = remainder(&chain[n - 2], &chain[n - 1]);
        if r.is_empty() {
            break;
        }
        chain.push(r.into_iter().map(|c| -c).collect());
    }
    // Sturm's theorem: V(lo) - V(hi) distinct roots in (lo, hi] (neither end a root).
    variations(&chain, lo) > variations(&chain, hi)
}

/// `factor` restricted to the line where variable `fixed` is `at`: its coefficients in
/// variable `free`, each evaluated at `values` (all variables but `free`).
fn restricted(
    coefficients: &[Poly],
    values: &mut [BigRational],
    fixed: usize,
    at: &BigRational,
) -> Univariate {
    values[fixed] = at.clone();
    coefficients
        .iter()
        .map(|c| c.eval_exact(values).expect("one value per variable"))
        .collect()
}

/// Where on the grid lines of the map over `x` (variable `x_var`) and `y` (variable `y_var`)
/// one of `factors` vanishes, with every other variable at `values` (one per variable): the
/// line's fixed value and the segment's midpoint, or `None`.
pub(crate) fn vanishing_on_grid_lines(
    factors: &[Poly],
    values: &[f64],
    (x_var, x): (usize, &MapAxis),
    (y_var, y): (usize, &MapAxis),
) -> Option<(f64, f64)> {
    let base: Vec<BigRational> = values
        .iter()
        .map(|&v| {
            if v.is_finite() {
                exact(v)
            } else {
                BigRational::zero()
            }
        })
        .collect();
    for factor in factors {
        for (free, fixed, along, across, swap) in
            [(x_var, y_var, x, y, false), (y_var, x_var, y, x, true)]
        {
            let coefficients = factor.coefficients_in(free);
            let (lo, hi) = (exact(along.lo), exact(along.hi));
            let depends_on_fixed = factor.degree(fixed) > 0;
            // A factor free of the fixed variable is one polynomial on every such line.
            let lines = if depends_on_fixed { across.count } else { 1 };
            let mut at = base.clone();
            for k in 0..lines {
                let p = restricted(&coefficients, &mut at, fixed, &exact(across.value(k)));
                if has_root_in(p, &lo, &hi) {
                    let middle = 0.5 * (along.lo + along.hi);
                    let line = across.value(k);
                    return Some(if swap { (line, middle) } else { (middle, line) });
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        hopf_poly::ratio(n, d)
    }

    #[test]
    fn sturm_finds_roots_between_and_double_roots() {
        // (t - 1/3)(t - 2/5) on [0, 1]: two roots between the ends.
        let p = vec![q(2, 15), q(-11, 15), q(1, 1)];
        assert!(has_root_in(p.clone(), &q(0, 1), &q(1, 1)));
        assert!(!has_root_in(p, &q(1, 2), &q(1, 1)));
        // (t - 1)^2 on [0, 2]: a double root, no sign change.
        let p = vec![q(1, 1), q(-2, 1), q(1, 1)];
        assert!(has_root_in(p.clone(), &q(0, 1), &q(2, 1)));
        assert!(!has_root_in(p, &q(2, 1), &q(3, 1)));
        // t^2 + 1: none.
        assert!(!has_root_in(
            vec![q(1, 1), q(0, 1), q(1, 1)],
            &q(-5, 1),
            &q(5, 1)
        ));
    }
}
