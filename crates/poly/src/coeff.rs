//! Coefficient arithmetic with integer fast paths: when both operands have denominator 1 the
//! result is formed without the gcd normalisation that `BigRational` otherwise performs, and the
//! gcds that fractions do need run on machine words wherever an operand fits in one
//! (`num-integer`'s gcd of big integers runs Stein's algorithm on heap numbers even then).

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

/// `a * b`, in lowest terms: the cross gcds `gcd(numer a, denom b)` and `gcd(numer b, denom a)`
/// are divided out before the products (Knuth, TAOCP 4.5.1).
#[inline]
pub(crate) fn mul(a: &BigRational, b: &BigRational) -> BigRational {
    if a.denom().is_one() && b.denom().is_one() {
        return BigRational::new_raw(a.numer() * b.numer(), BigInt::one());
    }
    if a.is_zero() || b.is_zero() {
        return BigRational::zero();
    }
    let (an, bd) = cancelled(a.numer(), b.denom());
    let (bn, ad) = cancelled(b.numer(), a.denom());
    BigRational::new_raw(an * bn, ad * bd)
}

/// `acc += x`.
#[inline]
pub(crate) fn add_assign(acc: &mut BigRational, x: &BigRational) {
    let (n, d) = std::mem::replace(acc, BigRational::zero()).into_raw();
    *acc = if d.is_one() && x.denom().is_one() {
        BigRational::new_raw(n + x.numer(), d)
    } else {
        sum(n, d, x.numer(), x.denom())
    };
}

/// `acc -= x`.
#[inline]
pub(crate) fn sub_assign(acc: &mut BigRational, x: &BigRational) {
    let (n, d) = std::mem::replace(acc, BigRational::zero()).into_raw();
    *acc = if d.is_one() && x.denom().is_one() {
        BigRational::new_raw(n - x.numer(), d)
    } else {
        sum(n, d, &-x.numer(), x.denom())
    };
}

/// `a / b` for non-zero `b`, without a gcd when `b` divides `a` as integers.
#[inline]
pub(crate) fn div(a: &BigRational, b: &BigRational) -> BigRational {
    if a.denom().is_one() && b.denom().is_one() {
        let (q, r) = a.numer().div_rem(b.numer());
        if r.is_zero() {
            return BigRational::new_raw(q, BigInt::one());
        }
    }
    mul(a, &b.recip())
}

/// `n / d + m / e` in lowest terms, for fractions in lowest terms with positive denominators:
/// with `g = gcd(d, e)` and `t = n (e / g) + m (d / g)`, the sum is
/// `(t / h) / ((d / g) (e / h))` for `h = gcd(t, g)` (Knuth, TAOCP 4.5.1).
fn sum(n: BigInt, d: BigInt, m: &BigInt, e: &BigInt) -> BigRational {
    if &d == e {
        let t = n + m;
        let (t, d) = cancelled_owned(t, d);
        return BigRational::new_raw(t, d);
    }
    let g = gcd(d.magnitude(), e.magnitude());
    if g.is_one() {
        return BigRational::new_raw(n * e + m * &d, d * e);
    }
    let g = BigInt::from_biguint(Sign::Plus, g);
    let d_g = &d / &g;
    let e_g = e / &g;
    let t = n * &e_g + m * &d_g;
    if t.is_zero() {
        return BigRational::zero();
    }
    let (t, g) = cancelled_owned(t, g);
    BigRational::new_raw(t, d_g * (e_g * g))
}

/// `(a / g, b / g)` with `g = gcd(a, b)` (`b > 0`).
fn cancelled(a: &BigInt, b: &BigInt) -> (BigInt, BigInt) {
    let g = gcd(a.magnitude(), b.magnitude());
    if g.is_one() {
        return (a.clone(), b.clone());
    }
    let g = BigInt::from_biguint(Sign::Plus, g);
    (a / &g, b / &g)
}

/// [`cancelled`] on owned values (no copies when the gcd is 1).
fn cancelled_owned(a: BigInt, b: BigInt) -> (BigInt, BigInt) {
    if a.is_zero() {
        return (a, BigInt::one());
    }
    let g = gcd(a.magnitude(), b.magnitude());
    if g.is_one() {
        return (a, b);
    }
    let g = BigInt::from_biguint(Sign::Plus, g);
    (a / &g, b / &g)
}

/// `gcd(a, b)`: on machine words when both fit in 128 bits, after one remainder when one of
/// them fits in 64, and by Euclid's remainders until they are close in size, then
/// `num-integer`'s algorithm.
pub(crate) fn gcd(a: &BigUint, b: &BigUint) -> BigUint {
    if let (Some(x), Some(y)) = (a.to_u128(), b.to_u128()) {
        return BigUint::from(gcd_u128(x, y));
    }
    let (big, small) = if a.bits() >= b.bits() { (a, b) } else { (b, a) };
    if small.is_zero() {
        return big.clone();
    }
    if let Some(y) = small.to_u64() {
        let r = (big % y).to_u64().expect("a remainder below a u64");
        return BigUint::from(gcd_u128(u128::from(r), u128::from(y)));
    }
    let r = big % small;
    if r.is_zero() {
        return small.clone();
    }
    if r.bits() + 64 < small.bits() {
        return gcd(small, &r);
    }
    small.gcd(&r)
}

/// Stein's binary gcd on machine words.
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// The least common multiple of the denominators (1 for no coefficients).
pub(crate) fn denominator_lcm<'a>(coeffs: impl Iterator<Item = &'a BigRational>) -> BigInt {
    coeffs.fold(BigInt::one(), |l, c| {
        // A denominator that divides the lcm so far (most do: they repeat) costs one division.
        if c.denom().is_one() || (&l % c.denom()).is_zero() {
            l
        } else {
            let g = BigInt::from_biguint(Sign::Plus, gcd(l.magnitude(), c.denom().magnitude()));
            &l / g * c.denom()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    /// Every fast path against `num-rational`'s own (normalising) arithmetic, on small
    /// values, values past 64 and 128 bits, and equal and coprime denominators.
    #[test]
    fn fast_paths_agree_with_num_rational() {
        let big: BigInt = BigInt::from(3u8).pow(90u32); // about 143 bits
        let huge: BigInt = BigInt::from(2u8).pow(200u32) * 7;
        let values = [
            q(0, 1),
            q(1, 1),
            q(-6, 1),
            q(5, 6),
            q(-7, 12),
            q(35, 18),
            BigRational::new(big.clone(), 14.into()),
            BigRational::new(huge.clone(), big.clone() * 10),
            BigRational::new(-huge.clone() * 9, 20.into()),
            BigRational::new(u64::MAX.into(), (u64::MAX - 2).into()),
            BigRational::from_integer(huge),
        ];
        for a in &values {
            for b in &values {
                assert_eq!(mul(a, b), a * b, "{a} * {b}");
                let mut s = a.clone();
                add_assign(&mut s, b);
                assert_eq!(s, a + b, "{a} + {b}");
                let mut s = a.clone();
                sub_assign(&mut s, b);
                assert_eq!(s, a - b, "{a} - {b}");
                if !b.is_zero() {
                    assert_eq!(div(a, b), a / b, "{a} / {b}");
                }
            }
        }
    }

    /// The word and the big-integer paths of `gcd` against `num-integer`'s.
    #[test]
    fn gcd_agrees_with_num_integer() {
        let p = BigUint::from(2u8).pow(61u32) - 1u8; // a prime
        let cases = [
            (BigUint::from(0u8), BigUint::from(12u8)),
            (BigUint::from(84u8), BigUint::from(36u8)),
            (&p * &p * 6u8, &p * 10u8),
            (&p * &p * &p * 6u8, BigUint::from(u64::MAX) * 9u8),
            (
                BigUint::from(3u8).pow(200u32),
                BigUint::from(6u8).pow(150u32),
            ),
            (
                BigUint::from(6u8).pow(150u32) * &p,
                BigUint::from(6u8).pow(149u32) + 1u8,
            ),
        ];
        for (a, b) in &cases {
            assert_eq!(gcd(a, b), a.gcd(b), "gcd({a}, {b})");
            assert_eq!(gcd(b, a), a.gcd(b), "gcd({b}, {a})");
        }
    }
}
