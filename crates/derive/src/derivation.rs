//! The exact characteristic polynomial and Hurwitz minors of any square polynomial matrix, by
//! the simple Bareiss route (the oracle) or the multi-modular route, optionally lightened by a
//! weighted-homogeneity rule; each stage is timed.

use std::time::{Duration, Instant};

use hopf_poly::PolyMatrix;

use crate::budget::{
    available_memory, check_bounds, check_memory, coefficient_term_bounds, minor_term_bounds,
};
use crate::charpoly::characteristic_coefficients;
use crate::error::{Error, Result};
use crate::grading::{detect_homogeneity, grading_pays};
use crate::homogeneity::Homogeneity;
use crate::hopf::{hopf_conditions, hopf_conditions_with, HopfConditions};
use crate::hurwitz::hurwitz_minors;
use crate::modular::{modular_minors, ModularMinors};
use hopf_poly::{BigRational, Poly};
use num_traits::One;

/// How the minors are derived.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// The faster route for the input by a cost model over the minors' term bounds: Bareiss
    /// for matrices up to 3 x 3 and for few terms, modular for the rest with variables
    /// (Bareiss also where the modular grid would be too large). Without a given
    /// [`Homogeneity`], one is detected ([`crate::detect_homogeneity`]) and used when it is found.
    #[default]
    Auto,
    /// Berkowitz and one fraction-free Bareiss pass over Q[variables].
    Bareiss,
    /// Multi-modular evaluation-interpolation (Bareiss where it does not apply: no variables).
    Modular,
}

impl Algorithm {
    /// Its name in reports.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Auto => "auto",
            Algorithm::Bareiss => "bareiss",
            Algorithm::Modular => "modular",
        }
    }
}

/// The derived polynomials, the route taken and the time each stage took.
#[derive(Clone, Debug)]
pub struct Derivation {
    /// `a0 .. an` of `det(lambda I - A)`.
    pub coefficients: Vec<Poly>,
    /// `Delta_1 .. Delta_n`.
    pub minors: Vec<Poly>,
    /// The route that produced the minors (`Bareiss` or `Modular`).
    pub route: Algorithm,
    /// `(stage, wall time)` in order.
    pub stages: Vec<(String, Duration)>,
    /// Liu's `a_n Delta_(n-3)` when the route formed it (in integers: the modular route, and
    /// the Bareiss route from 2x2 up).
    omega_numerator: Option<Poly>,
}

impl Derivation {
    /// Liu's Hopf conditions of the result (`None` for a 1x1 matrix).
    pub fn hopf(&self) -> Option<HopfConditions> {
        match &self.omega_numerator {
            Some(product) => {
                hopf_conditions_with(&self.coefficients, &self.minors, product.clone())
            }
            None => hopf_conditions(&self.coefficients, &self.minors),
        }
    }
}

/// A stopwatch that records named laps.
struct Laps {
    clock: Instant,
    stages: Vec<(String, Duration)>,
}

impl Laps {
    fn start() -> Laps {
        Laps {
            clock: Instant::now(),
            stages: Vec::new(),
        }
    }

    fn lap(&mut self, name: String) {
        self.stages.push((name, self.clock.elapsed()));
        self.clock = Instant::now();
    }
}

/// Whether the modular route is expected to be the faster one, by a cost model over the
/// term bounds `bounds[m - 1]` of each minor `Delta_m` ([`minor_term_bounds`]):
///
/// - the modular route evaluates the Routh array (about `n^2` operations modulo a prime) at
///   every point of the grid that `Delta_(n-1)`'s support spans, at least `bounds[n - 2]`
///   points: its work is `W_m = n^2 bounds[n - 2]`;
/// - Bareiss's step `k` updates `(n-1-k)^2` entries, each a product of polynomials of about
///   `bounds[k - 1]` and `bounds[k]` terms and an exact division: `W_b` is their sum.
///
/// Up to 3 x 3, Bareiss is two products and always the faster. From 4 x 4, Bareiss is chosen
/// while `W_b < ratio(n) W_m`, with `ratio(4) = 50` and `ratio(n) = 10 / 2^(n - 5)` from 5 x 5:
/// the bounds overestimate the Bareiss products more, the larger `n`. The ratios were fitted on
/// the peer suite's random dense, quadratic and structured matrices n = 3..8
/// (`benches/compare/suite.py`), each route timed by [`derive`] on one thread with the
/// integer Bareiss route but before its products summed in machine words (which made it
/// faster still, so near the crossover the model leans to the modular route).
fn modular_pays(a: &PolyMatrix, bounds: &[f64]) -> bool {
    let used = (0..a.rows()).any(|r| (0..a.cols()).any(|c| !a.get(r, c).is_constant()));
    let n = bounds.len();
    if n <= 3 || !used {
        return false;
    }
    let modular = (n * n) as f64 * bounds[n - 2];
    let bareiss: f64 = (1..n - 1)
        .map(|k| ((n - 1 - k) * (n - 1 - k)) as f64 * bounds[k - 1] * bounds[k])
        .sum();
    let ratio = match n {
        4 => 50.0,
        _ => 10.0 / 2f64.powi(n as i32 - 5),
    };
    bareiss >= ratio * modular
}

/// `c / L^power`, for `c` a coefficient or minor of the characteristic polynomial of `L A`.
fn unscaled(c: &Poly, scale: &BigRational, power: usize) -> Result<Poly> {
    if scale.is_one() || power == 0 {
        return Ok(c.clone());
    }
    Ok(c.div_scalar(&num_traits::pow(scale.clone(), power))?)
}

/// `Delta_1 .. Delta_n` and, for `n >= 2`, Liu's `a_n Delta_(n-3)` (`Delta_0 = Delta_(-1) = 1`)
/// from the coefficients `c_k = L^k a_k` of `det(lambda I - L A)`: one Bareiss pass and one
/// product over the integers, each result divided by its power of `L` (`Delta_m` carries
/// `L^(m (m + 1) / 2)`).
fn integral_minors(integral: &[Poly], scale: &BigRational) -> Result<(Vec<Poly>, Option<Poly>)> {
    let n = integral.len() - 1;
    let integral_minors = hurwitz_minors(integral)?;
    let omega_numerator = if n >= 2 {
        let below = n.saturating_sub(3);
        let product = match below {
            0 => integral[n].clone(),
            m => integral[n].checked_mul(&integral_minors[m - 1])?,
        };
        Some(unscaled(&product, scale, n + below * (below + 1) / 2)?)
    } else {
        None
    };
    let minors = integral_minors
        .iter()
        .enumerate()
        .map(|(m, d)| unscaled(d, scale, (m + 1) * (m + 2) / 2))
        .collect::<Result<Vec<_>>>()?;
    Ok((minors, omega_numerator))
}

/// Derives `det(lambda I - A)` and every Hurwitz minor of `a`.
///
/// With a [`Homogeneity`] rule, its variable is set to 1 first and restored in the results.
///
/// ```
/// use hopf_derive::{derive, Algorithm};
/// use hopf_poly::PolyMatrix;
/// let a = PolyMatrix::parse_text("0, 1, 0\n0, 0, 1\n-c, -b, -a", &["lambda"]).unwrap();
/// let d = derive(&a, Algorithm::Auto, None).unwrap();
/// assert_eq!(d.coefficients[3].to_plain(), "c");
/// // Delta_2 = a1 a2 - a3
/// assert_eq!(d.minors[1], hopf_poly::Poly::parse_in("a*b - c", a.vars()).unwrap());
/// ```
pub fn derive(
    a: &PolyMatrix,
    algorithm: Algorithm,
    homogeneity: Option<&Homogeneity>,
) -> Result<Derivation> {
    derive_within(a, algorithm, homogeneity, f64::INFINITY)
}

/// [`derive`] within a budget: before the characteristic polynomial is expanded, a bound on the
/// terms of each coefficient from the entries ([`coefficient_term_bounds`]), and before the
/// minors, a bound from the actual coefficients ([`minor_term_bounds`]), must stay within
/// `max_terms`; otherwise `Err(TooLarge)` names the quantity and its bound.
pub fn derive_within(
    a: &PolyMatrix,
    algorithm: Algorithm,
    homogeneity: Option<&Homogeneity>,
    max_terms: f64,
) -> Result<Derivation> {
    let mut laps = Laps::start();
    let detected = match (homogeneity, algorithm) {
        (None, Algorithm::Auto) if grading_pays(a) => detect_homogeneity(a),
        _ => None,
    };
    let homogeneity = homogeneity.or(detected.as_ref());
    let light = match homogeneity {
        Some(h) => a.try_map(|p| h.dehomogenise(p))?,
        None => a.clone(),
    };
    let set = homogeneity.map_or(String::new(), |h| format!(", {} = 1", h.eliminated()));
    check_bounds(
        &coefficient_term_bounds(&light)?,
        |k| format!("a{k}"),
        max_terms,
    )?;
    // Over the integers: with `L` the entries' common denominator, `c_k(L A) = L^k a_k(A)` and
    // the minors of those coefficients are `L^(m (m + 1) / 2) Delta_m`, so the Bareiss route
    // multiplies and divides integers and divides by a power of `L` once per result.
    let (integral, scale) = light.integer_scaled();
    let integral_coefficients = characteristic_coefficients(&integral)?;
    let coefficients = integral_coefficients
        .iter()
        .enumerate()
        .map(|(k, c)| unscaled(c, &scale, k))
        .collect::<Result<Vec<_>>>()?;
    let bounds = minor_term_bounds(&coefficients);
    check_bounds(&bounds, |m| format!("Delta_{}", m + 1), max_terms)?;
    check_memory(
        &bounds,
        |m| format!("Delta_{}", m + 1),
        light.vars().len(),
        available_memory,
    )?;
    laps.lap(format!("characteristic polynomial (Berkowitz{set})"));
    let wants_modular = match algorithm {
        Algorithm::Auto => modular_pays(a, &bounds),
        Algorithm::Modular => true,
        Algorithm::Bareiss => false,
    };
    let modular = if wants_modular {
        let weights = homogeneity.map_or(Vec::new(), Homogeneity::remaining_weights);
        match modular_minors(&coefficients, &weights, true) {
            Err(Error::GridTooLarge { .. }) if algorithm == Algorithm::Auto => None,
            other => other?,
        }
    } else {
        None
    };
    let (minors, omega_numerator, route) = match modular {
        Some(ModularMinors {
            minors,
            omega_numerator,
        }) => {
            laps.lap(format!(
                "Hurwitz minors (multi-modular evaluation-interpolation{set})"
            ));
            (minors, omega_numerator, Algorithm::Modular)
        }
        None => {
            let (minors, omega_numerator) = integral_minors(&integral_coefficients, &scale)?;
            laps.lap(format!("Hurwitz minors (fraction-free Bareiss{set})"));
            (minors, omega_numerator, Algorithm::Bareiss)
        }
    };
    let (coefficients, minors, omega_numerator) = match homogeneity {
        None => (coefficients, minors, omega_numerator),
        Some(h) => {
            let vars = a.vars();
            let coefficients = coefficients
                .iter()
                .enumerate()
                .map(|(k, p)| h.restore(p, h.coefficient_weight(k), vars))
                .collect::<Result<Vec<_>>>()?;
            let minors = minors
                .iter()
                .enumerate()
                .map(|(m, p)| h.restore(p, h.minor_weight(m + 1), vars))
                .collect::<Result<Vec<_>>>()?;
            // a_n Delta_(n-3), with Delta_0 = Delta_(-1) = 1 of weight 0.
            let n = coefficients.len() - 1;
            let weight = h.coefficient_weight(n) + h.minor_weight(n.saturating_sub(3));
            let omega_numerator = omega_numerator
                .map(|p| h.restore(&p, weight, vars))
                .transpose()?;
            laps.lap(format!("restore {} from the weights", h.eliminated()));
            (coefficients, minors, omega_numerator)
        }
    };
    Ok(Derivation {
        coefficients,
        minors,
        route,
        stages: laps.stages,
        omega_numerator,
    })
}
