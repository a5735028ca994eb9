//! Coefficient arithmetic with integer fast paths: when both operands have denominator 1 the
//! result is formed without the gcd normalisation that `BigRational` otherwise performs.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// `a * b`.
#[inline]
pub(crate) fn mul(a: &BigRational, b: &BigRational) -> BigRational {
    if a.denom().is_one() && b.denom().is_one() {
        BigRational::new_raw(a.numer() * b.numer(), BigInt::one())
    } else {
        a * b
    }
}

/// `acc += x`.
#[inline]
pub(crate) fn add_assign(acc: &mut BigRational, x: &BigRational) {
    if acc.denom().is_one() && x.denom().is_one() {
        let (n, d) = std::mem::replace(acc, BigRational::zero()).into_raw();
        *acc = BigRational::new_raw(n + x.numer(), d);
    } else {
        *acc += x;
    }
}

/// `acc -= x`.
#[inline]
pub(crate) fn sub_assign(acc: &mut BigRational, x: &BigRational) {
    if acc.denom().is_one() && x.denom().is_one() {
        let (n, d) = std::mem::replace(acc, BigRational::zero()).into_raw();
        *acc = BigRational::new_raw(n - x.numer(), d);
    } else {
        *acc -= x;
    }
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
    a / b
}

/// The least common multiple of the denominators (1 for no coefficients).
pub(crate) fn denominator_lcm<'a>(coeffs: impl Iterator<Item = &'a BigRational>) -> BigInt {
    coeffs.fold(BigInt::one(), |l, c| {
        // A denominator that divides the lcm so far (most do: they repeat) costs one division.
        if c.denom().is_one() || (&l % c.denom()).is_zero() {
            l
        } else {
            l.lcm(c.denom())
        }
    })
}
