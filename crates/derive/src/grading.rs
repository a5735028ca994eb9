//! Weighted homogeneity found automatically: a diagonal-similarity grading of a polynomial
//! matrix, from exact rational linear algebra on the exponents of its entries, under which
//! `det(lambda I - A)` is weighted homogeneous (the [`Homogeneity`] the panel gives by hand).

use std::collections::BTreeSet;

use hopf_poly::PolyMatrix;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::homogeneity::Homogeneity;

/// The largest weight a detected grading may give: `Delta_m`'s weight
/// `lambda * m (m + 1) / 2` then stays far inside `u32` for every matrix size allowed.
const MAX_WEIGHT: u32 = 1000;

/// At most this many small integer combinations of a basis of the gradings are tried.
const MAX_CANDIDATES: usize = 4096;

/// The largest coefficient of a basis vector in a combination tried (the basis is in reduced
/// echelon form, so these are the weights at its pivots, up to a common factor).
const MAX_COEFFICIENT: usize = 3;

/// The smallest matrix for which grading pays: below it the derivation itself takes
/// microseconds, no more than the detection.
const MIN_GRADED_SIZE: usize = 3;

/// A grading of `a` under which `det(lambda I - A)` is weighted homogeneous, if one is found.
///
/// A grading is integer weights `w_v >= 0` of the variables, a weight `w_lambda > 0` of lambda
/// and offsets `r_i` of the rows such that every term `c x^e` of every entry `A_ij` has
/// `w . e = w_lambda + r_i - r_j`. Then `A(t^w x) = t^w_lambda D A D^-1` with
/// `D = diag(t^r_i)`, so `a_k` is homogeneous of weight `k w_lambda` and `Delta_m` of weight
/// `w_lambda m (m + 1) / 2`: one variable of positive weight can be set to 1 and restored.
///
/// The gradings are the nullspace of those equations (exact elimination over the rationals); a
/// nonnegative one with a positive weight is sought among small integer combinations of a
/// basis of its `(w, w_lambda)` part, so with many independent gradings one may be missed. The
/// variable eliminated is the one of positive weight with the largest bound on its degree in
/// `det(lambda I - A)` (the sum over rows of its largest degree in the row): it cuts the most
/// terms. `None` when no grading with a positive weight exists (for instance, a nonzero
/// constant on the diagonal).
///
/// ```
/// use hopf_derive::detect_homogeneity;
/// use hopf_poly::PolyMatrix;
/// // The companion matrix of lambda^2 + a s lambda + b s^2: s and lambda of weight 1.
/// let a = PolyMatrix::parse_text("0, 1\n-b*s^2, -a*s", &["lambda"]).unwrap();
/// let h = detect_homogeneity(&a).unwrap();
/// assert_eq!(h.eliminated(), "s");
/// assert_eq!((h.weight("s").unwrap(), h.weight("a").unwrap()), (1, 0));
/// assert_eq!(h.coefficient_weight(2), 2);
/// // A constant on the diagonal has weight 0, never that of lambda.
/// let b = PolyMatrix::parse_text("1, x\nx, x", &["lambda"]).unwrap();
/// assert!(detect_homogeneity(&b).is_none());
/// ```
pub fn detect_homogeneity(a: &PolyMatrix) -> Option<Homogeneity> {
    let n = a.require_square().ok()?;
    // A nonzero constant on the diagonal needs w_lambda = 0 (no equations to solve).
    let constant = |p: &hopf_poly::Poly| p.terms().any(|(_, e)| e.iter().all(|&x| x == 0));
    if (0..n).any(|i| constant(a.get(i, i))) {
        return None;
    }
    let names = a.vars().names();
    let used: Vec<usize> = (0..names.len())
        .filter(|&v| a.entries().iter().any(|p| p.degree(v) > 0))
        .collect();
    if used.is_empty() {
        return None;
    }
    let degree_bounds: Vec<u32> = used
        .iter()
        .map(|&v| {
            (0..n)
                .map(|r| (0..n).map(|c| a.get(r, c).degree(v)).max().unwrap_or(0))
                .sum()
        })
        .collect();
    let gradings = weight_space(&exponent_equations(a, &used, n), used.len());
    let Grading {
        weights,
        lambda,
        eliminated,
    } = best_grading(&gradings, &degree_bounds)?;
    let all: Vec<(&str, u32)> = names
        .iter()
        .enumerate()
        .map(|(v, name)| {
            let w = used.iter().position(|&u| u == v).map_or(0, |k| weights[k]);
            (name.as_str(), w)
        })
        .collect();
    Some(Homogeneity::new(&names[used[eliminated]], &all, lambda))
}

/// Whether a detected grading is expected to pay for `a`: a matrix of at least
/// [`MIN_GRADED_SIZE`] rows with a non-constant entry.
pub(crate) fn grading_pays(a: &PolyMatrix) -> bool {
    a.rows() >= MIN_GRADED_SIZE && a.entries().iter().any(|p| !p.is_constant())
}

/// One row `(e, -1, -1 at r_i, +1 at r_j)` per distinct term exponent of each entry `A_ij`,
/// over the unknowns `(w_used, w_lambda, r_0 .. r_(n-1))`.
fn exponent_equations(a: &PolyMatrix, used: &[usize], n: usize) -> Vec<Vec<BigRational>> {
    let width = used.len() + 1 + n;
    let mut rows = BTreeSet::new();
    for r in 0..n {
        for c in 0..n {
            for (_, e) in a.get(r, c).terms() {
                let mut row = vec![0i64; width];
                for (k, &v) in used.iter().enumerate() {
                    row[k] = i64::from(e[v]);
                }
                row[used.len()] = -1;
                row[used.len() + 1 + r] -= 1;
                row[used.len() + 1 + c] += 1;
                rows.insert(row);
            }
        }
    }
    rows.into_iter()
        .map(|row| {
            row.into_iter()
                .map(|x| BigRational::from_integer(x.into()))
                .collect()
        })
        .collect()
}

/// A basis (in reduced echelon form) of the `(w, w_lambda)` part, the first `vars + 1`
/// coordinates, of the nullspace of `equations`.
fn weight_space(equations: &[Vec<BigRational>], vars: usize) -> Vec<Vec<BigRational>> {
    let width = equations.first().map_or(vars + 1, Vec::len);
    let (reduced, pivots) = reduced_echelon(equations.to_vec(), width);
    let projected = (0..width)
        .filter(|c| !pivots.contains(c))
        .map(|free| {
            let mut v = vec![BigRational::zero(); vars + 1];
            if free <= vars {
                v[free] = BigRational::one();
            }
            for (row, &p) in reduced.iter().zip(&pivots) {
                if p <= vars {
                    v[p] = -row[free].clone();
                }
            }
            v
        })
        .collect();
    reduced_echelon(projected, vars + 1).0
}

/// The nonzero rows of the reduced row echelon form of `m` (`width` columns) and their
/// pivot columns.
fn reduced_echelon(
    mut m: Vec<Vec<BigRational>>,
    width: usize,
) -> (Vec<Vec<BigRational>>, Vec<usize>) {
    let mut pivots = Vec::new();
    for col in 0..width {
        let rank = pivots.len();
        let Some(found) = (rank..m.len()).find(|&r| !m[r][col].is_zero()) else {
            continue;
        };
        m.swap(rank, found);
        let inverse = m[rank][col].recip();
        m[rank].iter_mut().for_each(|x| *x *= &inverse);
        let pivot_row = m[rank].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != rank && !row[col].is_zero() {
                let factor = row[col].clone();
                for (x, p) in row.iter_mut().zip(&pivot_row) {
                    *x -= &factor * p;
                }
            }
        }
        pivots.push(col);
    }
    m.truncate(pivots.len());
    (m, pivots)
}

/// A nonnegative integer grading and the variable it eliminates.
struct Grading {
    /// The weights of the used variables.
    weights: Vec<u32>,
    /// The weight of lambda.
    lambda: u32,
    /// The index (among the used variables) of the one set to 1.
    eliminated: usize,
}

/// The best nonnegative integer grading among small integer combinations of `basis`: the
/// eliminated variable of positive weight with the largest degree bound, then the smallest
/// weights.
fn best_grading(basis: &[Vec<BigRational>], degree_bounds: &[u32]) -> Option<Grading> {
    let d = basis.len();
    if d == 0 {
        return None;
    }
    let radius = (1..=MAX_COEFFICIENT)
        .take_while(|&k| {
            (2 * k + 1)
                .checked_pow(d as u32)
                .is_some_and(|c| c <= MAX_CANDIDATES)
        })
        .last()
        .unwrap_or(1) as i64;
    let mut best: Option<((u32, i64), Grading)> = None;
    let mut coefficients = vec![-radius; d];
    for _ in 0..MAX_CANDIDATES {
        if let Some((weights, lambda)) = integer_grading(&combination(basis, &coefficients)) {
            let sum: i64 = weights.iter().map(|&w| i64::from(w)).sum::<i64>() + i64::from(lambda);
            if let Some(v) = (0..weights.len())
                .filter(|&v| weights[v] > 0)
                .max_by_key(|&v| (degree_bounds[v], std::cmp::Reverse(weights[v])))
            {
                let score = (degree_bounds[v], -sum);
                if best.as_ref().is_none_or(|(s, _)| score > *s) {
                    let grading = Grading {
                        weights,
                        lambda,
                        eliminated: v,
                    };
                    best = Some((score, grading));
                }
            }
        }
        if !next_coefficients(&mut coefficients, radius) {
            break;
        }
    }
    best.map(|(_, grading)| grading)
}

/// `sum_k coefficients[k] basis[k]`.
fn combination(basis: &[Vec<BigRational>], coefficients: &[i64]) -> Vec<BigRational> {
    let mut v = vec![BigRational::zero(); basis[0].len()];
    for (b, &c) in basis.iter().zip(coefficients) {
        let c = BigRational::from_integer(c.into());
        for (x, y) in v.iter_mut().zip(b) {
            *x += &c * y;
        }
    }
    v
}

/// The primitive integer multiple of `v = (w, w_lambda)` as weights, when every `w` is
/// nonnegative, `w_lambda` positive and every weight at most [`MAX_WEIGHT`].
fn integer_grading(v: &[BigRational]) -> Option<(Vec<u32>, u32)> {
    let (lambda, weights) = v.split_last()?;
    if !lambda.is_positive() || weights.iter().any(Signed::is_negative) {
        return None;
    }
    let denominators = v.iter().fold(BigInt::one(), |l, x| l.lcm(x.denom()));
    let numerators: Vec<BigInt> = v
        .iter()
        .map(|x| x.numer() * (&denominators / x.denom()))
        .collect();
    let divisor = numerators.iter().fold(BigInt::zero(), |g, x| g.gcd(x));
    let scaled: Vec<u32> = numerators
        .iter()
        .map(|x| (x / &divisor).to_u32().filter(|&w| w <= MAX_WEIGHT))
        .collect::<Option<_>>()?;
    let (lambda, weights) = scaled.split_last()?;
    Some((weights.to_vec(), *lambda))
}

/// Steps `coefficients` through `[-radius, radius]^d` like an odometer; `false` after the last.
fn next_coefficients(coefficients: &mut [i64], radius: i64) -> bool {
    for c in coefficients.iter_mut() {
        if *c < radius {
            *c += 1;
            return true;
        }
        *c = -radius;
    }
    false
}
