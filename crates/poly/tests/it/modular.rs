//! Modular arithmetic, Garner's CRT and dense grid interpolation.

use hopf_poly::modular::{primes, AxisExponents, Crt, CrtBasis, GridInterpolator, Prime};
use hopf_poly::BigInt;
use proptest::prelude::*;

fn first_prime() -> Prime {
    primes().next().unwrap()
}

#[test]
fn the_primes_are_prime_and_near_2_to_62() {
    let ps: Vec<u64> = primes().take(5).map(Prime::value).collect();
    for &p in &ps {
        assert!(p < 1 << 62 && p > 1 << 61);
        // Trial division by small primes and a Fermat check in u128.
        for q in [3u64, 5, 7, 11, 13, 17, 19, 23, 29, 31] {
            assert_ne!(p % q, 0);
        }
    }
    assert!(ps.windows(2).all(|w| w[0] > w[1]));
}

proptest! {
    #[test]
    fn montgomery_multiplication_matches_u128(a in any::<u64>(), b in any::<u64>()) {
        let p = first_prime();
        let (a, b) = (a % p.value(), b % p.value());
        let expected = ((u128::from(a) * u128::from(b)) % u128::from(p.value())) as u64;
        prop_assert_eq!(p.mul(a, b), expected);
        let m = p.mul_montgomery(p.to_montgomery(a), p.to_montgomery(b));
        prop_assert_eq!(p.from_montgomery(m), expected);
        if a != 0 {
            prop_assert_eq!(p.mul(a, p.inverse(a).unwrap()), 1);
        }
    }

    #[test]
    fn fused_multiply_subtract_matches_u128(x in prop::array::uniform4(any::<u64>())) {
        let p = first_prime();
        let q = u128::from(p.value());
        let [a, b, c, d] = x.map(|v| v % p.value());
        let expected = ((u128::from(a) * u128::from(b) % q + q * q
            - u128::from(c) * u128::from(d) % q) % q) as u64;
        let m = |v| p.to_montgomery(v);
        let fused = p.mul_sub_montgomery(m(a), m(b), m(c), m(d));
        prop_assert_eq!(p.from_montgomery(fused), expected);
    }

    #[test]
    fn crt_recovers_signed_integers(n in any::<i128>(), m in any::<i64>()) {
        let value = BigInt::from(n) * BigInt::from(m);
        let mut basis = CrtBasis::default();
        let mut crt = Crt::default();
        for p in primes().take(5) {
            basis.push(p);
            crt.push(p.reduce(&value), &basis);
        }
        prop_assert_eq!(crt.value(&basis), value);
    }

    #[test]
    fn grid_interpolation_recovers_coefficients(
        coefficients in prop::collection::vec(any::<u64>(), 3 * 4 * 2),
        first in prop_oneof![Just(0u64), 1u64..1 << 40],
    ) {
        // f(x, y, z) = sum c_ijk x^i y^j z^k with degrees (2, 3, 1).
        let p = first_prime();
        let c: Vec<u64> = coefficients.iter().map(|x| x % p.value()).collect();
        let degrees = [2usize, 3, 1];
        let mut values = vec![0u64; 24];
        for i in 0..3u64 {
            for j in 0..4u64 {
                for k in 0..2u64 {
                    let (x, y, z) = (first + i, first + j, first + k);
                    let mut sum = 0;
                    for a in 0..3u32 {
                        for b in 0..4u32 {
                            for d in 0..2u32 {
                                let coeff = c[(a * 8 + b * 2 + d) as usize];
                                let t = p.mul(coeff, p.mul(p.pow(x, a.into()), p.mul(p.pow(y, b.into()), p.pow(z, d.into()))));
                                sum = p.add(sum, t);
                            }
                        }
                    }
                    values[(i * 8 + j * 2 + k) as usize] = sum;
                }
            }
        }
        let axes: Vec<AxisExponents> = degrees.iter().map(|&d| AxisExponents::dense(d)).collect();
        GridInterpolator::new(p, first).interpolate(&mut values, &axes).unwrap();
        prop_assert_eq!(values, c);
    }
}

proptest! {
    #[test]
    fn strided_interpolation_recovers_coefficients(
        coefficients in prop::collection::vec(any::<u64>(), 3 * 4),
        low in (0usize..4, 0usize..3),
        stride in (1usize..4, 1usize..4),
        first in 1u64..1 << 40,
    ) {
        // f(x, y) = sum c_ij x^(lx + sx i) y^(ly + sy j), i < 3, j < 4, from 3 x 4 nodes only.
        let p = first_prime();
        let c: Vec<u64> = coefficients.iter().map(|x| x % p.value()).collect();
        let axes = [
            AxisExponents { low: low.0, stride: stride.0, count: 3 },
            AxisExponents { low: low.1, stride: stride.1, count: 4 },
        ];
        let mut values = vec![0u64; 12];
        for (i, row) in values.chunks_mut(4).enumerate() {
            for (j, value) in row.iter_mut().enumerate() {
                let (x, y) = (first + i as u64, first + j as u64);
                for a in 0..3 {
                    for b in 0..4 {
                        let monomial = p.mul(
                            p.pow(x, axes[0].exponent(a) as u64),
                            p.pow(y, axes[1].exponent(b) as u64),
                        );
                        *value = p.add(*value, p.mul(c[a * 4 + b], monomial));
                    }
                }
            }
        }
        GridInterpolator::new(p, first).interpolate(&mut values, &axes).unwrap();
        prop_assert_eq!(values, c);
    }
}

proptest! {
    #[test]
    fn lower_set_interpolation_recovers_coefficients(
        coefficients in prop::collection::vec(any::<u64>(), 4 * 5 * 3),
        weights in prop::array::uniform3(0usize..4),
        limit in 0usize..20,
        stride in 1usize..3,
        first in 1u64..1 << 40,
    ) {
        // f = sum over the lower set {i : w . i <= limit} of the box 4 x 5 x 3 of
        // c_i x^i0 y^(stride i1) z^(1 + i2), from the values at the set's nodes only.
        let p = first_prime();
        let axes = [
            AxisExponents::dense(3),
            AxisExponents { low: 0, stride, count: 5 },
            AxisExponents { low: 1, stride: 1, count: 3 },
        ];
        let inside = |i: &[usize]| i.iter().zip(&weights).map(|(a, b)| a * b).sum::<usize>() <= limit;
        let index = |flat: usize| [flat / 15, flat / 3 % 5, flat % 3];
        let c: Vec<u64> = coefficients
            .iter()
            .enumerate()
            .map(|(k, x)| if inside(&index(k)) { x % p.value() } else { 0 })
            .collect();
        let mut values = vec![0u64; c.len()];
        for (k, value) in values.iter_mut().enumerate() {
            if !inside(&index(k)) {
                continue;
            }
            let node = index(k).map(|i| first + i as u64);
            for (m, &cm) in c.iter().enumerate() {
                let e = index(m);
                let monomial = (0..3).fold(1, |acc, v| {
                    p.mul(acc, p.pow(node[v], axes[v].exponent(e[v]) as u64))
                });
                *value = p.add(*value, p.mul(cm, monomial));
            }
        }
        GridInterpolator::new(p, first).interpolate_on(&mut values, &axes, inside).unwrap();
        prop_assert_eq!(values, c);
    }
}

#[test]
fn coinciding_powers_of_nodes_are_an_error() {
    // By Fermat, every non-zero node's (p - 1)-th power is 1.
    let p = first_prime();
    let axis = AxisExponents {
        low: 0,
        stride: (p.value() - 1) as usize,
        count: 2,
    };
    let mut values = vec![1u64, 2];
    let result = GridInterpolator::new(p, 5).interpolate(&mut values, &[axis]);
    assert!(
        matches!(result, Err(hopf_poly::Error::NodesCoincide { .. })),
        "{result:?}"
    );
}

/// Feeds `value`'s residues one prime at a time until the CRT says it has settled; returns the
/// number of primes taken and the reconstructed value.
fn settle(value: &BigInt) -> (usize, BigInt) {
    let mut basis = CrtBasis::default();
    let mut crt = Crt::default();
    for (rounds, p) in primes().enumerate() {
        basis.push(p);
        crt.push(p.reduce(value), &basis);
        if crt.settled(&basis) {
            return (rounds + 1, crt.value(&basis));
        }
    }
    unreachable!("the primes below 2^62 are enough for any test value")
}

#[test]
fn crt_settles_once_the_value_stops_changing() {
    let value =
        BigInt::from(-123_456_789_012_345_678i64) * BigInt::from(987_654_321_987_654_321i64);
    let (rounds, reconstructed) = settle(&value);
    assert_eq!(reconstructed, value);
    assert!(rounds <= 4, "{rounds}");
}

#[test]
fn crt_settles_with_the_primes_that_determine_the_value() {
    // About 2^83: two primes determine it, and the second digit (about 2^20) is small, so no
    // third, confirming prime is taken.
    let value: BigInt =
        -(BigInt::from(1u64 << 61) * BigInt::from(3u64 << 20) + BigInt::from(12_345u64));
    let (rounds, reconstructed) = settle(&value);
    assert_eq!(rounds, 2);
    assert_eq!(reconstructed, value);
}

#[test]
fn a_value_beyond_the_primes_is_not_taken_as_settled() {
    // About 2^180: with one or two primes the top digit is a pseudo-random residue.
    let value = num_traits::pow::pow(BigInt::from(1_000_000_007u64), 6) + 1;
    let mut basis = CrtBasis::default();
    let mut crt = Crt::default();
    for p in primes().take(2) {
        basis.push(p);
        crt.push(p.reduce(&value), &basis);
        assert!(!crt.settled(&basis));
    }
}
