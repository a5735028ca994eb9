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
use hopf_poly::Poly;

/// How the minors are derived.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// The faster route for the input by a cost model over the minors' term bounds: Bareiss
    /// for small matrices and few terms, modular for the rest of size 3 or more with
    /// variables (Bareiss also where the modular grid would be too large). Without a given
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
    /// Liu's `a_n Delta_(n-3)` when the route formed it (the modular route does, in integers).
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
///   every point of the grid that `Delta_(n-1)`'s support spans, at least
///   `bounds[n - 2]` points, for two primes or more;
/// - Bareiss's step `k` updates `(n-1-k)^2` entries, each a product of polynomials of about
///   `bounds[k - 1]` and `bounds[k]` terms and an exact division.
///
/// Bareiss is chosen while its work is below a tenth of the modular work plus the modular
/// route's fixed cost (its probes, primes and check; about [`MODULAR_FIXED_WORK`] term
/// products). The constants were fitted on random dense matrices n = 3..7 linear in 1..4
/// parameters (the peer suite, `benches/compare/suite.py`).
fn modular_pays(a: &PolyMatrix, bounds: &[f64]) -> bool {
    let used = (0..a.rows()).any(|r| (0..a.cols()).any(|c| !a.get(r, c).is_constant()));
    let n = bounds.len();
    if n < 3 || !used {
        return false;
    }
    let modular = (n * n) as f64 * bounds[n - 2];
    let bareiss: f64 = (1..n - 1)
        .map(|k| ((n - 1 - k) * (n - 1 - k)) as f64 * bounds[k - 1] * bounds[k])
        .sum();
    bareiss >= modular / 10.0 + MODULAR_FIXED_WORK
}

/// The modular route's fixed cost in the units of [`modular_pays`] (term products).
const MODULAR_FIXED_WORK: f64 = 2500.0;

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
    let coefficients = characteristic_coefficients(&light)?;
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
            let m = hurwitz_minors(&coefficients)?;
            laps.lap(format!("Hurwitz minors (fraction-free Bareiss{set})"));
            (m, None, Algorithm::Bareiss)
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
