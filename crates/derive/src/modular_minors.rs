//! Hurwitz minors by multi-modular evaluation and interpolation: for each word-sized prime, the
//! Hurwitz matrix is evaluated on a grid of integer points, its leading principal minors come
//! from Gaussian elimination modulo the prime, and each minor is interpolated densely; the
//! primes are combined by the Chinese remainder theorem until every coefficient is settled.
//! Variables that occur only with even exponents are replaced by their squares first.
//! The Bareiss pass (`hurwitz_minors`) is the oracle this is tested against.

use hopf_poly::modular::{interpolate_grid, primes, Crt, CrtBasis, Prime};
use hopf_poly::{BigInt, BigRational, Poly, VarMap};
use num_traits::{One, Zero};

use crate::error::{Error, Result};
use crate::hurwitz::hurwitz_entry;

/// Largest evaluation grid (points) before the method declines.
pub const MAX_GRID_POINTS: usize = 4_000_000;

/// The characteristic coefficients prepared for modular evaluation: integer coefficients (scaled
/// by `scale`), the variables that occur, and which of them were halved (even exponents).
struct Prepared {
    vars: VarMap,
    /// For each `a_k`: terms `(integer coefficient, exponents over `used`)`.
    terms: Vec<Vec<(BigInt, Vec<u32>)>>,
    /// Indices (into `vars`) of the variables that occur.
    used: Vec<usize>,
    /// Whether each used variable occurs only with even exponents (then halved).
    halved: Vec<bool>,
    /// `L`: the lcm of the denominators; the Hurwitz matrix is scaled by it.
    scale: BigInt,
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
    let scale = aligned
        .iter()
        .flat_map(|a| a.coefficients().iter())
        .fold(BigInt::one(), |l, c| {
            num_integer::Integer::lcm(&l, c.denom())
        });
    let terms = aligned
        .iter()
        .map(|a| {
            a.terms()
                .map(|(c, e)| {
                    let n = (c * BigRational::from_integer(scale.clone())).to_integer();
                    let ex = used
                        .iter()
                        .zip(&halved)
                        .map(|(&v, &h)| {
                            if h {
                                u32::from(e[v]) / 2
                            } else {
                                u32::from(e[v])
                            }
                        })
                        .collect();
                    (n, ex)
                })
                .collect()
        })
        .collect();
    Prepared {
        vars,
        terms,
        used,
        halved,
        scale,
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

    /// The leading principal minors `D_1 .. D_(n-1)` of the Hurwitz matrix of `coefficients`.
    ///
    /// Division-free elimination: row `i` becomes `pivot_k row_i - m_ik row_k`, which multiplies
    /// every leading minor containing row `i` by `pivot_k`; so `D_m = (u_1 .. u_m) / (s_1 .. s_m)`
    /// with `u` the diagonal and `s_i` the product of the factors row `i` received; `normalise`
    /// divides (the caller batches the inversions).
    ///
    /// `coefficients` are in Montgomery form. Returns true when the minors in `out` are final (a
    /// zero pivot sent the point to elimination with exchanges); otherwise `out` holds the
    /// numerators and `factor` the row factors.
    fn minors(
        &self,
        coefficients: &[u64],
        scratch: &mut Vec<u64>,
        factor: &mut Vec<u64>,
        out: &mut [u64],
    ) -> bool {
        let n = coefficients.len() - 1;
        let p = self.p;
        fill_hurwitz(coefficients, n, scratch);
        factor.clear();
        factor.resize(n, p.to_montgomery(1));
        for k in 0..n - 1 {
            let pivot = scratch[k * n + k];
            if pivot == 0 {
                let plain: Vec<u64> = coefficients.iter().map(|&c| p.from_montgomery(c)).collect();
                leading_minors_by_pivoting(&plain, n, p, 0, out);
                return true;
            }
            for i in k + 1..n {
                let m = scratch[i * n + k];
                if m == 0 {
                    continue;
                }
                factor[i] = p.mul_montgomery(factor[i], pivot);
                let (top, bottom) = scratch.split_at_mut(i * n);
                // Row k of a Hurwitz matrix has no entries past column 2k+1 (0-based), and
                // elimination keeps it so: past there row i is only scaled by the pivot.
                let end = (2 * k + 2).min(n);
                let row_k = &top[k * n + k + 1..k * n + end];
                let row_i = &mut bottom[k + 1..n];
                let (band, tail) = row_i.split_at_mut(end - k - 1);
                for (x, &y) in band.iter_mut().zip(row_k) {
                    *x = p.sub(p.mul_montgomery(pivot, *x), p.mul_montgomery(m, y));
                }
                for x in tail.iter_mut().filter(|x| **x != 0) {
                    *x = p.mul_montgomery(pivot, *x);
                }
                scratch[i * n + k] = 0;
            }
        }
        // D_m = (u_1 .. u_m) / (s_1 .. s_m): numerators into `out`, the factors s_i (plain
        // form) stay in `factor` for `normalise`.
        for f in factor.iter_mut() {
            *f = p.from_montgomery(*f);
        }
        let mut numerator = 1u64;
        for (m, o) in out.iter_mut().enumerate() {
            numerator = p.mul(numerator, p.from_montgomery(scratch[m * n + m]));
            *o = numerator;
        }
        false
    }

    /// `(s_1 .. s_(n-1))`, the denominator of `D_(n-1)` left by `minors`.
    fn denominator(&self, factor: &[u64]) -> u64 {
        factor[..factor.len() - 1]
            .iter()
            .fold(1u64, |acc, &f| self.p.mul(acc, f))
    }

    /// Divides the numerators by their denominators, given `(s_1 .. s_(n-1))^-1`: `inverse`
    /// runs through `(s_1 .. s_m)^-1` for m = n-1 down to 1.
    fn normalise(&self, mut inverse: u64, factor: &[u64], out: &mut [u64]) {
        for m in (0..out.len()).rev() {
            out[m] = self.p.mul(out[m], inverse);
            inverse = self.p.mul(inverse, factor[m]);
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
                .p
                .inverse(self.denominator(factor))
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

/// Leading minors from `first` on, each by its own elimination with row exchanges.
fn leading_minors_by_pivoting(a: &[u64], n: usize, p: Prime, first: usize, out: &mut [u64]) {
    let mut h = Vec::new();
    fill_hurwitz(a, n, &mut h);
    for size in first + 1..n {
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

/// The degree of every minor in variable `axis` (of the used ones): interpolate along that axis
/// with the other variables at pseudo-random values. A wrong degree (probability about
/// degree / 2^62) makes the final check at a random point fail, so it is never silent.
fn probe_degrees(
    prep: &Prepared,
    red: &Reduced,
    bound: usize,
    axis: usize,
    seed: u64,
) -> Vec<usize> {
    let n = prep.terms.len() - 1;
    let k = prep.used.len();
    let max_exp: Vec<u32> = (0..k).map(|v| max_exponent(prep, v)).collect();
    let p = red.p;
    let mut degrees = vec![0usize; n - 1];
    let mut state = seed;
    {
        let point = pseudo_random_point(&mut state, k, p);
        let mut values = vec![vec![0u64; bound + 1]; n - 1];
        let (mut a, mut scratch, mut factor, mut minors) =
            (vec![0u64; n + 1], Vec::new(), Vec::new(), vec![0u64; n - 1]);
        for x in 0..=bound {
            let powers: Vec<Vec<u64>> = (0..k)
                .map(|v| powers_of(if v == axis { x as u64 } else { point[v] }, max_exp[v], p))
                .collect();
            let views: Vec<&[u64]> = powers.iter().map(Vec::as_slice).collect();
            red.coefficients_at(&views, &mut a);
            red.minors_at_point(&a, &mut scratch, &mut factor, &mut minors);
            for (line, &value) in values.iter_mut().zip(&minors) {
                line[x] = value;
            }
        }
        for m in 0..n - 1 {
            interpolate_grid(&mut values[m], &[bound], p);
            let d = values[m].iter().rposition(|&c| c != 0).unwrap_or(0);
            degrees[m] = degrees[m].max(d);
        }
    }
    degrees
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
/// `Ok(None)` when the method does not apply (no variables, degree below 2, or a grid over
/// `MAX_GRID_POINTS`): the caller then uses Bareiss.
pub fn hurwitz_minors_modular(coefficients: &[Poly]) -> Result<Option<Vec<Poly>>> {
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
    // Exact degrees of every minor in every variable.
    let mut degrees = vec![vec![0usize; k]; n - 1];
    for v in 0..k {
        let bound = degree_bound(&prep, v, n - 1);
        let d = probe_degrees(&prep, &red, bound, v, 0x9E37_79B9_7F4A_7C15 ^ v as u64);
        for (minor, &degree) in degrees.iter_mut().zip(&d) {
            minor[v] = degree;
        }
    }
    let grid: Vec<usize> = (0..k)
        .map(|v| degrees.iter().map(|d| d[v]).max().unwrap_or(0))
        .collect();
    let points: usize = grid.iter().map(|d| d + 1).product();
    if points > MAX_GRID_POINTS {
        return Ok(None);
    }
    // One CRT accumulator per coefficient of each minor's degree box (zeros included).
    let mut crts: Vec<Vec<Crt>> = degrees
        .iter()
        .map(|d| vec![Crt::default(); d.iter().map(|x| x + 1).product()])
        .collect();
    let mut p = first;
    let mut basis = CrtBasis::default();
    // A minor whose coefficients have all settled takes no further primes.
    let mut open = vec![true; n - 1];
    for round in 0.. {
        basis.push(p);
        let red = Reduced::new(&prep, p);
        let values = grid_minors(&prep, &red, &grid);
        for m in 0..n - 1 {
            if !open[m] {
                continue;
            }
            let coefficients = interpolate_minor(&values, m, n - 1, &grid, &degrees[m], p);
            for (crt, c) in crts[m].iter_mut().zip(coefficients) {
                crt.push(c, &basis);
            }
            open[m] = !crts[m].iter().all(|c| c.settled(&basis));
        }
        if open.iter().all(|o| !o) {
            break;
        }
        if round > 200 {
            return Err(Error::Unsolvable(
                "multi-modular reconstruction did not settle".into(),
            ));
        }
        p = prime_source
            .next()
            .ok_or_else(|| Error::Unsolvable("ran out of primes".into()))?;
    }
    let scaled: Vec<Poly> = crts
        .iter()
        .zip(&degrees)
        .map(|(crt, d)| scaled_minor(&prep, crt, &basis, d))
        .collect::<Result<_>>()?;
    let (factors, cofactor) = small_prime_factors(&prep.scale);
    let unscale = |p: &Poly, m: usize| -> Poly {
        let cofactor_power = num_traits::pow::pow(cofactor.clone(), m);
        let terms = p
            .terms()
            .map(|(c, e)| {
                (
                    divide_by_scale(c.numer().clone(), &factors, m, &cofactor_power),
                    e.to_vec(),
                )
            })
            .collect();
        Poly::from_terms(p.vars(), terms)
    };
    let mut minors: Vec<Poly> = scaled
        .iter()
        .enumerate()
        .map(|(m, p)| unscale(p, m + 1))
        .collect();
    let check = prime_source
        .next()
        .ok_or_else(|| Error::Unsolvable("ran out of primes".into()))?;
    if !agrees_at_random_point(&prep, &minors, check)? {
        return Err(Error::Unsolvable(
            "the multi-modular minors failed their check at a random point".into(),
        ));
    }
    // Delta_n = a_n Delta_(n-1), multiplied in integers (L a_n times L^(n-1) Delta_(n-1)).
    let scaled_a_n = coefficients[n]
        .with_vars(&prep.vars)?
        .scale(&BigRational::from_integer(prep.scale.clone()));
    minors.push(unscale(&scaled_a_n.checked_mul(&scaled[n - 2])?, n));
    Ok(Some(minors))
}

/// Compares the reconstructed minors with a fresh elimination at a pseudo-random point modulo
/// another prime (a wrong degree or an unsettled coefficient shows up here).
fn agrees_at_random_point(prep: &Prepared, minors: &[Poly], p: Prime) -> Result<bool> {
    let n = prep.terms.len() - 1;
    let red = Reduced::new(prep, p);
    let vars = &prep.vars;
    // Values of the original variables; a halved variable's square is what the grid used.
    let values = pseudo_random_point(&mut 0xD1B5_4A32_D192_ED03u64, vars.len(), p);
    let eval = |poly: &Poly| -> Option<u64> {
        let mut sum = 0u64;
        for (c, e) in poly.with_vars(vars).ok()?.terms() {
            let mut t = p.reduce_ratio(c.numer(), c.denom())?;
            for (v, &k) in e.iter().enumerate() {
                t = p.mul(t, p.pow(values[v], u64::from(k)));
            }
            sum = p.add(sum, t);
        }
        Some(sum)
    };
    let k = prep.used.len();
    let max_exp: Vec<u32> = (0..k).map(|v| max_exponent(prep, v)).collect();
    let powers: Vec<Vec<u64>> = prep
        .used
        .iter()
        .zip(&prep.halved)
        .enumerate()
        .map(|(i, (&v, &h))| {
            powers_of(
                if h {
                    p.mul(values[v], values[v])
                } else {
                    values[v]
                },
                max_exp[i],
                p,
            )
        })
        .collect();
    let (mut a, mut scratch, mut factor, mut direct) =
        (vec![0u64; n + 1], Vec::new(), Vec::new(), vec![0u64; n - 1]);
    let views: Vec<&[u64]> = powers.iter().map(Vec::as_slice).collect();
    red.coefficients_at(&views, &mut a);
    red.minors_at_point(&a, &mut scratch, &mut factor, &mut direct);
    let scale = p.reduce(&prep.scale);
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

/// Every minor at every grid point, laid out `[point][minor]`.
///
/// The last variable is the fastest: for each line of the grid the coefficients of every `a_k`
/// in that variable are formed once, then each point costs one Horner-like sum per `a_k`.
fn grid_minors(prep: &Prepared, red: &Reduced, grid: &[usize]) -> Vec<u64> {
    let n = prep.terms.len() - 1;
    let k = grid.len();
    let last = k - 1;
    let p = red.p;
    let max_exp: Vec<u32> = (0..k).map(|v| max_exponent(prep, v)).collect();
    let tables: Vec<Vec<Vec<u64>>> = (0..k)
        .map(|v| {
            (0..=grid[v])
                .map(|x| powers_of(x as u64, max_exp[v], p))
                .collect()
        })
        .collect();
    let points: usize = grid.iter().map(|d| d + 1).product();
    let line_len = grid[last] + 1;
    let mut out = vec![0u64; points * (n - 1)];
    let (mut a, mut scratch, mut factor) = (vec![0u64; n + 1], Vec::new(), Vec::new());
    let (mut factors, mut denominators) = (vec![0u64; line_len * n], vec![0u64; line_len]);
    let (mut prefixes, mut finished) = (vec![0u64; line_len], vec![false; line_len]);
    // line[j][e]: coefficient of x_last^e in a_j on the current line.
    let mut line = vec![vec![0u64; max_exp[last] as usize + 1]; n + 1];
    let mut index = vec![0usize; last];
    for line_start in (0..points).step_by(line_len) {
        for (coefficients, terms) in line.iter_mut().zip(&red.terms) {
            coefficients.fill(0);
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
        // Unnormalised minors along the line, then one inversion for the whole line
        // (Montgomery's trick on the denominators).
        for (x, powers) in tables[last].iter().enumerate() {
            for (value, coefficients) in a.iter_mut().zip(&line) {
                *value = coefficients.iter().zip(powers).fold(0u64, |acc, (&c, &w)| {
                    if c == 0 {
                        acc
                    } else {
                        p.add(acc, p.mul_montgomery(c, w))
                    }
                });
            }
            let point = line_start + x;
            let slot = &mut out[point * (n - 1)..(point + 1) * (n - 1)];
            let done = red.minors(&a, &mut scratch, &mut factor, slot);
            factors[x * n..(x + 1) * n].copy_from_slice(&factor);
            denominators[x] = if done { 1 } else { red.denominator(&factor) };
            finished[x] = done;
        }
        let mut running = 1u64;
        for (prefix, &d) in prefixes.iter_mut().zip(&denominators) {
            running = p.mul(running, d);
            *prefix = running;
        }
        let mut inverse = p.inverse(running).expect("non-zero denominators");
        for x in (0..line_len).rev() {
            let before = if x == 0 { 1 } else { prefixes[x - 1] };
            let own = p.mul(inverse, before);
            inverse = p.mul(inverse, denominators[x]);
            if !finished[x] {
                let point = line_start + x;
                red.normalise(
                    own,
                    &factors[x * n..(x + 1) * n],
                    &mut out[point * (n - 1)..(point + 1) * (n - 1)],
                );
            }
        }
        // Next line, the last of the other variables fastest.
        for v in (0..last).rev() {
            index[v] += 1;
            if index[v] <= grid[v] {
                break;
            }
            index[v] = 0;
        }
    }
    out
}

/// Interpolates minor `m` on its own degree box (a corner of the grid); returns its dense
/// coefficients modulo p in box order (last variable fastest).
fn interpolate_minor(
    values: &[u64],
    m: usize,
    count: usize,
    grid: &[usize],
    degrees: &[usize],
    p: Prime,
) -> Vec<u64> {
    let k = grid.len();
    let dims: Vec<usize> = degrees.iter().map(|d| d + 1).collect();
    let size: usize = dims.iter().product();
    let mut sub = vec![0u64; size];
    let mut index = vec![0usize; k];
    for slot in sub.iter_mut() {
        let mut flat = 0usize;
        for v in 0..k {
            flat = flat * (grid[v] + 1) + index[v];
        }
        *slot = values[flat * count + m];
        for v in (0..k).rev() {
            index[v] += 1;
            if index[v] < dims[v] {
                break;
            }
            index[v] = 0;
        }
    }
    interpolate_grid(&mut sub, degrees, p);
    sub
}

/// `L^m D_m` (integer coefficients) from the CRT values, halved variables restored.
fn scaled_minor(
    prep: &Prepared,
    crts: &[Crt],
    basis: &CrtBasis,
    degrees: &[usize],
) -> Result<Poly> {
    let nv = prep.vars.len();
    let k = degrees.len();
    let mut terms = Vec::new();
    let mut index = vec![0u32; k];
    for crt in crts {
        if !crt.is_zero() {
            let c = crt.value(basis);
            let mut e = vec![0u16; nv];
            for ((&v, &h), &x) in prep.used.iter().zip(&prep.halved).zip(&index) {
                let x = if h { 2 * x } else { x };
                e[v] = u16::try_from(x).map_err(|_| hopf_poly::Error::ExponentOverflow {
                    variable: prep.vars.names()[v].clone(),
                    exponent: u64::from(x),
                })?;
            }
            terms.push((BigRational::from_integer(c), e));
        }
        for v in (0..k).rev() {
            index[v] += 1;
            if (index[v] as usize) <= degrees[v] {
                break;
            }
            index[v] = 0;
        }
    }
    Ok(Poly::from_terms(&prep.vars, terms))
}

/// `n`'s prime factors below 2^16 with exponents, and the rest.
fn small_prime_factors(n: &BigInt) -> (Vec<(u32, usize)>, BigInt) {
    let mut rest = n.clone();
    let mut factors = Vec::new();
    let mut q = 2u32;
    while q < 1 << 16 && rest > BigInt::one() {
        let mut e = 0;
        while (&rest % q).is_zero() {
            rest /= q;
            e += 1;
        }
        if e > 0 {
            factors.push((q, e));
        }
        q += if q == 2 { 1 } else { 2 };
    }
    (factors, rest)
}

/// `c / L^m` in lowest terms, cancelling L's small primes by exact small divisions (no big gcd);
/// a large cofactor of L, if any, is cancelled by `BigRational`'s gcd.
fn divide_by_scale(
    mut c: BigInt,
    factors: &[(u32, usize)],
    m: usize,
    cofactor_power: &BigInt,
) -> BigRational {
    let mut denominator = BigInt::one();
    for &(q, e) in factors {
        let mut remaining = e * m;
        // Divide by q^t for the largest t with q^t < 2^32 while it divides, then one q at a time.
        let chunk = (32.0 / f64::from(q).log2()).floor().max(1.0) as usize;
        let q_chunk = u64::from(q).pow(chunk as u32);
        while remaining >= chunk && (&c % q_chunk).is_zero() {
            c /= q_chunk;
            remaining -= chunk;
        }
        while remaining > 0 && (&c % q).is_zero() {
            c /= q;
            remaining -= 1;
        }
        denominator *= num_traits::pow::pow(BigInt::from(q), remaining);
    }
    if cofactor_power.is_one() {
        BigRational::new_raw(c, denominator)
    } else {
        BigRational::new(c, denominator * cofactor_power)
    }
}
