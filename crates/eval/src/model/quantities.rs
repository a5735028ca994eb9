//! The criterion's quantities of a model at a parameter point: the coefficients `a_k` and the
//! Hurwitz minors `Delta_k` of the Jacobian at the equilibrium. From the compiled exact
//! analysis (`a_k(J) = a_k(D J) / D^k`, `Delta_k(J) = Delta_k(D J) / D^(k(k+1)/2)`), or, for a
//! model with a numeric equilibrium only, from the numeric Jacobian.

use hopf_derive::model::ModelAnalysis;
use hopf_poly::Poly;
use nalgebra::DMatrix;

use crate::compile::{compile, Evaluator, Output, PI};
use crate::error::Result;

/// `a_0..a_n`, `Delta_1..Delta_n` of the Jacobian at one point, with the rounding scale of
/// each minor and of `a_n` (zero tests compare a value with its scale).
#[derive(Clone, Debug, Default)]
pub struct Quantities {
    /// `a_0..a_n` of `det(lambda I - J)`.
    pub coefficients: Vec<f64>,
    /// `Delta_1..Delta_n`.
    pub minors: Vec<f64>,
    /// For each minor, the sum of the magnitudes of its terms (its rounding scale).
    pub minor_scales: Vec<f64>,
    /// The same for `a_n`.
    pub last_scale: f64,
    /// The common denominator `D` of the Jacobian at this point (1 without one).
    pub denominator: f64,
}

/// Relative size below which a computed value counts as zero: far above the rounding error of
/// evaluating a polynomial (a small multiple of `1e-16` times its scale), far below any value
/// that decides a sign.
pub const ZERO_TOLERANCE: f64 = 1e-10;

impl Quantities {
    /// Whether minor `k` (1-based) is zero to rounding.
    pub fn minor_is_zero(&self, k: usize) -> bool {
        self.minors[k - 1].abs() <= ZERO_TOLERANCE * self.minor_scales[k - 1]
    }

    /// Whether `a_n` is zero to rounding.
    pub fn last_is_zero(&self) -> bool {
        let n = self.coefficients.len() - 1;
        self.coefficients[n].abs() <= ZERO_TOLERANCE * self.last_scale
    }
}

/// `p` with every coefficient replaced by its magnitude: at `|x|` it bounds the terms' sum.
pub(crate) fn magnitudes(p: &Poly) -> Poly {
    let terms = p
        .terms()
        .map(|(c, e)| (num_traits::Signed::abs(c), e.to_vec()))
        .collect();
    Poly::from_terms(p.vars(), terms)
}

/// The compiled exact quantities of a model: `a_0..a_n`, `Delta_1..Delta_n` of `D J` and `D`
/// (one tape), and the rounding scales of `Delta_1..Delta_n` and `a_n` (a second tape, at the
/// inputs' magnitudes).
#[derive(Clone, Debug)]
pub struct CompiledQuantities {
    n: usize,
    values: Evaluator,
    scales: Evaluator,
    value_buffer: Vec<f64>,
    scale_buffer: Vec<f64>,
    absolute: Vec<f64>,
}

impl CompiledQuantities {
    /// Compiles `a_k(D J)`, `Delta_k(D J)`, `D` and the magnitude polynomials over `inputs`.
    pub fn new(analysis: &ModelAnalysis, inputs: &[&str]) -> Result<CompiledQuantities> {
        let h = &analysis.hurwitz;
        let n = h.coefficients.len() - 1;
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
        let mut scales: Vec<Output> = h
            .minors
            .iter()
            .enumerate()
            .map(|(k, d)| Output::poly(&format!("abs_Delta_{}", k + 1), magnitudes(d)))
            .collect();
        scales.push(Output::poly("abs_an", magnitudes(&h.coefficients[n])));
        Ok(CompiledQuantities {
            n,
            value_buffer: vec![0.0; values.len()],
            scale_buffer: vec![0.0; scales.len()],
            absolute: vec![0.0; inputs.len()],
            values: Evaluator::new(&compile(&values, inputs, &[PI])?),
            scales: Evaluator::new(&compile(&scales, inputs, &[PI])?),
        })
    }

    /// The quantities of `J` at the full input vector `x`, into `q` (reused).
    pub fn evaluate(&mut self, x: &[f64], q: &mut Quantities) {
        let n = self.n;
        self.values.evaluate(x, &mut self.value_buffer);
        for (a, b) in self.absolute.iter_mut().zip(x) {
            *a = b.abs();
        }
        self.scales.evaluate(&self.absolute, &mut self.scale_buffer);
        let (v, w) = (&self.value_buffer, &self.scale_buffer);
        let d = v[2 * n + 1];
        q.coefficients.clear();
        q.coefficients
            .extend((0..=n).map(|k| v[k] / d.powi(k as i32)));
        q.minors.clear();
        q.minors
            .extend((1..=n).map(|k| v[n + k] / d.powi((k * (k + 1) / 2) as i32)));
        q.minor_scales.clear();
        q.minor_scales
            .extend((1..=n).map(|k| w[k - 1] / d.abs().powi((k * (k + 1) / 2) as i32)));
        q.last_scale = w[n] / d.abs().powi(n as i32);
        q.denominator = d;
    }
}

/// `a_0..a_n` of `det(lambda I - m)` by the Faddeev-LeVerrier recursion (small `n`).
pub fn numeric_charpoly(m: &DMatrix<f64>) -> Vec<f64> {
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
pub fn numeric_minors(a: &[f64]) -> Vec<f64> {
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

/// Quantities from a numeric Jacobian (scales: the magnitudes of the coefficients involved).
pub fn numeric_quantities(j: &DMatrix<f64>) -> Quantities {
    let coefficients = numeric_charpoly(j);
    let minors = numeric_minors(&coefficients);
    let magnitude: Vec<f64> = coefficients.iter().map(|c| c.abs()).collect();
    let minor_scales = numeric_minors(&magnitude)
        .iter()
        .map(|m| m.abs().max(f64::MIN_POSITIVE))
        .collect();
    Quantities {
        last_scale: magnitude[magnitude.len() - 1].max(f64::MIN_POSITIVE),
        coefficients,
        minors,
        minor_scales,
        denominator: 1.0,
    }
}
