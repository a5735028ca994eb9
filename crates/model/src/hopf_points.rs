//! Every Hopf point of a model along one parameter: the roots of `Delta_(n-1)` (the exact
//! compiled minor; for a numeric-only equilibrium, the numeric one) at which Liu's other
//! conditions hold, then checked against the eigenvalues, with `alpha = d Re(lambda) / d mu`
//! and Kuznetsov's first Lyapunov coefficient.

use crate::linear::ModelAnalysis;
use crate::model::Model;
use hopf_derive::{liu_quantities, omega_squared_quantities};
use nalgebra::{Complex, DMatrix};

use super::compiled::CompiledModel;
use super::quantities::{numeric_quantities, CompiledQuantities, Quantities};
use crate::error::{Error, Result};
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_eval::roots::{brent, real_roots};
use hopf_eval::{HopfKind, HopfNormalForm};

/// One Hopf point of a model.
#[derive(Clone, Debug)]
pub struct ModelHopfPoint {
    /// The parameter's value.
    pub value: f64,
    /// `omega` from Liu's `omega^2` formula.
    pub omega: f64,
    /// `d Re(lambda) / d parameter` (central differences of the Jacobian along the
    /// equilibrium, projected on the eigenvectors).
    pub alpha: f64,
    /// The normal form there (`l1`, `c1`, eigenvectors).
    pub normal_form: HopfNormalForm,
    /// The classification by `l1`.
    pub kind: HopfKind,
    /// The states at the equilibrium.
    pub equilibrium: Vec<f64>,
    /// The eigenvalue of the Jacobian nearest `i omega` (the cross-check).
    pub eigenvalue: Complex<f64>,
    /// All parameter values there.
    pub parameters: Vec<f64>,
}

/// A search along parameter `parameter` (an index into the model's parameters) in `(lo, hi)`.
#[derive(Clone, Debug)]
pub struct HopfSearch {
    /// The parameter's index.
    pub parameter: usize,
    /// Every parameter's value (the searched one is overwritten).
    pub values: Vec<f64>,
    /// The open interval searched.
    pub lo: f64,
    /// Its upper end.
    pub hi: f64,
}

/// Points of the scan where no polynomial in the parameter is at hand: a linear grid of 4000
/// and a signed log grid (16 a decade from 1e-10 to 1e9) inside `(lo, hi)`.
fn scan_points(lo: f64, hi: f64) -> Vec<f64> {
    let mut xs: Vec<f64> = (0..=4000)
        .map(|k| lo + (hi - lo) * k as f64 / 4000.0)
        .collect();
    for k in -160..=144 {
        let x = 10f64.powf(k as f64 / 16.0);
        xs.extend([x, -x]);
    }
    xs.push(0.0);
    xs.retain(|x| *x > lo && *x < hi);
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    xs
}

/// The Hopf-point finder of one model.
#[derive(Clone, Debug)]
pub struct ModelHopfSolver {
    compiled: CompiledModel,
    quantities: Option<CompiledQuantities>,
    /// `Delta_(n-1)(D J)` as coefficients in each parameter (where it is a polynomial in the
    /// parameters alone), compiled lazily per searched parameter.
    analysis: Option<ModelAnalysis>,
    n: usize,
    parameter_names: Vec<String>,
}

impl ModelHopfSolver {
    /// The solver of `model`; `analysis` (the exact one) where the equilibrium is exact.
    pub fn new(model: &Model, analysis: Option<&ModelAnalysis>) -> Result<ModelHopfSolver> {
        let compiled = CompiledModel::new(model)?;
        let names: Vec<&str> = compiled.input_names().iter().map(String::as_str).collect();
        let quantities = analysis
            .map(|a| CompiledQuantities::new(a, &names))
            .transpose()?;
        Ok(ModelHopfSolver {
            n: model.states.len(),
            compiled,
            quantities,
            analysis: analysis.cloned(),
            parameter_names: model.parameters.clone(),
        })
    }

    /// The compiled model.
    pub fn compiled(&mut self) -> &mut CompiledModel {
        &mut self.compiled
    }

    /// The quantities of `J` at the parameter values `values`.
    pub fn quantities(&mut self, values: &[f64]) -> Result<Quantities> {
        let mut q = Quantities::default();
        match &mut self.quantities {
            Some(c) => {
                let x = self.compiled.parameter_point(values)?;
                c.evaluate(&x, &mut q);
            }
            None => {
                let x = self.compiled.point(values)?;
                q = numeric_quantities(&self.compiled.jacobian(&x));
            }
        }
        Ok(q)
    }

    fn zero_minor(&mut self, values: &[f64]) -> f64 {
        let k = self.n - 1;
        self.quantities(values)
            .map_or(f64::NAN, |q| q.minors[k - 1])
    }

    /// The candidate roots of `Delta_(n-1)` along the search.
    fn candidates(&mut self, search: &HopfSearch) -> Result<Vec<f64>> {
        let name = self.parameter_names[search.parameter].clone();
        if let Some(a) = &self.analysis {
            let zero = &a.hurwitz.minors[self.n - 2];
            let polynomial = self.compiled.input_names()[self.n + self.parameter_names.len()..]
                .iter()
                .all(|r| zero.degree_in(r) == 0);
            if polynomial {
                let parts = zero.coefficients_in_var(&name);
                let outputs: Vec<Output> = parts
                    .iter()
                    .enumerate()
                    .map(|(k, c)| Output::poly(&format!("c{k}"), c.clone()))
                    .collect();
                let names: Vec<&str> = self
                    .compiled
                    .input_names()
                    .iter()
                    .map(String::as_str)
                    .collect();
                let mut e = Evaluator::new(&compile(&outputs, &names, &[PI])?);
                let x = self.compiled.parameter_point(&search.values)?;
                let mut c = vec![0.0; outputs.len()];
                e.evaluate(&x, &mut c);
                return Ok(real_roots(&c, search.lo, search.hi, 1e-15));
            }
        }
        let mut values = search.values.clone();
        let mut g = |mu: f64| -> Result<f64> {
            values[search.parameter] = mu;
            Ok(self.zero_minor(&values))
        };
        let xs = scan_points(search.lo, search.hi);
        let gs: Vec<f64> = xs.iter().map(|&x| g(x)).collect::<Result<_>>()?;
        let mut roots = Vec::new();
        for k in 1..xs.len() {
            let (a, b) = (gs[k - 1], gs[k]);
            // A grid point where the minor is exactly zero is a root when the sign changes
            // across it.
            if b == 0.0 && k + 1 < xs.len() && a * gs[k + 1] < 0.0 {
                roots.push(xs[k]);
            }
            if a.is_finite() && b.is_finite() && a * b < 0.0 {
                let r: Result<f64> = brent(&mut g, xs[k - 1], xs[k], 1e-15);
                if let Ok(r) = r {
                    roots.push(r);
                }
            }
        }
        Ok(roots)
    }

    /// Every Hopf point of the search, in increasing order of the parameter.
    pub fn hopf_points(&mut self, search: &HopfSearch) -> Result<Vec<ModelHopfPoint>> {
        let (_, positive) =
            liu_quantities(self.n).ok_or(Error::Eval(hopf_eval::Error::NoComplexPair))?;
        let (top, bottom) =
            omega_squared_quantities(self.n).ok_or(Error::Eval(hopf_eval::Error::NoComplexPair))?;
        let mut points = Vec::new();
        for mu in self.candidates(search)? {
            let mut values = search.values.clone();
            values[search.parameter] = mu;
            let Ok(q) = self.quantities(&values) else {
                continue;
            };
            if !q.denominator.is_finite() || q.denominator == 0.0 {
                continue;
            }
            let liu = positive
                .iter()
                .all(|c| *c.of(&q.coefficients, &q.minors) > 0.0);
            if !liu {
                continue;
            }
            let mut w2: f64 = top
                .iter()
                .map(|c| *c.of(&q.coefficients, &q.minors))
                .product();
            if let Some(b) = &bottom {
                w2 /= *b.of(&q.coefficients, &q.minors);
            }
            if w2.is_nan() || w2 <= 0.0 {
                continue;
            }
            points.push(self.describe(search.parameter, values, w2.sqrt())?);
        }
        Ok(points)
    }

    /// The eigenvalue check, `alpha`, `l1` and the kind at a Hopf point.
    fn describe(
        &mut self,
        parameter: usize,
        values: Vec<f64>,
        omega: f64,
    ) -> Result<ModelHopfPoint> {
        let x = self.compiled.point(&values)?;
        let n = self.n;
        let j = self.compiled.jacobian(&x);
        let forms = self.compiled.forms(&x);
        let normal_form = HopfNormalForm::at(&j, &forms)?;
        let eigenvalue = hopf_eval::eigenvalues(&j)
            .into_iter()
            .min_by(|a, b| {
                (a - Complex::new(0.0, omega))
                    .norm()
                    .total_cmp(&(b - Complex::new(0.0, omega)).norm())
            })
            .ok_or(Error::Eval(hopf_eval::Error::NoComplexPair))?;
        let mu = values[parameter];
        let h = 1e-6 * mu.abs().max(1e-3);
        let jacobian_at = |s: &mut CompiledModel, m: f64| -> Result<DMatrix<f64>> {
            let mut v = values.clone();
            v[parameter] = m;
            let p = s.point_from(&v, &x[..n])?;
            Ok(s.jacobian(&p))
        };
        let dj = (jacobian_at(&mut self.compiled, mu + h)?
            - jacobian_at(&mut self.compiled, mu - h)?)
            / (2.0 * h);
        let dj = dj.map(|v| Complex::new(v, 0.0));
        let alpha = (normal_form.left.transpose() * (dj * &normal_form.right))[(0, 0)].re;
        let kind = HopfKind::of(&normal_form, alpha);
        Ok(ModelHopfPoint {
            value: mu,
            omega,
            alpha,
            kind,
            equilibrium: x[..n].to_vec(),
            eigenvalue,
            normal_form,
            parameters: values,
        })
    }
}
