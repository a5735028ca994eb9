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
    /// `[0, others..]`, reused.
    inputs: Vec<f64>,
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
            inputs: Vec::with_capacity(inputs.len()),
            coefficients: Evaluator::new(&compile(&outputs, inputs, constants)?),
            even,
        })
    }

    /// The roots in `mu` in `(lo, hi)` where the sign changes, increasing, for the other
    /// inputs `others`.
    pub fn roots(&mut self, others: &[f64], lo: f64, hi: f64) -> Vec<f64> {
        self.inputs.clear();
        self.inputs.push(0.0);
        self.inputs.extend_from_slice(others);
        self.coefficients.evaluate(&self.inputs, &mut self.values);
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
    /// The quantities Liu's conditions and `omega^2` read, compiled in one tape.
    quantities: Evaluator,
    values: Vec<f64>,
    /// Where in `values` Liu's positive quantities, and `omega^2`'s numerator factors and
    /// denominator, stand.
    positive_at: Vec<usize>,
    numerator_at: Vec<usize>,
    denominator_at: Option<usize>,
    zero: CompiledUnivariate,
    /// Necessary conditions that do not depend on `mu` (`a_1..a_n` and Liu's minors), with
    /// their own small tape.
    independent: Vec<Quantity>,
    independent_tape: Evaluator,
    independent_values: Vec<f64>,
    /// `[mu, others..]`, reused by every evaluation.
    inputs: Vec<f64>,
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
        let at = |q: &Quantity| needed.iter().position(|x| x == q).expect("listed");
        let outputs_of = |qs: &[Quantity]| -> Vec<Output> {
            qs.iter()
                .map(|q| Output::poly(&q.label(), q.of(coefficients, minors).clone()))
                .collect()
        };
        let outputs = outputs_of(&needed);
        let independent_outputs = outputs_of(&independent);
        Ok(CriterionSolver {
            parameter: parameter.to_string(),
            values: vec![0.0; outputs.len()],
            quantities: Evaluator::new(&compile(&outputs, &inputs, constants)?),
            positive_at: positive.iter().map(at).collect(),
            numerator_at: numerator.iter().map(at).collect(),
            denominator_at: denominator.as_ref().map(at),
            zero: CompiledUnivariate::new(
                zero.of(coefficients, minors),
                parameter,
                &inputs,
                constants,
            )?,
            independent_values: vec![0.0; independent.len()],
            independent_tape: Evaluator::new(&compile(&independent_outputs, &inputs, constants)?),
            independent,
            inputs: Vec::with_capacity(inputs.len()),
        })
    }

    /// `[mu, others..]` in the reused buffer.
    fn set_inputs(&mut self, mu: f64, others: &[f64]) {
        self.inputs.clear();
        self.inputs.push(mu);
        self.inputs.extend_from_slice(others);
    }

    /// `Err(CriterionDoesNotApply)` if a necessary condition that does not depend on `mu`
    /// fails at `others`: then no `mu` gives a Hopf point.
    pub fn check_applies(&mut self, others: &[f64]) -> Result<()> {
        self.set_inputs(0.0, others);
        self.independent_tape
            .evaluate(&self.inputs, &mut self.independent_values);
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

    /// Every Hopf point with `lo < mu <= hi`, increasing.
    pub fn hopf_points(&mut self, others: &[f64], lo: f64, hi: f64) -> Result<Vec<HopfPoint>> {
        self.check_applies(others)?;
        let roots = self.zero.roots(others, lo, hi);
        Ok(roots
            .into_iter()
            .filter_map(|mu| self.hopf_point_at(mu, others))
            .collect())
    }

    /// The Hopf point at a root `mu` of `Delta_(n-1)`, if Liu's other conditions hold there;
    /// `omega^2 = a_n Delta_(n-3) / Delta_(n-2)` from the same evaluation.
    fn hopf_point_at(&mut self, mu: f64, others: &[f64]) -> Option<HopfPoint> {
        self.set_inputs(mu, others);
        self.quantities.evaluate(&self.inputs, &mut self.values);
        let v = &self.values;
        if !self.positive_at.iter().all(|&k| v[k] > 0.0) {
            return None;
        }
        let top: f64 = self.numerator_at.iter().map(|&k| v[k]).product();
        let bottom = self.denominator_at.map_or(1.0, |k| v[k]);
        Some(HopfPoint {
            mu,
            omega: (top / bottom).sqrt(),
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
