//! The resultant of two polynomials in two variables by evaluation and interpolation modulo
//! word-sized primes: as many primes as a Hadamard bound on the coefficients needs, so the
//! result is exact (no probabilistic stopping rule).

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

use crate::coeff;
use crate::modular::{primes, Crt, CrtBasis, Prime};
use crate::poly::Poly;

/// A polynomial in `y` (rows) with coefficients in `x` (columns), integers.
type Grid = Vec<Vec<BigInt>>;

/// `Res_y(a, b)` for `a`, `b` over one map in which only variables `y` and `x` occur (`x`
/// may be `None` when only `y` does), both of positive degree in `y`.
pub(crate) fn bivariate_resultant(a: &Poly, b: &Poly, y: usize, x: Option<usize>) -> Poly {
    let (ga, scale_a) = integer_grid(a, y, x);
    let (gb, scale_b) = integer_grid(b, y, x);
    let (m, n) = (ga.len() - 1, gb.len() - 1);
    let width = |g: &Grid| g.iter().map(Vec::len).max().unwrap_or(1) - 1;
    let degree = width(&ga) * n + width(&gb) * m;
    let bits = coefficient_bits(&ga, n) + coefficient_bits(&gb, m) + 2;
    let mut basis = CrtBasis::default();
    let mut digits = vec![Crt::default(); degree + 1];
    let mut covered = 0.0;
    for p in primes() {
        if covered > bits as f64 {
            break;
        }
        let Some(values) = resultant_mod(&ga, &gb, degree, p) else {
            continue;
        };
        basis.push(p);
        for (d, v) in digits.iter_mut().zip(values) {
            d.push(v, &basis);
        }
        covered += (p.value() as f64).log2();
    }
    // Res(a_int / sa, b_int / sb) = Res(a_int, b_int) / (sa^n sb^m).
    let denominator = num_traits::pow::pow(scale_a, n) * num_traits::pow::pow(scale_b, m);
    let terms = digits
        .iter()
        .enumerate()
        .map(|(k, d)| {
            let mut e = vec![0u16; a.nvars()];
            if let Some(x) = x {
                e[x] = u16::try_from(k).expect("the degree bound fits the exponents");
            }
            (BigRational::new(d.value(&basis), denominator.clone()), e)
        })
        .collect();
    Poly::from_terms(a.vars(), terms)
}

/// `p` times the lcm of its denominators as a grid, and that lcm.
fn integer_grid(p: &Poly, y: usize, x: Option<usize>) -> (Grid, BigInt) {
    let scale = coeff::denominator_lcm(p.coefficients().iter());
    let mut grid: Grid = vec![Vec::new(); p.degree(y) as usize + 1];
    for (c, e) in p.terms() {
        let row = &mut grid[e[y] as usize];
        let col = x.map_or(0, |x| e[x] as usize);
        if row.len() <= col {
            row.resize(col + 1, BigInt::zero());
        }
        row[col] = c.numer() * (&scale / c.denom());
    }
    (grid, scale)
}

/// Bits of a bound on `sup_(|x| = 1) |row|^rows` for the Sylvester rows of this polynomial:
/// the row's 2-norm is at most `sqrt(sum_k ||a_k||_1^2)` on the unit circle (Hadamard), and a
/// coefficient of the resultant is at most the product's supremum there (Cauchy).
fn coefficient_bits(g: &Grid, rows: usize) -> u64 {
    let squares: BigInt = g
        .iter()
        .map(|row| {
            let norm: BigInt = row.iter().map(Signed::abs).sum();
            &norm * &norm
        })
        .sum();
    (squares.bits() / 2 + 1) * rows as u64
}

/// The resultant's coefficients in `x` modulo `p`, from `degree + 1` nodes where neither
/// leading coefficient vanishes; `None` when `p` divides a leading coefficient's every value
/// at the nodes tried.
fn resultant_mod(a: &Grid, b: &Grid, degree: usize, p: Prime) -> Option<Vec<u64>> {
    let reduce = |g: &Grid| -> Vec<Vec<u64>> {
        g.iter()
            .map(|row| row.iter().map(|c| p.reduce(c)).collect())
            .collect()
    };
    let (a, b) = (reduce(a), reduce(b));
    let mut nodes = Vec::with_capacity(degree + 1);
    let mut values = Vec::with_capacity(degree + 1);
    let mut node = 0u64;
    while nodes.len() <= degree {
        if node > 4 * degree as u64 + 16 {
            return None;
        }
        let at =
            |g: &[Vec<u64>]| -> Vec<u64> { g.iter().map(|row| horner(row, node, p)).collect() };
        let (ya, yb) = (at(&a), at(&b));
        if ya[ya.len() - 1] != 0 && yb[yb.len() - 1] != 0 {
            nodes.push(node);
            values.push(univariate_resultant(ya, yb, p));
        }
        node += 1;
    }
    Some(interpolate(&nodes, &values, p))
}

fn horner(c: &[u64], x: u64, p: Prime) -> u64 {
    c.iter().rev().fold(0, |acc, &k| p.add(p.mul(acc, x), k))
}

/// `Res(a, b)` modulo `p` for non-zero leading coefficients, by Euclid's algorithm with
/// `Res(a, b) = (-1)^(deg a deg b) lc(b)^(deg a - deg r) Res(b, r)`, `r = a mod b`.
fn univariate_resultant(mut a: Vec<u64>, mut b: Vec<u64>, p: Prime) -> u64 {
    let mut result = 1u64;
    loop {
        let (da, db) = (a.len() - 1, b.len() - 1);
        if db == 0 {
            return p.mul(result, p.pow(b[0], da as u64));
        }
        let r = remainder(&a, &b, p);
        if r.is_empty() {
            return 0;
        }
        let dr = r.len() - 1;
        result = p.mul(result, p.pow(b[db], (da - dr) as u64));
        if (da * db).is_odd() {
            result = p.sub(0, result);
        }
        a = b;
        b = r;
    }
}

/// `a mod b` modulo `p`, trimmed (empty for zero); `b`'s leading coefficient is not zero.
pub(crate) fn remainder(a: &[u64], b: &[u64], p: Prime) -> Vec<u64> {
    let mut r = a.to_vec();
    let inverse = p
        .inverse(b[b.len() - 1])
        .expect("non-zero leading coefficient");
    while r.len() >= b.len() {
        let top = p.mul(r[r.len() - 1], inverse);
        let shift = r.len() - b.len();
        for (k, &bk) in b.iter().enumerate() {
            r[shift + k] = p.sub(r[shift + k], p.mul(top, bk));
        }
        r.pop();
    }
    while r.last() == Some(&0) {
        r.pop();
    }
    r
}

/// The coefficients (ascending) of the polynomial of degree below `nodes.len()` through the
/// points at increasing integer `nodes` (below `p`), by Newton's divided differences.
fn interpolate(nodes: &[u64], values: &[u64], p: Prime) -> Vec<u64> {
    let k = nodes.len();
    // The nodes are increasing small integers: their differences' inverses from one table
    // (inv[m] = -(p / m) inv[p mod m]).
    let largest = nodes[k - 1];
    let mut inverse = vec![0u64, 1u64];
    for m in 2..=largest.max(1) {
        let back = inverse[(p.value() % m) as usize];
        inverse.push(p.sub(0, p.mul(p.value() / m, back)));
    }
    let mut d = values.to_vec();
    for j in 1..k {
        for i in (j..k).rev() {
            let step = inverse[(nodes[i] - nodes[i - j]) as usize];
            d[i] = p.mul(p.sub(d[i], d[i - 1]), step);
        }
    }
    // Horner on the Newton form: c = d_(k-1); c = c (x - x_i) + d_i.
    let mut c = vec![0u64; k];
    for i in (0..k).rev() {
        // c <- c * (x - nodes[i]) + d[i]
        for t in (1..k).rev() {
            c[t] = p.sub(c[t - 1], p.mul(c[t], nodes[i]));
        }
        c[0] = p.add(p.sub(0, p.mul(c[0], nodes[i])), d[i]);
    }
    c
}
