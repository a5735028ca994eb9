//! Hurwitz minors by multi-modular evaluation and interpolation: each minor's support is probed
//! first (see `support`); for each word-sized prime the characteristic coefficients are evaluated
//! at the integer points those supports need, the leading principal minors come from the
//! division-free Routh array modulo the prime, and each minor is interpolated on its support
//! by Newton's scheme; the primes are combined by the Chinese remainder theorem until every
//! coefficient is settled. Variables that occur only with even exponents are replaced by their
//! squares first.
//! The Bareiss pass (`hurwitz_minors`) is the oracle this is tested against.

use hopf_poly::modular::{primes, AxisExponents, Crt, CrtBasis, GridInterpolator, LowerSet, Prime};
use hopf_poly::{BigInt, BigRational, Poly, VarMap};
use rayon::prelude::*;

use super::scale::Scaling;
use super::support::Support;
use crate::error::{Error, Result};
use crate::hurwitz::hurwitz_entry;

/// Largest evaluation grid (points) before the method declines.
pub const MAX_GRID_POINTS: usize = 4_000_000;

/// The grid's nodes on every axis are `FIRST_NODE, FIRST_NODE + 1, ..`: away from 0 and the
/// other small integers, where the panel's coefficients vanish (a1 at p2 = 0, for one) and the
/// division-free Routh array would meet zero pivots.
const FIRST_NODE: u64 = 0x2545_F491_4F6C;

/// Most primes a reconstruction may take before it gives up (each adds about 62 bits).
const MAX_PRIMES: usize = 200;

/// The characteristic coefficients prepared for modular evaluation: the variables that occur,
/// which of them were halved (even exponents), and the integer coefficients of
/// `L a_k(c_1 x_1, ..)` (see [`Scaling`]) over those grid variables.
struct Prepared {
    vars: VarMap,
    /// For each `a_k`: terms `(integer coefficient, exponents over `used`)`.
    terms: Vec<Vec<(BigInt, Vec<u32>)>>,
    /// Indices (into `vars`) of the variables that occur.
    used: Vec<usize>,
    /// Whether each used variable occurs only with even exponents (then halved).
    halved: Vec<bool>,
    /// The factors that made the coefficients integral.
    scaling: Scaling,
}

/// A monomial's exponents over the grid variables `used` (halved where `halved` says).
fn grid_exponents(used: &[usize], halved: &[bool], e: &[u16]) -> Vec<u32> {
    used.iter()
        .zip(halved)
        .map(|(&v, &h)| u32::from(e[v]) / if h { 2 } else { 1 })
        .collect()
}

impl Prepared {
    /// A monomial's exponents over the grid variables (halved where the variable is).
    fn grid_exponents(&self, e: &[u16]) -> Vec<u32> {
        grid_exponents(&self.used, &self.halved, e)
    }

    /// The exponents over all variables of a monomial over the grid variables.
    fn full_exponents(&self, x: &[u32]) -> Result<Vec<u16>> {
        let mut e = vec![0u16; self.vars.len()];
        for ((&v, &h), &x) in self.used.iter().zip(&self.halved).zip(x) {
            let x = if h { 2 * x } else { x };
            e[v] = u16::try_from(x).map_err(|_| hopf_poly::Error::ExponentOverflow {
                variable: self.vars.names()[v].clone(),
                exponent: u64::from(x),
            })?;
        }
        Ok(e)
    }

    /// `D_m` from `L^m D_m(c x)`, both over all variables.
    fn unscale(&self, scaled: &Poly, m: usize) -> Poly {
        let terms = scaled
            .terms()
            .map(|(c, e)| {
                let x = self.grid_exponents(e);
                (
                    self.scaling.unscale(c.numer().clone(), m as u32, &x),
                    e.to_vec(),
                )
            })
            .collect();
        Poly::from_terms(scaled.vars(), terms)
    }
}

fn prepare(coefficients: &[Poly]) -> Prepared {
    let vars = coefficients
        .iter()
        .fold(VarMap::empty(), |m, a| m.union(a.vars()));
    let aligned: Vec<Poly> = coefficients
        .iter()
        .map(|a| a.with_vars(&vars).expect("union"))
        .collect();
    let used: Vec<usize> = (0..vars.len())
        .filter(|&v| aligned.iter().any(|a| a.degree(v) > 0))
        .collect();
    let halved: Vec<bool> = used
        .iter()
        .map(|&v| {
            aligned
                .iter()
                .all(|a| a.terms().all(|(_, e)| e[v] % 2 == 0))
        })
        .collect();
    let rational: Vec<Vec<(BigRational, Vec<u32>)>> = aligned
        .iter()
        .map(|a| {
            a.terms()
                .map(|(c, e)| (c.clone(), grid_exponents(&used, &halved, e)))
                .collect()
        })
        .collect();
    let all: Vec<(BigRational, Vec<u32>)> = rational.iter().flatten().cloned().collect();
    let scaling = Scaling::choose(&all, used.len());
    let terms = rational
        .into_iter()
        .map(|a| {
            a.into_iter()
                .map(|(c, x)| (scaling.integer_coefficient(&c, &x), x))
                .collect()
        })
        .collect();
    Prepared {
        vars,
        terms,
        used,
        halved,
        scaling,
    }
}

/// `a_k` reduced modulo one prime.
struct Reduced {
    terms: Vec<Vec<(u64, Vec<u32>)>>,
    p: Prime,
}

impl Reduced {
    fn new(prep: &Prepared, p: Prime) -> Reduced {
        let terms = prep
            .terms
            .iter()
            .map(|a| {
                a.iter()
                    .map(|(c, e)| (p.to_montgomery(p.reduce(c)), e.clone()))
                    .collect()
            })
            .collect();
        Reduced { terms, p }
    }

    /// `L a_k` at a point, given tables `powers[v][e] = x_v^e`; tables, coefficients and the
    /// result are in Montgomery form (one reduction per product).
    fn coefficients_at(&self, powers: &[&[u64]], out: &mut [u64]) {
        let p = self.p;
        for (o, a) in out.iter_mut().zip(&self.terms) {
            let mut sum = 0u64;
            for (c, e) in a {
                let mut t = *c;
                for (v, &k) in e.iter().enumerate() {
                    if k > 0 {
                        t = p.mul_montgomery(t, powers[v][k as usize]);
                    }
                }
                sum = p.add(sum, t);
            }
            *o = sum;
        }
    }

    /// The leading principal minors `D_1 .. D_(n-1)` of the Hurwitz matrix of `coefficients`,
    /// by the division-free Routh array (O(n^2), where elimination on the matrix is O(n^3)).
    ///
    /// Rows `R_0 = (a0, a2, ..)`, `R_1 = (a1, a3, ..)` and
    /// `R_(i+1)[j] = R_i[0] R_(i-1)[j+1] - R_(i-1)[0] R_i[j+1]`. Gaussian elimination of the
    /// Hurwitz matrix has the Routh rows as its pivot rows, so with `s_0 = s_1 = 1` and
    /// `s_(i+1) = s_(i-1) R_i[0]` (the factor row `i + 1` carries), the pivots are `R_i[0] / s_i`
    /// and `D_m = (R_1[0] .. R_m[0]) / (s_1 .. s_m)`; `normalise` divides (the caller batches the
    /// inversions).
    ///
    /// `coefficients` are in Montgomery form. Returns true when the minors in `out` are final (a
    /// zero pivot sent the point to elimination with exchanges); otherwise `out` holds the
    /// numerators and `factor[i - 1] = s_i`, both in Montgomery form.
    fn minors(
        &self,
        coefficients: &[u64],
        scratch: &mut Vec<u64>,
        factor: &mut Vec<u64>,
        out: &mut [u64],
    ) -> bool {
        let n = coefficients.len() - 1;
        let p = self.p;
        let one = p.to_montgomery(1);
        let width = n / 2 + 1;
        scratch.clear();
        scratch.resize(2 * width, 0);
        let (mut previous, mut current) = scratch.split_at_mut(width);
        for (j, &a) in coefficients.iter().enumerate() {
            if j % 2 == 0 {
                previous[j / 2] = a;
            } else {
                current[j / 2] = a;
            }
        }
        factor.clear();
        factor.resize(n, one);
        let (mut s_previous, mut s_current) = (one, one);
        let mut numerator = one;
        for i in 1..n {
            let pivot = current[0];
            numerator = p.mul_montgomery(numerator, pivot);
            out[i - 1] = numerator;
            if i == n - 1 {
                break;
            }
            if pivot == 0 {
                let plain: Vec<u64> = coefficients.iter().map(|&c| p.from_montgomery(c)).collect();
                leading_minors_by_pivoting(&plain, n, p, out);
                return true;
            }
            // R_(i+1) overwrites R_(i-1); its length shrinks by one every two rows.
            let lead = previous[0];
            let len = (n - i).div_ceil(2);
            for j in 0..len {
                previous[j] = p.mul_sub_montgomery(pivot, previous[j + 1], lead, current[j + 1]);
            }
            previous[len..].fill(0);
            std::mem::swap(&mut previous, &mut current);
            let s_next = p.mul_montgomery(s_previous, pivot);
            s_previous = s_current;
            s_current = s_next;
            factor[i] = s_current;
        }
        false
    }

    /// `(s_1 .. s_(n-1))`, the denominator of `D_(n-1)` left by `minors`, in Montgomery form.
    fn denominator(&self, factor: &[u64]) -> u64 {
        factor[..factor.len() - 1]
            .iter()
            .fold(self.p.to_montgomery(1), |acc, &f| {
                self.p.mul_montgomery(acc, f)
            })
    }

    /// `x^-1` (plain) of `x` in Montgomery form.
    fn plain_inverse(&self, x: u64) -> Option<u64> {
        // (x R)^-1 R = x^-1.
        Some(self.p.to_montgomery(self.p.inverse(x)?))
    }

    /// Divides the numerators (Montgomery form) by their denominators into plain values, given
    /// `(s_1 .. s_(n-1))^-1` (plain): `inverse` runs through `(s_1 .. s_m)^-1` for m = n-1 down
    /// to 1 (one reduction a product: the factors are in Montgomery form).
    fn normalise(&self, mut inverse: u64, factor: &[u64], out: &mut [u64]) {
        for m in (0..out.len()).rev() {
            out[m] = self.p.mul_montgomery(out[m], inverse);
            inverse = self.p.mul_montgomery(inverse, factor[m]);
        }
    }

    /// The leading minors at one point, normalised (one modular inverse).
    fn minors_at_point(
        &self,
        coefficients: &[u64],
        scratch: &mut Vec<u64>,
        factor: &mut Vec<u64>,
        out: &mut [u64],
    ) {
        if !self.minors(coefficients, scratch, factor, out) {
            let inverse = self
                .plain_inverse(self.denominator(factor))
                .expect("non-zero factors");
            self.normalise(inverse, factor, out);
        }
    }
}

/// `H[r][c] = a_{2(r+1)-(c+1)}` (0-based), row-major into `m`.
fn fill_hurwitz(a: &[u64], n: usize, m: &mut Vec<u64>) {
    m.clear();
    m.resize(n * n, 0);
    for r in 0..n {
        for c in 0..n {
            if let Some(k) = hurwitz_entry(r, c, n) {
                m[r * n + c] = a[k];
            }
        }
    }
}

/// The leading minors `D_1 .. D_(n-1)`, each by its own elimination with row exchanges.
fn leading_minors_by_pivoting(a: &[u64], n: usize, p: Prime, out: &mut [u64]) {
    let mut h = Vec::new();
    fill_hurwitz(a, n, &mut h);
    for size in 1..n {
        let mut m: Vec<u64> = (0..size * size)
            .map(|k| h[(k / size) * n + k % size])
            .collect();
        out[size - 1] = determinant(&mut m, size, p);
    }
}

/// Determinant modulo p by elimination with row exchanges.
fn determinant(m: &mut [u64], n: usize, p: Prime) -> u64 {
    let mut det = 1u64;
    for k in 0..n {
        let Some(r) = (k..n).find(|&r| m[r * n + k] != 0) else {
            return 0;
        };
        if r != k {
            for j in 0..n {
                m.swap(r * n + j, k * n + j);
            }
            det = p.sub(0, det);
        }
        let pivot = m[k * n + k];
        det = p.mul(det, pivot);
        let inverse = p.inverse(pivot).expect("non-zero");
        for i in k + 1..n {
            let f = p.mul(m[i * n + k], inverse);
            for j in k..n {
                m[i * n + j] = p.sub(m[i * n + j], p.mul(f, m[k * n + j]));
            }
        }
    }
    det
}

/// `count` residues modulo p from a linear congruential generator (deterministic, so runs repeat).
fn pseudo_random_point(state: &mut u64, count: usize, p: Prime) -> Vec<u64> {
    (0..count)
        .map(|_| {
            *state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (*state >> 1) % p.value()
        })
        .collect()
}

/// Power tables `x^0 .. x^max` for one value, in Montgomery form.
fn powers_of(x: u64, max: u32, p: Prime) -> Vec<u64> {
    let mut t = Vec::with_capacity(max as usize + 1);
    let x = p.to_montgomery(x % p.value());
    let mut v = p.to_montgomery(1);
    for _ in 0..=max {
        t.push(v);
        v = p.mul_montgomery(v, x);
    }
    t
}

/// Where the exponents of every minor in variable `axis` (of the used ones) lie: interpolate
/// along that axis with the other variables at pseudo-random values and take the progression of
/// the non-zero coefficients (lowest, highest, common step: the panel's minors are even in `p2`
/// and divisible by a power of it). A coefficient that vanishes only at the random point
/// (probability about degree / 2^62) makes the final check at a random point fail, so it is
/// never silent.
fn probe_exponents(
    prep: &Prepared,
    red: &Reduced,
    bound: usize,
    axis: usize,
    seed: u64,
) -> Result<Vec<AxisExponents>> {
    let n = prep.terms.len() - 1;
    let k = prep.used.len();
    let max_exp: Vec<u32> = (0..k).map(|v| max_exponent(prep, v)).collect();
    let p = red.p;
    let mut state = seed;
    let point = pseudo_random_point(&mut state, k, p);
    let mut values = vec![vec![0u64; bound + 1]; n - 1];
    let (mut a, mut scratch, mut factor, mut minors) =
        (vec![0u64; n + 1], Vec::new(), Vec::new(), vec![0u64; n - 1]);
    for x in 0..=bound {
        let powers: Vec<Vec<u64>> = (0..k)
            .map(|v| {
                let x = if v == axis {
                    FIRST_NODE + x as u64
                } else {
                    point[v]
                };
                powers_of(x, max_exp[v], p)
            })
            .collect();
        let views: Vec<&[u64]> = powers.iter().map(Vec::as_slice).collect();
        red.coefficients_at(&views, &mut a);
        red.minors_at_point(&a, &mut scratch, &mut factor, &mut minors);
        for (line, &value) in values.iter_mut().zip(&minors) {
            line[x] = value;
        }
    }
    let mut interpolator = GridInterpolator::new(p, FIRST_NODE);
    values
        .iter_mut()
        .map(|line| {
            interpolator.interpolate(line, &[AxisExponents::dense(bound)])?;
            Ok(AxisExponents::covering(line))
        })
        .collect()
}

/// Every minor's support: its progression of exponents in each variable (probed along that
/// axis), cut by the weighted-degree limits of the total degree and of `degree_weights`.
fn probe_supports(
    prep: &Prepared,
    red: &Reduced,
    degree_weights: &[(String, u32)],
) -> Result<Vec<Support>> {
    let n = prep.terms.len() - 1;
    let k = prep.used.len();
    let mut axes = vec![Vec::with_capacity(k); n - 1];
    for v in 0..k {
        let bound = degree_bound(prep, v, n - 1);
        let probed = probe_exponents(prep, red, bound, v, 0x9E37_79B9_7F4A_7C15 ^ v as u64)?;
        for (minor, axis) in axes.iter_mut().zip(probed) {
            minor.push(axis);
        }
    }
    // Weights over the grid variables (a halved variable's grid exponent is half its own).
    let mut weights = vec![vec![1usize; k]];
    let given: Vec<usize> = prep
        .used
        .iter()
        .zip(&prep.halved)
        .map(|(&v, &h)| {
            let name = &prep.vars.names()[v];
            let w = degree_weights
                .iter()
                .find(|(n, _)| n == name)
                .map_or(0, |&(_, w)| w as usize);
            if h {
                2 * w
            } else {
                w
            }
        })
        .collect();
    if given.iter().any(|&w| w > 0) {
        weights.push(given);
    }
    // h_k: the largest weighted degree of a_k, for each weight vector.
    let heights: Vec<Vec<usize>> = weights
        .iter()
        .map(|w| {
            prep.terms
                .iter()
                .map(|a| {
                    a.iter()
                        .map(|(_, e)| e.iter().zip(w).map(|(&x, &w)| x as usize * w).sum())
                        .max()
                        .unwrap_or(0)
                })
                .collect()
        })
        .collect();
    Ok(axes
        .into_iter()
        .enumerate()
        .map(|(m, a)| Support::new(a, m + 1, &weights, &heights))
        .collect())
}

fn max_exponent(prep: &Prepared, v: usize) -> u32 {
    prep.terms
        .iter()
        .flatten()
        .map(|(_, e)| e[v])
        .max()
        .unwrap_or(0)
}

/// An upper bound of the degree of `D_m` in variable `v`: the sum over its rows of the largest
/// degree in the row.
fn degree_bound(prep: &Prepared, v: usize, m: usize) -> usize {
    let n = prep.terms.len() - 1;
    let deg: Vec<u32> = prep
        .terms
        .iter()
        .map(|a| a.iter().map(|(_, e)| e[v]).max().unwrap_or(0))
        .collect();
    (1..=m)
        .map(|r| {
            (1..=m)
                .filter_map(|c| hurwitz_entry(r - 1, c - 1, n).map(|k| deg[k]))
                .max()
                .unwrap_or(0) as usize
        })
        .sum()
}

/// `D_1 .. D_n` of the Hurwitz matrix of `a0 .. an` by multi-modular evaluation-interpolation;
/// `Ok(None)` when the method does not apply (no variables, degree below 2): the caller then
/// uses Bareiss. A grid over `MAX_GRID_POINTS` is `Err(GridTooLarge)`.
///
/// `degree_weights` are weights of variables (others weigh 0) under which `a_k` has weighted
/// degree at most about `k` times a constant, such as the weights of a homogeneity: they bound
/// the minors' supports and so the points evaluated. Any weights give the same result (the
/// bound is computed from the coefficients); the total degree is always used as well.
///
/// ```
/// use hopf_derive::{characteristic_coefficients, hurwitz_minors, hurwitz_minors_modular};
/// use hopf_poly::PolyMatrix;
/// let a = PolyMatrix::parse_text("0, 1, 0\n0, 0, 1\n-c, -b, -a", &["lambda"]).unwrap();
/// let coefficients = characteristic_coefficients(&a).unwrap();
/// let weights = [("a".to_string(), 1), ("b".to_string(), 2), ("c".to_string(), 3)];
/// let modular = hurwitz_minors_modular(&coefficients, &weights).unwrap().unwrap();
/// assert_eq!(modular, hurwitz_minors(&coefficients).unwrap());
/// ```
pub fn hurwitz_minors_modular(
    coefficients: &[Poly],
    degree_weights: &[(String, u32)],
) -> Result<Option<Vec<Poly>>> {
    Ok(modular_minors(coefficients, degree_weights, false)?.map(|m| m.minors))
}

/// The minors of the modular route, and Liu's `a_n Delta_(n-3)` when asked for.
pub(crate) struct ModularMinors {
    /// `Delta_1 .. Delta_n`.
    pub(crate) minors: Vec<Poly>,
    /// `a_n Delta_(n-3)` (`Delta_0 = Delta_(-1) = 1`), the numerator of Liu's `omega^2`,
    /// multiplied in the integers of the scaling (no rational arithmetic).
    pub(crate) omega_numerator: Option<Poly>,
}

/// [`hurwitz_minors_modular`], with Liu's `a_n Delta_(n-3)` if `with_omega_numerator`.
pub(crate) fn modular_minors(
    coefficients: &[Poly],
    degree_weights: &[(String, u32)],
    with_omega_numerator: bool,
) -> Result<Option<ModularMinors>> {
    let n = coefficients.len() - 1;
    if n < 2 {
        return Ok(None);
    }
    let prep = prepare(coefficients);
    let k = prep.used.len();
    if k == 0 {
        return Ok(None);
    }
    let mut prime_source = primes();
    let first = prime_source.next().expect("primes below 2^62");
    let red = Reduced::new(&prep, first);
    let supports = probe_supports(&prep, &red, degree_weights)?;
    // The last node index on each axis: the most nodes any minor needs there.
    let grid: Vec<usize> = (0..k)
        .map(|v| supports.iter().map(|s| s.axes[v].count).max().unwrap_or(1) - 1)
        .collect();
    let points: u128 = grid.iter().map(|&d| d as u128 + 1).product();
    if points > MAX_GRID_POINTS as u128 {
        return Err(Error::GridTooLarge {
            points,
            limit: MAX_GRID_POINTS,
        });
    }
    // One CRT accumulator per coefficient of each minor's support (zeros included).
    let mut indices: Vec<Vec<Vec<usize>>> = supports.iter().map(Support::indices).collect();
    let mut layouts: Vec<Layout> = supports
        .par_iter()
        .zip(&indices)
        .map(|(s, i)| Layout::new(&s.dims(), i, &grid, |index| s.contains(index)))
        .collect();
    let mut crts: Vec<Vec<Crt>> = indices
        .iter()
        .map(|i| vec![Crt::default(); i.len()])
        .collect();
    let mut basis = CrtBasis::default();
    // A minor whose coefficients have all settled takes no further primes. Each prime's grid
    // and interpolations run in parallel.
    let mut open = vec![true; n - 1];
    // The first prime alone (its residues cut the supports), then as many primes at once as
    // there are threads: each prime's grid and interpolations run on one thread or several,
    // and the residues are taken in the order of the primes (a minor that settles takes none
    // of the rest of its batch, so the result does not depend on the threads).
    let mut batch = vec![first];
    let mut buffers: Vec<Vec<u64>> = Vec::new();
    while open.iter().any(|&o| o) {
        buffers.resize_with(batch.len(), Vec::new);
        let residues: Vec<Vec<Option<Vec<u64>>>> = batch
            .par_iter()
            .zip(&mut buffers)
            .map(|(&p, values)| minors_modulo(&prep, &grid, &supports, &layouts, &open, p, values))
            .collect::<Result<_>>()?;
        for (&p, residues) in batch.iter().zip(residues) {
            if !open.iter().any(|&o| o) {
                break;
            }
            if basis.len() >= MAX_PRIMES {
                return Err(Error::NotSettled {
                    primes: basis.len(),
                });
            }
            basis.push(p);
            for (m, coefficients) in residues.into_iter().enumerate() {
                if let (true, Some(coefficients)) = (open[m], coefficients) {
                    open[m] = !push_residues(&mut crts[m], coefficients, &basis);
                }
            }
        }
        if basis.len() == 1 {
            // The later primes interpolate on the lower closure of the coefficients that are
            // non-zero modulo the first one (a coefficient divisible by it at a corner of the
            // support, probability about 2^-62, makes the final check fail: never silent).
            for m in 0..n - 1 {
                (layouts[m], indices[m], crts[m]) = tightened(
                    &supports[m],
                    &layouts[m],
                    std::mem::take(&mut indices[m]),
                    std::mem::take(&mut crts[m]),
                    &grid,
                );
            }
        }
        batch = (0..rayon::current_num_threads().max(1))
            .map(|_| {
                prime_source.next().ok_or(Error::NotSettled {
                    primes: basis.len(),
                })
            })
            .collect::<Result<_>>()?;
    }
    // A prime of no residue: fresh for the check.
    let p = batch[0];
    let scaled: Vec<Poly> = crts
        .iter()
        .zip(supports.iter().zip(&indices))
        .map(|(crt, (s, i))| scaled_minor(&prep, crt, &basis, s, i))
        .collect::<Result<_>>()?;
    let mut minors: Vec<Poly> = scaled
        .iter()
        .enumerate()
        .map(|(m, p)| prep.unscale(p, m + 1))
        .collect();
    if !agrees_at_random_point(&prep, &minors, p)? {
        return Err(Error::CheckFailed);
    }
    // Delta_n = a_n Delta_(n-1) and Liu's a_n Delta_(n-3), multiplied in integers:
    // L a_n(c x) times L^m Delta_m(c x) is L^(m+1) (a_n Delta_m)(c x).
    let scaled_a_n = Poly::from_terms(
        &prep.vars,
        prep.terms[n]
            .iter()
            .map(|(c, x)| {
                Ok((
                    BigRational::from_integer(c.clone()),
                    prep.full_exponents(x)?,
                ))
            })
            .collect::<Result<Vec<_>>>()?,
    );
    let one = scaled_a_n.one();
    let times_a_n = |m: usize| -> Result<Poly> {
        let scaled_m = if m == 0 { &one } else { &scaled[m - 1] };
        Ok(prep.unscale(&scaled_a_n.checked_mul(scaled_m)?, m + 1))
    };
    minors.push(times_a_n(n - 1)?);
    let omega_numerator = match with_omega_numerator {
        true => Some(times_a_n(n.saturating_sub(3))?),
        false => None,
    };
    Ok(Some(ModularMinors {
        minors,
        omega_numerator,
    }))
}

/// Below this many coefficients a minor's CRT step stays on the calling thread (handing work to
/// the thread pool costs more than it saves).
const PARALLEL_CRT: usize = 4096;

/// Feeds one prime's residues of a minor's coefficients to their CRT accumulators; true when
/// every coefficient has settled.
fn push_residues(crts: &mut [Crt], residues: Vec<u64>, basis: &CrtBasis) -> bool {
    let push = |(crt, c): (&mut Crt, u64)| {
        crt.push(c, basis);
        crt.settled(basis)
    };
    if crts.len() < PARALLEL_CRT {
        crts.iter_mut()
            .zip(residues)
            .map(push)
            .fold(true, |a, b| a & b)
    } else {
        crts.par_iter_mut()
            .zip(residues)
            .map(push)
            .reduce(|| true, |a, b| a & b)
    }
}

/// Compares the reconstructed minors with a fresh elimination at a pseudo-random point modulo
/// another prime (a wrong degree or an unsettled coefficient shows up here).
fn agrees_at_random_point(prep: &Prepared, minors: &[Poly], p: Prime) -> Result<bool> {
    let n = prep.terms.len() - 1;
    let red = Reduced::new(prep, p);
    let k = prep.used.len();
    // A point x of the grid variables; the minors are compared at the original c x.
    let point = pseudo_random_point(&mut 0xD1B5_4A32_D192_ED03u64, k, p);
    let original: Vec<u64> = (0..k)
        .map(|v| p.mul(p.reduce(prep.scaling.variable(v)), point[v]))
        .collect();
    // Powers of the original point up to the minors' degrees, in Montgomery form.
    let mut degrees = vec![0u32; k];
    for minor in minors {
        debug_assert_eq!(minor.vars(), &prep.vars);
        for (_, e) in minor.terms() {
            for (d, x) in degrees.iter_mut().zip(prep.grid_exponents(e)) {
                *d = (*d).max(x);
            }
        }
    }
    let original_powers: Vec<Vec<u64>> = (0..k)
        .map(|v| powers_of(original[v], degrees[v], p))
        .collect();
    let eval = |poly: &Poly| -> Option<u64> {
        let mut sum = 0u64;
        for (c, e) in poly.terms() {
            let mut t = p.to_montgomery(p.reduce_ratio(c.numer(), c.denom())?);
            for (v, x) in prep.grid_exponents(e).into_iter().enumerate() {
                t = p.mul_montgomery(t, original_powers[v][x as usize]);
            }
            sum = p.add(sum, t);
        }
        Some(p.from_montgomery(sum))
    };
    let powers: Vec<Vec<u64>> = (0..k)
        .map(|v| powers_of(point[v], max_exponent(prep, v), p))
        .collect();
    let (mut a, mut scratch, mut factor, mut direct) =
        (vec![0u64; n + 1], Vec::new(), Vec::new(), vec![0u64; n - 1]);
    let views: Vec<&[u64]> = powers.iter().map(Vec::as_slice).collect();
    red.coefficients_at(&views, &mut a);
    red.minors_at_point(&a, &mut scratch, &mut factor, &mut direct);
    let scale = p.reduce(prep.scaling.overall());
    let mut scale_power = 1u64;
    for (m, minor) in minors.iter().enumerate() {
        scale_power = p.mul(scale_power, scale);
        let Some(value) = eval(minor) else {
            return Ok(false);
        };
        if p.mul(value, scale_power) != direct[m] {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Every minor at the grid points that some support in `lines` asks for, laid out
/// `[point][minor]` over the whole grid (other points left 0); the grid lines (last variable
/// running) are shared out between threads. `lines[l]` is how many points of line `l` to take.
fn grid_minors(
    prep: &Prepared,
    red: &Reduced,
    grid: &[usize],
    lines: &[usize],
    out: &mut Vec<u64>,
) {
    let n = prep.terms.len() - 1;
    let k = grid.len();
    let p = red.p;
    let max_exp: Vec<u32> = (0..k).map(|v| max_exponent(prep, v)).collect();
    let tables: Vec<Vec<Vec<u64>>> = (0..k)
        .map(|v| {
            (0..=grid[v])
                .map(|x| powers_of(FIRST_NODE + x as u64, max_exp[v], p))
                .collect()
        })
        .collect();
    let points: usize = grid.iter().map(|d| d + 1).product();
    let line_len = grid[k - 1] + 1;
    // Reused from prime to prime: every entry read is written first.
    out.resize(points * (n - 1), 0);
    out.par_chunks_mut(line_len * (n - 1))
        .enumerate()
        .filter(|(line, _)| lines[*line] > 0)
        .for_each_init(
            || LineWork::new(n, line_len, max_exp[k - 1]),
            |work, (line, out)| {
                work.minors_on_line(red, &tables, grid, line, &mut out[..lines[line] * (n - 1)])
            },
        );
}

/// Where one minor's support lies in the grid and in its own box, found once for every prime.
struct Layout {
    /// The flat grid point of each support index (in the support's order).
    points: Vec<usize>,
    /// The flat offset in the support's own box of each support index.
    offsets: Vec<usize>,
    /// The support's lines, for the interpolation.
    set: LowerSet,
    /// For each grid line (last variable running), how many of its first points the support
    /// holds (a lower set, so those points come first).
    line_lengths: Vec<usize>,
}

impl Layout {
    /// The layout of the lower set `contains` of the box `dims`, whose indices in box order
    /// are `indices`, in `grid`.
    fn new(
        dims: &[usize],
        indices: &[Vec<usize>],
        grid: &[usize],
        contains: impl Fn(&[usize]) -> bool,
    ) -> Layout {
        let flat = |index: &[usize], dims: &mut dyn Iterator<Item = usize>| {
            index
                .iter()
                .zip(dims)
                .fold(0usize, |acc, (&i, d)| acc * d + i)
        };
        let last = grid.len() - 1;
        let lines: usize = grid[..last].iter().map(|d| d + 1).product();
        let mut line_lengths = vec![0usize; lines];
        for index in indices {
            let line = flat(&index[..last], &mut grid.iter().map(|d| d + 1));
            line_lengths[line] = line_lengths[line].max(index[last] + 1);
        }
        Layout {
            points: indices
                .iter()
                .map(|i| flat(i, &mut grid.iter().map(|d| d + 1)))
                .collect(),
            offsets: indices
                .iter()
                .map(|i| flat(i, &mut dims.iter().copied()))
                .collect(),
            set: LowerSet::new(dims, contains),
            line_lengths,
        }
    }
}

/// A minor's support, `layout`, `indices` and CRT accumulators cut to the lower closure of the
/// coefficients whose residues so far are not all zero.
fn tightened(
    support: &Support,
    layout: &Layout,
    indices: Vec<Vec<usize>>,
    crts: Vec<Crt>,
    grid: &[usize],
) -> (Layout, Vec<Vec<usize>>, Vec<Crt>) {
    let dims = support.dims();
    let mut kept = vec![false; dims.iter().product()];
    for (&o, crt) in layout.offsets.iter().zip(&crts) {
        kept[o] = !crt.is_zero();
    }
    // Every index below a kept one along an axis is kept: one sweep from the top of the box
    // (a kept offset marks its lower neighbours, which come later in the sweep).
    let strides: Vec<usize> = (0..dims.len())
        .map(|v| dims[v + 1..].iter().product())
        .collect();
    for o in (0..kept.len()).rev() {
        if kept[o] {
            for (v, &stride) in strides.iter().enumerate() {
                if (o / stride) % dims[v] > 0 {
                    kept[o - stride] = true;
                }
            }
        }
    }
    let (indices, crts): (Vec<Vec<usize>>, Vec<Crt>) = indices
        .into_iter()
        .zip(crts)
        .zip(&layout.offsets)
        .filter(|(_, &o)| kept[o])
        .map(|(pair, _)| pair)
        .unzip();
    let flat = |index: &[usize]| {
        index
            .iter()
            .zip(&dims)
            .fold(0usize, |acc, (&i, &d)| acc * d + i)
    };
    let layout = Layout::new(&dims, &indices, grid, |index| {
        support.contains(index) && kept[flat(index)]
    });
    (layout, indices, crts)
}

/// For each grid line, how many of its points the supports of the `open` minors contain.
fn line_lengths(layouts: &[Layout], open: &[bool]) -> Vec<usize> {
    let mut lengths = vec![0usize; layouts[0].line_lengths.len()];
    for (layout, _) in layouts.iter().zip(open).filter(|(_, &o)| o) {
        for (l, &own) in lengths.iter_mut().zip(&layout.line_lengths) {
            *l = (*l).max(own);
        }
    }
    lengths
}

/// Buffers for the minors along one grid line.
struct LineWork {
    a: Vec<u64>,
    scratch: Vec<u64>,
    factor: Vec<u64>,
    factors: Vec<u64>,
    denominators: Vec<u64>,
    prefixes: Vec<u64>,
    finished: Vec<bool>,
    /// `line[j][e]`: the coefficient of `x_last^e` in `a_j` on the current line.
    line: Vec<Vec<u64>>,
}

impl LineWork {
    fn new(n: usize, line_len: usize, max_exp_last: u32) -> LineWork {
        LineWork {
            a: vec![0u64; n + 1],
            scratch: Vec::new(),
            factor: Vec::new(),
            factors: vec![0u64; line_len * n],
            denominators: vec![0u64; line_len],
            prefixes: vec![0u64; line_len],
            finished: vec![false; line_len],
            line: vec![vec![0u64; max_exp_last as usize + 1]; n + 1],
        }
    }

    /// The minors at the first points of grid line `line` (the other variables at the digits of
    /// `line`, last of them fastest) into `out` (`[point][minor]`, as many points as it holds):
    /// the coefficients of every
    /// `a_k` in the last variable are formed once, each point costs one dot product per `a_k`,
    /// and one inversion serves the whole line (Montgomery's trick on the denominators).
    fn minors_on_line(
        &mut self,
        red: &Reduced,
        tables: &[Vec<Vec<u64>>],
        grid: &[usize],
        line: usize,
        out: &mut [u64],
    ) {
        let n = self.a.len() - 1;
        let last = grid.len() - 1;
        let p = red.p;
        let mut index = vec![0usize; last];
        let mut rest = line;
        for v in (0..last).rev() {
            index[v] = rest % (grid[v] + 1);
            rest /= grid[v] + 1;
        }
        for (coefficients, terms) in self.line.iter_mut().zip(&red.terms) {
            // Each a_k's own degree in the last variable: its dot products are no longer.
            let degree = terms.iter().map(|(_, e)| e[last] as usize).max();
            coefficients.clear();
            coefficients.resize(degree.map_or(0, |d| d + 1), 0);
            for (c, e) in terms {
                let mut t = *c;
                for v in 0..last {
                    if e[v] > 0 {
                        t = p.mul_montgomery(t, tables[v][index[v]][e[v] as usize]);
                    }
                }
                let slot = &mut coefficients[e[last] as usize];
                *slot = p.add(*slot, t);
            }
        }
        let len = out.len() / (n - 1);
        for (x, powers) in tables[last].iter().enumerate().take(len) {
            for (value, coefficients) in self.a.iter_mut().zip(&self.line) {
                *value = p.dot_montgomery(coefficients, &powers[..coefficients.len()]);
            }
            let slot = &mut out[x * (n - 1)..(x + 1) * (n - 1)];
            let done = red.minors(&self.a, &mut self.scratch, &mut self.factor, slot);
            self.factors[x * n..(x + 1) * n].copy_from_slice(&self.factor);
            self.denominators[x] = if done {
                p.to_montgomery(1)
            } else {
                red.denominator(&self.factor)
            };
            self.finished[x] = done;
        }
        // Montgomery products of the denominators; the inverses come out plain.
        let mut running = p.to_montgomery(1);
        for (prefix, &d) in self.prefixes.iter_mut().zip(&self.denominators).take(len) {
            running = p.mul_montgomery(running, d);
            *prefix = running;
        }
        let mut inverse = red.plain_inverse(running).expect("non-zero denominators");
        for x in (0..len).rev() {
            let before = if x == 0 {
                p.to_montgomery(1)
            } else {
                self.prefixes[x - 1]
            };
            let own = p.mul_montgomery(inverse, before);
            inverse = p.mul_montgomery(inverse, self.denominators[x]);
            if !self.finished[x] {
                red.normalise(
                    own,
                    &self.factors[x * n..(x + 1) * n],
                    &mut out[x * (n - 1)..(x + 1) * (n - 1)],
                );
            }
        }
    }
}

/// The coefficients modulo `p` of every minor still `open` (at its support's indices, in
/// order), from one evaluation of the grid at the points those supports contain (into
/// `values`, reused from prime to prime).
fn minors_modulo(
    prep: &Prepared,
    grid: &[usize],
    supports: &[Support],
    layouts: &[Layout],
    open: &[bool],
    p: Prime,
    values: &mut Vec<u64>,
) -> Result<Vec<Option<Vec<u64>>>> {
    let red = Reduced::new(prep, p);
    grid_minors(prep, &red, grid, &line_lengths(layouts, open), values);
    let values = &values[..];
    let count = open.len();
    (0..count)
        .into_par_iter()
        .map_init(
            || GridInterpolator::new(p, FIRST_NODE),
            |interpolator, m| {
                open[m]
                    .then(|| {
                        let layout = &layouts[m];
                        let axes = &supports[m].axes;
                        let mut sub = vec![0u64; axes.iter().map(|a| a.count).product()];
                        for (&o, &point) in layout.offsets.iter().zip(&layout.points) {
                            sub[o] = values[point * count + m];
                        }
                        interpolator.interpolate_set(&mut sub, axes, &layout.set)?;
                        Ok(layout.offsets.iter().map(|&o| sub[o]).collect())
                    })
                    .transpose()
            },
        )
        .collect()
}

/// `L^m D_m` (integer coefficients) from the CRT values at the support's `indices`, halved
/// variables restored.
fn scaled_minor(
    prep: &Prepared,
    crts: &[Crt],
    basis: &CrtBasis,
    support: &Support,
    indices: &[Vec<usize>],
) -> Result<Poly> {
    // The values in parallel where there are many, straight into place (an indexed collect).
    let value = |crt: &Crt| (!crt.is_zero()).then(|| crt.value(basis));
    let values: Vec<Option<BigInt>> = if crts.len() < PARALLEL_CRT {
        crts.iter().map(value).collect()
    } else {
        crts.par_iter().map(value).collect()
    };
    let mut terms = Vec::new();
    for (value, index) in values.into_iter().zip(indices) {
        if let Some(c) = value {
            let e = prep.full_exponents(&support.exponents(index))?;
            terms.push((BigRational::from_integer(c), e));
        }
    }
    Ok(Poly::from_terms(&prep.vars, terms))
}
