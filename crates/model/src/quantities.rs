//! The criterion's quantities of a model at a parameter point: the coefficients `a_k` and the
//! Hurwitz minors `Delta_k` of the Jacobian at the equilibrium. From the compiled exact
//! analysis (`a_k(J) = a_k(D J) / D^k`, `Delta_k(J) = Delta_k(D J) / D^(k(k+1)/2)`), or, for a
//! model with a numeric equilibrium only, from the numeric Jacobian.

use crate::linear::ModelAnalysis;
use nalgebra::DMatrix;

use crate::error::Result;
use hopf_eval::compile::{compile, Evaluator, Output, PI};

/// `a_0..a_n`, `Delta_1..Delta_n` of the Jacobian at one point.
#[derive(Clone, Debug, Default)]
pub struct Quantities {
    /// `a_0..a_n` of `det(lambda I - J)`.
    pub coefficients: Vec<f64>,
    /// `Delta_1..Delta_n`.
    pub minors: Vec<f64>,
    /// The common denominator `D` of the Jacobian at this point (1 without one).
    pub denominator: f64,
}

/// The compiled exact quantities of a model: `a_0..a_n`, `Delta_1..Delta_n` of `D J` and `D`,
/// in one tape.
#[derive(Clone, Debug)]
pub struct CompiledQuantities {
    n: usize,
    values: Evaluator,
    buffer: Vec<f64>,
}

impl CompiledQuantities {
    /// Compiles `a_k(D J)`, `Delta_k(D J)` and `D` over `inputs`.
    pub fn new(analysis: &ModelAnalysis, inputs: &[&str]) -> Result<CompiledQuantities> {
        let h = &analysis.hurwitz;
        let mut values: Vec<Output> = Vec::new();
        for (k, a) in h.coefficients.iter().enumerate() {
            values.push(Output::poly(&format!("a{k}"), a.clone()));
        }
        for (k, d) in h.minors.iter().enumerate() {
            values.push(Output::poly(&format!("Delta_{}", k + 1), d.clone()));
        }
        values.push(Output::poly(
            "D",
            analysis.linearisation.denominator.clone(),
        ));
        Ok(CompiledQuantities {
            n: h.coefficients.len() - 1,
            buffer: vec![0.0; values.len()],
            values: Evaluator::new(&compile(&values, inputs, &[PI])?),
        })
    }

    /// The quantities of `J` at the full input vector `x`, into `q` (reused).
    pub fn evaluate(&mut self, x: &[f64], q: &mut Quantities) {
        let n = self.n;
        self.values.evaluate(x, &mut self.buffer);
        let v = &self.buffer;
        let d = v[2 * n + 1];
        q.coefficients.clear();
        q.coefficients
            .extend((0..=n).map(|k| v[k] / d.powi(k as i32)));
        q.minors.clear();
        q.minors
            .extend((1..=n).map(|k| v[n + k] / d.powi((k * (k + 1) / 2) as i32)));
        q.denominator = d;
    }
}

/// `a_0..a_n` of `det(lambda I - m)` by the Faddeev-LeVerrier recursion (small `n`).
fn numeric_charpoly(m: &DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut a = vec![1.0];
    let mut mk = DMatrix::<f64>::zeros(n, n);
    for k in 1..=n {
        let ak_prev = a[k - 1];
        let shifted = &mk + DMatrix::<f64>::identity(n, n) * ak_prev;
        mk = m * shifted;
        a.push(-mk.trace() / k as f64);
    }
    a
}

/// `Delta_1..Delta_n` of coefficients `a_0..a_n`, numerically (leading minors of the Hurwitz
/// matrix by LU).
fn numeric_minors(a: &[f64]) -> Vec<f64> {
    let n = a.len() - 1;
    let h = DMatrix::from_fn(n, n, |r, c| {
        let index = 2 * (r + 1) as isize - (c + 1) as isize;
        if (0..=n as isize).contains(&index) {
            a[index as usize]
        } else {
            0.0
        }
    });
    (1..=n)
        .map(|k| h.view((0, 0), (k, k)).into_owned().determinant())
        .collect()
}

/// Quantities from a numeric Jacobian.
pub fn numeric_quantities(j: &DMatrix<f64>) -> Quantities {
    let coefficients = numeric_charpoly(j);
    Quantities {
        minors: numeric_minors(&coefficients),
        coefficients,
        denominator: 1.0,
    }
}
