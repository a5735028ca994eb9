//! The algebraic Hopf criterion on compiled polynomials, for any degree: along one parameter
//! `mu`, the Hopf points are the roots of `Delta_(n-1)` (a univariate polynomial in `mu`, or in
//! `mu^2` where it is even) at which Liu's other conditions hold; `omega^2 = a_n Delta_(n-3) /
//! Delta_(n-2)` there. No eigenvalue is computed.

use hopf_derive::{liu_quantities, omega_squared_quantities, Quantity};
use hopf_poly::Poly;

use crate::compile::{compile, Evaluator, Output};
use crate::error::{Error, Result};
use crate::linear_family::{HopfPoint, TOLERANCE};
use crate::roots::real_roots;

/// A polynomial in `mu` and other inputs, compiled as its coefficients in `y = mu^2` (where it
/// has only even powers of `mu`) or `y = mu`, so that its real roots in `mu` at given other
/// inputs come from one small companion matrix.
#[derive(Clone, Debug)]
pub struct CompiledUnivariate {
    coefficients: Evaluator,
    even: bool,
    values: Vec<f64>,
}

impl CompiledUnivariate {
    /// Compiles `p` as a polynomial in `parameter`; `inputs` starts with `parameter`, then the
    /// other variables in the order [`CompiledUnivariate::roots`] takes them.
    pub fn new(
        p: &Poly,
        parameter: &str,
        inputs: &[&str],
        constants: &[(&str, f64)],
    ) -> Result<Self> {
        let parts = p.coefficients_in_var(parameter);
        let even = parts.iter().skip(1).step_by(2).all(Poly::is_zero);
        let outputs: Vec<Output> = parts
            .iter()
            .enumerate()
            .filter(|(k, _)| !even || k % 2 == 0)
            .map(|(k, c)| Output::poly(&format!("c{k}"), c.clone()))
            .collect();
        Ok(CompiledUnivariate {
            values: vec![0.0; outputs.len()],
            coefficients: Evaluator::new(&compile(&outputs, inputs, constants)?),
            even,
        })
    }

    /// The roots in `mu` in `(lo, hi)` where the sign changes, increasing, for the other
    /// inputs `others`.
    pub fn roots(&mut self, others: &[f64], lo: f64, hi: f64) -> Vec<f64> {
        let mut inputs = vec![0.0];
        inputs.extend_from_slice(others);
        self.coefficients.evaluate(&inputs, &mut self.values);
        if self.even {
            real_roots(&self.values, lo * lo, hi * hi, TOLERANCE)
                .into_iter()
                .map(f64::sqrt)
                .collect()
        } else {
            real_roots(&self.values, lo, hi, TOLERANCE)
        }
    }
}

/// Liu's criterion for `a0..an` and `Delta_1..Delta_n` along the parameter `mu`, compiled.
///
/// ```
/// use hopf_derive::{analyse, Algorithm};
/// use hopf_eval::CriterionSolver;
/// // x'' - (mu - 1) x' + k x = 0 has its Hopf point at mu = 1, omega^2 = k.
/// let a = hopf_poly::PolyMatrix::parse_text("0, 1\n-k, mu - 1", &["lambda"]).unwrap();
/// let h = analyse(&a, Algorithm::Auto).unwrap();
/// let mut s = CriterionSolver::new(&h.coefficients, &h.minors, "mu", &["k"], &[]).unwrap();
/// let p = s.first_hopf_point(&[4.0], 100.0).unwrap();
/// assert!((p.mu - 1.0).abs() < 1e-12 && (p.omega - 2.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug)]
pub struct CriterionSolver {
    parameter: String,
    n: usize,
    /// The quantities Liu's conditions, `omega^2` and the parameter-free check read, compiled
    /// in this order.
    needed: Vec<Quantity>,
    quantities: Evaluator,
    values: Vec<f64>,
    zero: CompiledUnivariate,
    /// Necessary conditions that do not depend on `mu` (`a_1..a_n` and Liu's minors), with
    /// their own small tape.
    independent: Vec<Quantity>,
    independent_tape: Evaluator,
    independent_values: Vec<f64>,
}

impl CriterionSolver {
    /// Compiles the criterion for `coefficients` (`a0..an`, `n >= 2`) and `minors`, along
    /// `parameter`, with the other variables `others` (inputs, in this order) and named
    /// `constants`.
    pub fn new(
        coefficients: &[Poly],
        minors: &[Poly],
        parameter: &str,
        others: &[&str],
        constants: &[(&str, f64)],
    ) -> Result<CriterionSolver> {
        let n = coefficients.len() - 1;
        let (zero, positive) = liu_quantities(n).ok_or(Error::NoComplexPair)?;
        let (numerator, denominator) = omega_squared_quantities(n).ok_or(Error::NoComplexPair)?;
        let mut inputs = vec![parameter];
        inputs.extend_from_slice(others);
        let free = |q: &Quantity| q.of(coefficients, minors).degree_in(parameter) == 0;
        let mut independent: Vec<Quantity> = (1..=n).map(Quantity::Coefficient).collect();
        independent.extend(positive.iter().filter(|q| matches!(q, Quantity::Minor(_))));
        independent.retain(free);
        let mut needed: Vec<Quantity> = Vec::new();
        for q in positive.iter().chain(&numerator).chain(&denominator) {
            if !needed.contains(q) {
                needed.push(*q);
            }
        }
        let outputs_of = |qs: &[Quantity]| -> Vec<Output> {
            qs.iter()
                .map(|q| Output::poly(&q.label(), q.of(coefficients, minors).clone()))
                .collect()
        };
        let outputs = outputs_of(&needed);
        let independent_outputs = outputs_of(&independent);
        Ok(CriterionSolver {
            parameter: parameter.to_string(),
            n,
            values: vec![0.0; outputs.len()],
            quantities: Evaluator::new(&compile(&outputs, &inputs, constants)?),
            needed,
            zero: CompiledUnivariate::new(
                zero.of(coefficients, minors),
                parameter,
                &inputs,
                constants,
            )?,
            independent_values: vec![0.0; independent.len()],
            independent_tape: Evaluator::new(&compile(&independent_outputs, &inputs, constants)?),
            independent,
        })
    }

    /// The value of `q` (one of `needed`) from the last evaluation.
    fn value(&self, q: Quantity) -> f64 {
        let k = self
            .needed
            .iter()
            .position(|&x| x == q)
            .expect("only compiled quantities are read");
        self.values[k]
    }

    fn evaluate(&mut self, mu: f64, others: &[f64]) {
        let mut inputs = vec![mu];
        inputs.extend_from_slice(others);
        self.quantities.evaluate(&inputs, &mut self.values);
    }

    /// `Err(CriterionDoesNotApply)` if a necessary condition that does not depend on `mu`
    /// fails at `others`: then no `mu` gives a Hopf point.
    pub fn check_applies(&mut self, others: &[f64]) -> Result<()> {
        let mut inputs = vec![0.0];
        inputs.extend_from_slice(others);
        self.independent_tape
            .evaluate(&inputs, &mut self.independent_values);
        for (q, &value) in self.independent.iter().zip(&self.independent_values) {
            if value.is_nan() || value <= 0.0 {
                return Err(Error::CriterionDoesNotApply {
                    condition: q.label(),
                    value,
                    parameter: self.parameter.clone(),
                });
            }
        }
        Ok(())
    }

    /// Whether Liu's positivity conditions hold at the last evaluation.
    fn liu_positive(&self) -> bool {
        let (_, positive) = liu_quantities(self.n).expect("n >= 2");
        positive.into_iter().all(|q| self.value(q) > 0.0)
    }

    /// `omega` from the last evaluation.
    fn omega(&self) -> f64 {
        let (numerator, denominator) = omega_squared_quantities(self.n).expect("n >= 2");
        let top: f64 = numerator.into_iter().map(|q| self.value(q)).product();
        let bottom = denominator.map_or(1.0, |q| self.value(q));
        (top / bottom).sqrt()
    }

    /// Every Hopf point with `lo < mu <= hi`, increasing.
    pub fn hopf_points(&mut self, others: &[f64], lo: f64, hi: f64) -> Result<Vec<HopfPoint>> {
        self.check_applies(others)?;
        let roots = self.zero.roots(others, lo, hi);
        Ok(roots
            .into_iter()
            .filter_map(|mu| self.hopf_point_at(mu, others))
            .collect())
    }

    /// The Hopf point at a root `mu` of `Delta_(n-1)`, if Liu's other conditions hold there.
    fn hopf_point_at(&mut self, mu: f64, others: &[f64]) -> Option<HopfPoint> {
        self.evaluate(mu, others);
        self.liu_positive().then(|| HopfPoint {
            mu,
            omega: self.omega(),
        })
    }

    /// The smallest Hopf point with `0 < mu <= limit` (Liu's conditions are checked root by
    /// root, from the smallest, until one passes).
    pub fn first_hopf_point(&mut self, others: &[f64], limit: f64) -> Result<HopfPoint> {
        self.check_applies(others)?;
        let roots = self.zero.roots(others, 0.0, limit);
        roots
            .into_iter()
            .find_map(|mu| self.hopf_point_at(mu, others))
            .ok_or_else(|| Error::NoHopfPoint {
                parameter: self.parameter.clone(),
                limit,
            })
    }
}
