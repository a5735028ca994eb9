//! Integer scaling of the characteristic coefficients for modular work: `L a_k(c_1 x_1, ..)` has
//! integer coefficients for an overall factor `L` and one factor `c_v` per variable, chosen prime
//! by prime so that the minors `L^m D_m(c x)` stay small; and the exact division that undoes it.
//!
//! The panel's denominators sit on the powers of p1^2 (the coupling integrals), so scaling that
//! one variable clears them and the minors carry no overall `L^m`: fewer primes are needed.

use hopf_poly::{BigInt, BigRational};
use num_integer::Integer;
use num_traits::{One, ToPrimitive, Zero};

/// Primes below this are cancelled by small exact divisions; the rest of a denominator is the
/// cofactor, folded into the overall factor and cancelled by a gcd.
const SMALL_PRIME_LIMIT: u32 = 1 << 16;

/// One small prime's share of the scaling: `q^overall` in `L` and `q^per_variable[v]` in `c_v`.
#[derive(Clone, Debug)]
struct PrimeShare {
    q: u32,
    overall: u32,
    per_variable: Vec<u32>,
}

/// The factors `L` (overall) and `c_v` (per variable).
#[derive(Clone, Debug)]
pub(crate) struct Scaling {
    shares: Vec<PrimeShare>,
    /// The part of the denominators with no prime below `SMALL_PRIME_LIMIT` (usually 1).
    cofactor: BigInt,
    /// `L`, from the shares and the cofactor.
    overall: BigInt,
    /// `c_v`, from the shares.
    variables: Vec<BigInt>,
}

impl Scaling {
    /// A scaling that makes every term `(coefficient, exponents)` integral; `variables` is the
    /// length of the exponent vectors.
    pub(crate) fn choose(terms: &[(BigRational, Vec<u32>)], variables: usize) -> Scaling {
        let mut cofactor = BigInt::one();
        // Per term: (small prime, exponent in the denominator).
        let mut needs: Vec<Vec<(u32, u32)>> = Vec::with_capacity(terms.len());
        for (c, _) in terms {
            let (factors, rest) = small_prime_factors(c.denom());
            cofactor = cofactor.lcm(&rest);
            needs.push(factors);
        }
        let mut primes: Vec<u32> = needs.iter().flatten().map(|&(q, _)| q).collect();
        primes.sort_unstable();
        primes.dedup();
        let shares = primes
            .into_iter()
            .map(|q| {
                let demands: Vec<(u32, &[u32])> = needs
                    .iter()
                    .zip(terms)
                    .filter_map(|(n, (_, e))| {
                        n.iter().find(|f| f.0 == q).map(|f| (f.1, e.as_slice()))
                    })
                    .collect();
                share_of(q, &demands, variables)
            })
            .collect::<Vec<PrimeShare>>();
        let overall = shares.iter().fold(cofactor.clone(), |l, s| {
            l * BigInt::from(s.q).pow(s.overall)
        });
        let variables = (0..variables)
            .map(|v| {
                shares.iter().fold(BigInt::one(), |c, s| {
                    c * BigInt::from(s.q).pow(s.per_variable[v])
                })
            })
            .collect();
        Scaling {
            shares,
            cofactor,
            overall,
            variables,
        }
    }

    /// `L`.
    pub(crate) fn overall(&self) -> &BigInt {
        &self.overall
    }

    /// `c_v`.
    pub(crate) fn variable(&self, v: usize) -> &BigInt {
        &self.variables[v]
    }

    /// `coefficient L prod c_v^e_v`, an integer by the choice of the scaling.
    pub(crate) fn integer_coefficient(
        &self,
        coefficient: &BigRational,
        exponents: &[u32],
    ) -> BigInt {
        let mut factor = self.overall.clone();
        for (c, &e) in self.variables.iter().zip(exponents) {
            if e > 0 {
                factor *= c.pow(e);
            }
        }
        let scaled = coefficient * BigRational::from_integer(factor);
        debug_assert!(scaled.is_integer());
        scaled.to_integer()
    }

    /// `c / (L^m prod c_v^e_v)` in lowest terms: the coefficient of `x^e` in `D_m` from that of
    /// `L^m D_m(c x)`. Small primes are cancelled by exact word divisions (no big gcd).
    pub(crate) fn unscale(&self, mut c: BigInt, m: u32, exponents: &[u32]) -> BigRational {
        let mut denominator = BigInt::one();
        for share in &self.shares {
            let total = m * share.overall
                + exponents
                    .iter()
                    .zip(&share.per_variable)
                    .map(|(&e, &x)| e * x)
                    .sum::<u32>();
            let cancelled = cancel_prime(&mut c, share.q, total);
            denominator *= BigInt::from(share.q).pow(total - cancelled);
        }
        if self.cofactor.is_one() {
            BigRational::new_raw(c, denominator)
        } else {
            BigRational::new(c, denominator * self.cofactor.pow(m))
        }
    }
}

/// The exponents of `q` in `L` and in each `c_v`, given each term's demand (the exponent of `q`
/// in its denominator) and exponents. Terms in fewer variables are met first, each by raising
/// the exponent of a variable it contains (one already scaled, else its highest power), so that
/// `L` carries only what the constant terms need.
fn share_of(q: u32, demands: &[(u32, &[u32])], variables: usize) -> PrimeShare {
    let overall = demands
        .iter()
        .filter(|(_, e)| e.iter().all(|&x| x == 0))
        .map(|&(t, _)| t)
        .max()
        .unwrap_or(0);
    let mut per_variable = vec![0u32; variables];
    let mut order: Vec<&(u32, &[u32])> = demands.iter().collect();
    order.sort_by_key(|(t, e)| (e.iter().filter(|&&x| x > 0).count(), std::cmp::Reverse(*t)));
    for &&(t, e) in &order {
        let covered: u32 = overall
            + e.iter()
                .zip(&per_variable)
                .map(|(&a, &x)| a * x)
                .sum::<u32>();
        if covered >= t {
            continue;
        }
        let Some(v) = (0..variables)
            .filter(|&v| e[v] > 0)
            .max_by_key(|&v| (per_variable[v] > 0, e[v]))
        else {
            continue; // a constant term: `overall` already meets it
        };
        per_variable[v] += (t - covered).div_ceil(e[v]);
    }
    PrimeShare {
        q,
        overall,
        per_variable,
    }
}

/// `n`'s prime factors below `SMALL_PRIME_LIMIT` with exponents, and the rest.
fn small_prime_factors(n: &BigInt) -> (Vec<(u32, u32)>, BigInt) {
    let mut rest = n.clone();
    let mut factors = Vec::new();
    let mut q = 2u32;
    while q < SMALL_PRIME_LIMIT && rest > BigInt::one() {
        let mut e = 0;
        while remainder(&rest, u64::from(q)) == 0 {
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

/// Divides `c` by `q` up to `most` times while it divides; returns how many times it did.
/// Works in chunks `q^t < 2^32` so that each step is one word division.
fn cancel_prime(c: &mut BigInt, q: u32, most: u32) -> u32 {
    if c.is_zero() {
        return most;
    }
    if q == 2 {
        // The factors of 2 are the trailing zero bits: one shift.
        let twos = c.trailing_zeros().map_or(most, |t| most.min(t as u32));
        *c >>= twos;
        return twos;
    }
    let chunk = (32.0 / f64::from(q).log2()).floor().max(1.0) as u32;
    let mut done = 0;
    while done < most {
        let t = chunk.min(most - done);
        let qt = u64::from(q).pow(t);
        let r = remainder(c, qt);
        if r == 0 {
            *c /= qt;
            done += t;
            continue;
        }
        // Fewer than t factors of q are left: find how many from the word remainder.
        let mut left = 0;
        let mut r = r;
        while r.is_multiple_of(u64::from(q)) {
            r /= u64::from(q);
            left += 1;
        }
        if left > 0 {
            *c /= u64::from(q).pow(left);
        }
        return done + left;
    }
    done
}

/// `|n| mod d`, without allocating (word divisions for `d < 2^32`, the divisors of the
/// scaling).
fn remainder(n: &BigInt, d: u64) -> u64 {
    if d < 1 << 32 {
        return n.magnitude().iter_u64_digits().rev().fold(0u64, |r, word| {
            let high = ((r << 32) | (word >> 32)) % d;
            ((high << 32) | (word & 0xFFFF_FFFF)) % d
        });
    }
    n.magnitude()
        .iter_u64_digits()
        .rev()
        .fold(0u128, |r, digit| {
            ((r << 64) | u128::from(digit)) % u128::from(d)
        })
        .to_u64()
        .expect("below d")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ratio(n: i64, d: i64) -> BigRational {
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }

    #[test]
    fn denominators_on_one_variable_scale_that_variable() {
        // 1 + x/45 + x^2/2025 + y: c_x = 45, L = 1.
        let terms = vec![
            (ratio(1, 1), vec![0, 0]),
            (ratio(1, 45), vec![1, 0]),
            (ratio(1, 2025), vec![2, 0]),
            (ratio(1, 1), vec![0, 1]),
        ];
        let s = Scaling::choose(&terms, 2);
        assert_eq!(*s.overall(), BigInt::one());
        assert_eq!(*s.variable(0), BigInt::from(45));
        assert_eq!(*s.variable(1), BigInt::one());
        for (c, e) in &terms {
            let n = s.integer_coefficient(c, e);
            assert_eq!(s.unscale(n, 1, e), *c);
        }
    }

    #[test]
    fn unscaling_cancels_to_lowest_terms() {
        let terms = vec![(ratio(3, 7), vec![0]), (ratio(5, 9), vec![1])];
        let s = Scaling::choose(&terms, 1);
        assert_eq!(*s.overall(), BigInt::from(7));
        assert_eq!(*s.variable(0), BigInt::from(9));
        // 2 * 7^2 * 9 / (7^2 9^1) = 2; 5 / (7^2 9^2) stays as it is.
        assert_eq!(s.unscale(BigInt::from(2 * 49 * 9), 2, &[1]), ratio(2, 1));
        assert_eq!(s.unscale(BigInt::from(5), 2, &[2]), ratio(5, 49 * 81));
    }

    #[test]
    fn large_prime_denominators_go_to_the_cofactor() {
        let big = 1_000_003i64; // prime, above the small-prime limit
        let terms = vec![(ratio(1, big), vec![1])];
        let s = Scaling::choose(&terms, 1);
        assert_eq!(*s.overall(), BigInt::from(big));
        assert_eq!(s.unscale(BigInt::from(big), 1, &[1]), ratio(1, 1));
    }

    #[test]
    fn factors_of_two_cancel_up_to_the_limit_and_keep_the_sign() {
        // -96 = -3 * 2^5 and 96 = 12 * 2^3: worked by hand.
        let mut c = BigInt::from(-96);
        assert_eq!(cancel_prime(&mut c, 2, 10), 5);
        assert_eq!(c, BigInt::from(-3));
        let mut c = BigInt::from(96);
        assert_eq!(cancel_prime(&mut c, 2, 3), 3);
        assert_eq!(c, BigInt::from(12));
    }

    #[test]
    fn word_remainders_match_big_integer_ones() {
        let n: BigInt = BigInt::from(3u64).pow(100) * 7 + 5;
        for d in [2u64, 3, 7, 1_000_003, u64::MAX] {
            assert_eq!(BigInt::from(remainder(&n, d)), &n % BigInt::from(d));
        }
    }
}
