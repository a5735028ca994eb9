//! A model compiled to f64: right-hand sides, derivative tensors, root symbols and the
//! equilibrium (exact formulas, or Newton's method from a starting point), over one input
//! vector `[states | parameters | root symbols]`.

use crate::model::{algebra_error, Equilibrium, Model};
use crate::taylor::TensorEntry;
use hopf_poly::RationalFunction;
use nalgebra::{Complex, DMatrix, DVector};

use crate::error::{Error, NoEquilibrium, Result};
use hopf_eval::compile::{compile, Evaluator, Output, PI};

/// The most steps of Newton's method towards a numeric equilibrium.
const NEWTON_STEPS: usize = 100;
use hopf_eval::Trilinear;

/// Rational functions compiled as numerator and denominator pairs.
#[derive(Clone, Debug)]
pub(crate) struct CompiledQuotients {
    evaluator: Evaluator,
    values: Vec<f64>,
}

impl CompiledQuotients {
    pub(crate) fn new(fs: &[&RationalFunction], inputs: &[&str]) -> Result<CompiledQuotients> {
        let outputs: Vec<Output> = fs
            .iter()
            .enumerate()
            .flat_map(|(k, f)| {
                [
                    Output::poly(&format!("n{k}"), f.numerator().clone()),
                    Output::poly(&format!("d{k}"), f.denominator().clone()),
                ]
            })
            .collect();
        Ok(CompiledQuotients {
            values: vec![0.0; outputs.len()],
            evaluator: Evaluator::new(&compile(&outputs, inputs, &[PI])?),
        })
    }

    /// The quotients at `inputs`, into `out` (one per function).
    pub(crate) fn evaluate(&mut self, inputs: &[f64], out: &mut [f64]) {
        self.evaluator.evaluate(inputs, &mut self.values);
        for (o, pair) in out.iter_mut().zip(self.values.chunks_exact(2)) {
            *o = pair[0] / pair[1];
        }
    }
}

/// A derivative tensor: its non-zero entries' indices and their compiled values.
#[derive(Clone, Debug)]
struct CompiledTensor {
    indices: Vec<Vec<usize>>,
    values: CompiledQuotients,
    at: Vec<f64>,
}

impl CompiledTensor {
    fn new(entries: &[TensorEntry], inputs: &[&str]) -> Result<CompiledTensor> {
        let fs: Vec<&RationalFunction> = entries.iter().map(|e| &e.value).collect();
        Ok(CompiledTensor {
            indices: entries.iter().map(|e| e.index.clone()).collect(),
            values: CompiledQuotients::new(&fs, inputs)?,
            at: vec![0.0; entries.len()],
        })
    }

    fn evaluate(&mut self, inputs: &[f64]) {
        self.values.evaluate(inputs, &mut self.at);
    }
}

/// A model ready for numbers.
///
/// ```
/// use hopf_model::Model;
/// use hopf_model::CompiledModel;
/// let m = Model::from_toml("[model]\nstates = [\"x\"]\nparameters = [\"a\"]\n\
///     [equations]\nx = \"a - x\"\n[equilibrium]\nx = \"a\"\n").unwrap();
/// let mut c = CompiledModel::new(&m).unwrap();
/// let point = c.point(&[2.0]).unwrap();
/// assert_eq!(point[0], 2.0); // x* = a
/// ```
#[derive(Clone, Debug)]
pub struct CompiledModel {
    states: usize,
    parameters: usize,
    rhs: CompiledQuotients,
    jacobian: CompiledTensor,
    second: CompiledTensor,
    third: CompiledTensor,
    roots: Option<Evaluator>,
    equilibrium: Option<CompiledQuotients>,
    initial: Vec<f64>,
    names: Vec<String>,
    root_names: Vec<String>,
}

impl CompiledModel {
    /// Compiles `model`'s right-hand sides, derivative tensors, root symbols and equilibrium.
    pub fn new(model: &Model) -> Result<CompiledModel> {
        let names: Vec<String> = model
            .vars()
            .names()
            .iter()
            .filter(|n| n.as_str() != crate::model::PI_NAME)
            .cloned()
            .collect();
        let inputs: Vec<&str> = names.iter().map(String::as_str).collect();
        let taylor = model.taylor_terms()?;
        let equations: Vec<&RationalFunction> = model.equations.iter().collect();
        let roots = if model.roots.is_empty() {
            None
        } else {
            let outputs: Vec<Output> = model
                .roots
                .iter()
                .map(|r| Output::poly(&r.name, r.square.clone()))
                .collect();
            Some(Evaluator::new(&compile(&outputs, &inputs, &[PI])?))
        };
        let (equilibrium, initial) = match &model.equilibrium {
            Equilibrium::Exact(e) => {
                let fs: Vec<&RationalFunction> = e.iter().collect();
                (Some(CompiledQuotients::new(&fs, &inputs)?), Vec::new())
            }
            Equilibrium::Numeric(start) => (None, start.clone()),
        };
        Ok(CompiledModel {
            states: model.states.len(),
            parameters: model.parameters.len(),
            rhs: CompiledQuotients::new(&equations, &inputs)?,
            jacobian: CompiledTensor::new(&taylor.jacobian, &inputs)?,
            second: CompiledTensor::new(&taylor.second, &inputs)?,
            third: CompiledTensor::new(&taylor.third, &inputs)?,
            roots,
            equilibrium,
            initial,
            root_names: model.roots.iter().map(|r| r.name.clone()).collect(),
            names,
        })
    }

    /// The number of states.
    pub fn dimension(&self) -> usize {
        self.states
    }

    /// The number of root symbols.
    pub fn root_count(&self) -> usize {
        self.root_names.len()
    }

    /// The squares of the root symbols at `m` points (`inputs` input-major, `squares`
    /// output-major); nothing without root symbols.
    pub fn root_squares_batch(&mut self, inputs: &[f64], squares: &mut Vec<f64>, m: usize) {
        if let Some(roots) = &mut self.roots {
            squares.resize(self.root_names.len() * m, 0.0);
            roots.evaluate_batch(inputs, squares);
        }
    }

    /// The input vector's names: states, parameters, root symbols.
    pub fn input_names(&self) -> &[String] {
        &self.names
    }

    /// `[0 | parameters | root symbols]` for `parameters`, or why the equilibrium does not
    /// exist there (a root's square is negative).
    pub fn parameter_point(&mut self, parameters: &[f64]) -> Result<Vec<f64>> {
        let mut x = vec![0.0; self.names.len()];
        x[self.states..self.states + self.parameters].copy_from_slice(parameters);
        if let Some(roots) = &mut self.roots {
            let mut squares = vec![0.0; self.root_names.len()];
            roots.evaluate(&x, &mut squares);
            for (k, (s2, name)) in squares.iter().zip(&self.root_names).enumerate() {
                if s2.is_nan() || *s2 < 0.0 {
                    return Err(Error::NoEquilibrium(NoEquilibrium::NegativeSquare {
                        root: name.clone(),
                        square: *s2,
                    }));
                }
                x[self.states + self.parameters + k] = s2.sqrt();
            }
        }
        Ok(x)
    }

    /// The full input vector at the equilibrium for `parameters`: exact formulas, or Newton's
    /// method from the model's starting point.
    pub fn point(&mut self, parameters: &[f64]) -> Result<Vec<f64>> {
        let start = self.initial.clone();
        self.point_from(parameters, &start)
    }

    /// Like [`CompiledModel::point`], Newton's method (if needed) starting from `guess`.
    pub fn point_from(&mut self, parameters: &[f64], guess: &[f64]) -> Result<Vec<f64>> {
        let mut x = self.parameter_point(parameters)?;
        let n = self.states;
        match &mut self.equilibrium {
            Some(e) => {
                let mut values = vec![0.0; n];
                e.evaluate(&x, &mut values);
                if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                    return Err(Error::NoEquilibrium(NoEquilibrium::NotFinite {
                        state: k + 1,
                    }));
                }
                x[..n].copy_from_slice(&values);
                Ok(x)
            }
            None => {
                x[..n].copy_from_slice(guess);
                self.newton(&mut x)?;
                Ok(x)
            }
        }
    }

    /// Newton's method on `f(x) = 0` with step halving; `x` holds the states on entry and exit.
    fn newton(&mut self, x: &mut [f64]) -> Result<()> {
        let n = self.states;
        let mut f = vec![0.0; n];
        let norm = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>().sqrt();
        self.rhs(x, &mut f);
        for _ in 0..NEWTON_STEPS {
            let scale = 1.0 + norm(&x[..n]);
            if norm(&f) <= 1e-13 * scale {
                return Ok(());
            }
            let j = self.jacobian(x);
            let step = j
                .lu()
                .solve(&DVector::from_column_slice(&f))
                .ok_or(Error::NoEquilibrium(NoEquilibrium::SingularJacobian))?;
            let before = norm(&f);
            let mut t = 1.0;
            let old: Vec<f64> = x[..n].to_vec();
            loop {
                for k in 0..n {
                    x[k] = old[k] - t * step[k];
                }
                self.rhs(x, &mut f);
                if norm(&f) < before || t < 1e-6 {
                    break;
                }
                t /= 2.0;
            }
        }
        Err(Error::NoEquilibrium(NoEquilibrium::NotConverged {
            steps: NEWTON_STEPS,
        }))
    }

    /// `f(x)` at the full input vector `x`.
    pub fn rhs(&mut self, x: &[f64], out: &mut [f64]) {
        self.rhs.evaluate(x, out);
    }

    /// The Jacobian `d f / d x` at the full input vector `x`.
    pub fn jacobian(&mut self, x: &[f64]) -> DMatrix<f64> {
        self.jacobian.evaluate(x);
        let mut m = DMatrix::zeros(self.states, self.states);
        for (ix, v) in self.jacobian.indices.iter().zip(&self.jacobian.at) {
            m[(ix[0], ix[1])] = *v;
        }
        m
    }

    /// The multilinear forms `B`, `C` of the model at the full input vector `x`.
    pub fn forms(&mut self, x: &[f64]) -> ModelForms {
        self.second.evaluate(x);
        self.third.evaluate(x);
        let (second, third) = (entries(&self.second), entries(&self.third));
        ModelForms {
            n: self.states,
            magnitudes: form_magnitudes(&second, &third),
            second,
            third,
        }
    }
}

/// `d f / d p` and `d J / d p` at fixed states, for one parameter `p`, compiled.
#[derive(Clone, Debug)]
pub struct ParameterDerivative {
    rhs: CompiledQuotients,
    jacobian: CompiledTensor,
}

impl CompiledModel {
    /// The exact derivatives of `model`'s right-hand sides and Jacobian by its parameter
    /// `parameter` (an index into `model.parameters`), compiled over this model's inputs.
    pub fn parameter_derivative(
        &self,
        model: &Model,
        parameter: usize,
    ) -> Result<ParameterDerivative> {
        let name = &model.parameters[parameter];
        let derive = |f: &RationalFunction, by: &str| -> Result<RationalFunction> {
            let d = f
                .derivative_by(by)
                .map_err(|e| algebra_error(&format!("a derivative by {by}"), e))?;
            model.cancel(&d)
        };
        let mut rhs = Vec::new();
        let mut jacobian = Vec::new();
        for (i, f) in model.equations.iter().enumerate() {
            rhs.push(derive(f, name)?);
            for (j, state) in model.states.iter().enumerate() {
                let value = derive(&derive(f, state)?, name)?;
                if !value.is_zero() {
                    jacobian.push(TensorEntry {
                        index: vec![i, j],
                        value,
                    });
                }
            }
        }
        let inputs: Vec<&str> = self.names.iter().map(String::as_str).collect();
        let rhs: Vec<&RationalFunction> = rhs.iter().collect();
        Ok(ParameterDerivative {
            rhs: CompiledQuotients::new(&rhs, &inputs)?,
            jacobian: CompiledTensor::new(&jacobian, &inputs)?,
        })
    }

    /// `dJ/dp` along the equilibrium at the full input vector `x` (an equilibrium):
    /// `J_p + sum_k (dJ/dx_k) dx_k/dp` with `dx/dp = -J^-1 f_p` (the implicit function
    /// theorem), every term an exact derivative evaluated at `x`.
    pub fn jacobian_derivative(
        &mut self,
        d: &mut ParameterDerivative,
        x: &[f64],
    ) -> Result<DMatrix<f64>> {
        let n = self.states;
        let mut f_p = vec![0.0; n];
        d.rhs.evaluate(x, &mut f_p);
        let dx = -self
            .jacobian(x)
            .lu()
            .solve(&DVector::from_column_slice(&f_p))
            .ok_or(Error::NoEquilibrium(NoEquilibrium::SingularJacobian))?;
        let mut m = DMatrix::zeros(n, n);
        d.jacobian.evaluate(x);
        for (ix, v) in d.jacobian.indices.iter().zip(&d.jacobian.at) {
            m[(ix[0], ix[1])] += *v;
        }
        self.second.evaluate(x);
        for (ix, v) in self.second.indices.iter().zip(&self.second.at) {
            let (i, j, k) = (ix[0], ix[1], ix[2]);
            m[(i, j)] += *v * dx[k];
            if j != k {
                m[(i, k)] += *v * dx[j];
            }
        }
        Ok(m)
    }
}

/// The Frobenius norms of the second and third derivative tensors from their non-zero entries
/// (every ordering of the state indices counted): the scale of `B` and `C`.
fn form_magnitudes(second: &[(Vec<usize>, f64)], third: &[(Vec<usize>, f64)]) -> (f64, f64) {
    let norm = |t: &[(Vec<usize>, f64)]| {
        t.iter()
            .map(|(ix, v)| distinct_orderings(&ix[1..]) as f64 * v * v)
            .sum::<f64>()
            .sqrt()
    };
    (norm(second), norm(third))
}

/// How many distinct orderings the multiset `indices` has.
fn distinct_orderings(indices: &[usize]) -> usize {
    let mut orders = permutations(indices);
    orders.sort();
    orders.dedup();
    orders.len()
}

fn entries(t: &CompiledTensor) -> Vec<(Vec<usize>, f64)> {
    t.indices
        .iter()
        .cloned()
        .zip(t.at.iter().copied())
        .filter(|(_, v)| *v != 0.0)
        .collect()
}

/// `B` and `C` at one point, from the symmetric tensors' non-zero entries.
#[derive(Clone, Debug)]
pub struct ModelForms {
    n: usize,
    magnitudes: (f64, f64),
    second: Vec<(Vec<usize>, f64)>,
    third: Vec<(Vec<usize>, f64)>,
}

/// The sum over the distinct orderings of `indices` of the product of `vectors` taken at them
/// (a symmetric tensor stores each unordered index set once).
fn symmetric_product(indices: &[usize], vectors: &[&[Complex<f64>]]) -> Complex<f64> {
    let mut orders: Vec<Vec<usize>> = permutations(indices);
    orders.sort();
    orders.dedup();
    orders
        .iter()
        .map(|o| {
            o.iter()
                .zip(vectors)
                .map(|(&k, v)| v[k])
                .product::<Complex<f64>>()
        })
        .sum()
}

fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.len() <= 1 {
        return vec![items.to_vec()];
    }
    let mut out = Vec::new();
    for i in 0..items.len() {
        let mut rest = items.to_vec();
        let first = rest.remove(i);
        for mut p in permutations(&rest) {
            p.insert(0, first);
            out.push(p);
        }
    }
    out
}

impl Trilinear for ModelForms {
    fn magnitudes(&self) -> Option<(f64, f64)> {
        Some(self.magnitudes)
    }

    fn bilinear(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Option<Vec<Complex<f64>>> {
        Some(apply(self.n, &self.second, &[x, y]))
    }

    fn trilinear(
        &self,
        x: &[Complex<f64>],
        y: &[Complex<f64>],
        z: &[Complex<f64>],
    ) -> Vec<Complex<f64>> {
        apply(self.n, &self.third, &[x, y, z])
    }
}

/// The compiled fourth and fifth derivative tensors of a model: what the second Lyapunov
/// coefficient adds to [`ModelForms`].
#[derive(Clone, Debug)]
pub(crate) struct CompiledHigherForms {
    fourth: CompiledTensor,
    fifth: CompiledTensor,
}

impl CompiledModel {
    /// The fourth and fifth derivative tensors of `model` (this model's), compiled.
    pub(crate) fn higher_forms(&self, model: &Model) -> Result<CompiledHigherForms> {
        let (fourth, fifth) = model.higher_terms(&model.taylor_terms()?)?;
        let inputs: Vec<&str> = self.names.iter().map(String::as_str).collect();
        Ok(CompiledHigherForms {
            fourth: CompiledTensor::new(&fourth, &inputs)?,
            fifth: CompiledTensor::new(&fifth, &inputs)?,
        })
    }
}

impl CompiledHigherForms {
    /// `B`, `C`, `D` and `E` at the full input vector `x`, with `forms` (`B`, `C` there).
    pub(crate) fn at(&mut self, x: &[f64], forms: ModelForms) -> QuinticForms {
        self.fourth.evaluate(x);
        self.fifth.evaluate(x);
        QuinticForms {
            fourth: entries(&self.fourth),
            fifth: entries(&self.fifth),
            forms,
        }
    }
}

/// `B`, `C`, `D` and `E` of a model at one point.
#[derive(Clone, Debug)]
pub(crate) struct QuinticForms {
    forms: ModelForms,
    fourth: Vec<(Vec<usize>, f64)>,
    fifth: Vec<(Vec<usize>, f64)>,
}

/// `sum_entries value * symmetric_product(indices, vectors)`, one component per equation.
fn apply(n: usize, t: &[(Vec<usize>, f64)], vectors: &[&[Complex<f64>]]) -> Vec<Complex<f64>> {
    let mut out = vec![Complex::new(0.0, 0.0); n];
    for (ix, v) in t {
        out[ix[0]] += *v * symmetric_product(&ix[1..], vectors);
    }
    out
}

impl Trilinear for QuinticForms {
    fn magnitudes(&self) -> Option<(f64, f64)> {
        self.forms.magnitudes()
    }

    fn bilinear(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Option<Vec<Complex<f64>>> {
        self.forms.bilinear(x, y)
    }

    fn trilinear(
        &self,
        x: &[Complex<f64>],
        y: &[Complex<f64>],
        z: &[Complex<f64>],
    ) -> Vec<Complex<f64>> {
        self.forms.trilinear(x, y, z)
    }
}

impl hopf_eval::Quintilinear for QuinticForms {
    fn quadrilinear(&self, vectors: [&[Complex<f64>]; 4]) -> Vec<Complex<f64>> {
        apply(self.forms.n, &self.fourth, &vectors)
    }

    fn quintilinear(&self, vectors: [&[Complex<f64>]; 5]) -> Vec<Complex<f64>> {
        apply(self.forms.n, &self.fifth, &vectors)
    }
}
