//! Exact integrals over [0, 1] of products of `sin(k pi x)`, `cos(k pi x)` and their derivatives:
//! the mode integrals of the Galerkin method, computed rather than typed in.

use std::collections::BTreeMap;

use hopf_poly::{BigRational, Poly, VarMap};
use num_traits::{One, Zero};

use crate::error::{Error, Result};

/// Which trigonometric function of `k pi x`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Wave {
    Sin,
    Cos,
}

/// A finite sum `sum c * sin(k pi x)` / `c * cos(k pi x)`, `k >= 0`.
#[derive(Clone, Debug, Default)]
struct TrigSeries(BTreeMap<(Wave, u32), BigRational>);

impl TrigSeries {
    fn single(wave: Wave, k: u32, c: BigRational) -> TrigSeries {
        let mut s = TrigSeries::default();
        s.add(wave, k as i64, c);
        s
    }

    /// Adds `c * wave(k pi x)` for any integer `k`, using `sin(-k) = -sin(k)`, `cos(-k) = cos(k)`.
    fn add(&mut self, wave: Wave, k: i64, c: BigRational) {
        let (k, c) = match (wave, k < 0) {
            (Wave::Sin, true) => (-k, -c),
            _ => (k.abs(), c),
        };
        if wave == Wave::Sin && k == 0 {
            return;
        }
        let entry = self
            .0
            .entry((wave, k as u32))
            .or_insert_with(BigRational::zero);
        *entry += c;
        if entry.is_zero() {
            self.0.remove(&(wave, k as u32));
        }
    }

    /// The product, by the product-to-sum identities.
    fn mul(&self, other: &TrigSeries) -> TrigSeries {
        let half = BigRational::new(1.into(), 2.into());
        let mut out = TrigSeries::default();
        for (&(wa, a), ca) in &self.0 {
            for (&(wb, b), cb) in &other.0 {
                let c = ca * cb * &half;
                let (a, b) = (i64::from(a), i64::from(b));
                match (wa, wb) {
                    (Wave::Sin, Wave::Sin) => {
                        out.add(Wave::Cos, a - b, c.clone());
                        out.add(Wave::Cos, a + b, -c);
                    }
                    (Wave::Cos, Wave::Cos) => {
                        out.add(Wave::Cos, a - b, c.clone());
                        out.add(Wave::Cos, a + b, c);
                    }
                    (Wave::Sin, Wave::Cos) => {
                        out.add(Wave::Sin, a + b, c.clone());
                        out.add(Wave::Sin, a - b, c);
                    }
                    (Wave::Cos, Wave::Sin) => {
                        out.add(Wave::Sin, a + b, c.clone());
                        out.add(Wave::Sin, a - b, -c);
                    }
                }
            }
        }
        out
    }

    /// `int_0^1` of the series as `(a, b)` meaning `a + b / pi`:
    /// `int cos(k pi x) = [k = 0]`, `int sin(k pi x) = (1 - (-1)^k) / (k pi)`.
    fn integral(&self) -> (BigRational, BigRational) {
        let mut constant = BigRational::zero();
        let mut over_pi = BigRational::zero();
        for (&(wave, k), c) in &self.0 {
            match wave {
                Wave::Cos if k == 0 => constant += c,
                Wave::Cos => {}
                Wave::Sin if k % 2 == 1 => {
                    over_pi += c * BigRational::new(2.into(), i64::from(k).into())
                }
                Wave::Sin => {}
            }
        }
        (constant, over_pi)
    }
}

/// The `d`-th derivative of the mode `phi_i(x) = sin(i pi x)`:
/// `(i pi)^d` times `sin, cos, -sin, -cos` for `d mod 4 = 0, 1, 2, 3`.
#[derive(Clone, Debug)]
pub struct ModeDerivative {
    scale: BigRational,
    pi_power: u32,
    series: TrigSeries,
}

impl ModeDerivative {
    /// `phi_i^(d)` for mode `i >= 1`.
    pub fn new(i: u32, d: u32) -> ModeDerivative {
        let (wave, sign) = match d % 4 {
            0 => (Wave::Sin, 1),
            1 => (Wave::Cos, 1),
            2 => (Wave::Sin, -1),
            _ => (Wave::Cos, -1),
        };
        let scale =
            BigRational::from_integer(num_traits::pow::pow(i64::from(i).into(), d as usize))
                * BigRational::from_integer(sign.into());
        ModeDerivative {
            scale,
            pi_power: d,
            series: TrigSeries::single(wave, i, BigRational::one()),
        }
    }
}

/// `int_0^1 prod f_k(x) dx` of mode derivatives, as a polynomial in the variable `pi` of `vars`.
///
/// `Err(NotPolynomialInPi)` if a `1/pi` survives (never for the panel's integrals).
pub fn integral_of_product(factors: &[ModeDerivative], vars: &VarMap) -> Result<Poly> {
    let pi_index = vars.index_of("pi").expect("the map must hold `pi`");
    let mut series = TrigSeries::single(Wave::Cos, 0, BigRational::one());
    let mut scale = BigRational::one();
    let mut pi_power = 0u32;
    for f in factors {
        series = series.mul(&f.series);
        scale *= &f.scale;
        pi_power += f.pi_power;
    }
    let (constant, over_pi) = series.integral();
    if !over_pi.is_zero() && pi_power == 0 {
        return Err(Error::NotPolynomialInPi(format!("{over_pi}/pi")));
    }
    let pi = Poly::var_in(vars, pi_index);
    let mut result = pi.pow(pi_power)?.scale(&(constant * &scale));
    if !over_pi.is_zero() {
        result = &result + &pi.pow(pi_power - 1)?.scale(&(over_pi * &scale));
    }
    Ok(result)
}
