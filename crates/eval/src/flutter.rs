//! Flutter solvers for the N-mode panel at given `p2`, `R_T`: the closed form (N = 2), the
//! algebraic criterion on compiled Hurwitz minors, and the eigenvalue and bialternate baselines.

use hopf_derive::{characteristic_coefficients, hurwitz_minors, PanelModel, TwoModeFlutter};
use hopf_poly::PolyMatrix;
use nalgebra::DMatrix;

use crate::bialternate::bialternate_determinant;
use crate::compile::{compile, Evaluator, Output};
use crate::eigen::{numeric_matrix, PanelPoint};
use crate::error::{Error, Result};
use crate::roots::{bisect, bracket_by_doubling, bracket_by_scan, brent};

/// How the flutter point is found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The derived `p1_cr` and `omega` formulas (N = 2 only), compiled.
    ClosedForm,
    /// The algebraic criterion: the smallest `p1` where `Delta_(n-1) = 0` with Theorem 2's other
    /// conditions, on the compiled minors; omega from Theorem 3.
    Hurwitz,
    /// Eigenvalues on a scan of `p1` with step 1, then bisection to 1e-12 relative.
    Eigen,
    /// Eigenvalues, bracketing by doubling, Brent's method on the largest real part.
    EigenBrent,
    /// `det(2A (.) I)` located like `EigenBrent`.
    Bialternate,
}

impl Method {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::ClosedForm => "closed-form",
            Method::Hurwitz => "hurwitz",
            Method::Eigen => "eigen",
            Method::EigenBrent => "eigen-brent",
            Method::Bialternate => "bialternate",
        }
    }
}

/// A flutter point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlutterPoint {
    /// Critical aerodynamic pressure p1_cr.
    pub p1_cr: f64,
    /// Flutter frequency omega (dimensionless, per tau).
    pub omega: f64,
}

/// Relative tolerance of every root search.
pub const TOLERANCE: f64 = 1e-13;

/// The Jacobian as `A0 + p1 B` in floating point (it is linear in p1).
#[derive(Clone, Debug)]
pub struct LinearJacobian {
    a0: DMatrix<f64>,
    b: DMatrix<f64>,
}

impl LinearJacobian {
    /// `A(p1)` of `jacobian` at `p2`, `R_T`.
    pub fn new(jacobian: &PolyMatrix, p2: f64, r_t: f64) -> Result<LinearJacobian> {
        let a0 = numeric_matrix(jacobian, PanelPoint { p1: 0.0, p2, r_t })?;
        let a1 = numeric_matrix(jacobian, PanelPoint { p1: 1.0, p2, r_t })?;
        Ok(LinearJacobian { b: &a1 - &a0, a0 })
    }

    /// `A(p1)`.
    pub fn at(&self, p1: f64) -> DMatrix<f64> {
        &self.a0 + &self.b * p1
    }

    /// The largest real part of the eigenvalues at `p1`.
    pub fn abscissa(&self, p1: f64) -> f64 {
        crate::eigen::spectral_abscissa(&self.at(p1))
    }

    /// The imaginary part of the eigenvalue closest to the imaginary axis (upper half plane).
    pub fn crossing_frequency(&self, p1: f64) -> f64 {
        self.at(p1)
            .complex_eigenvalues()
            .iter()
            .filter(|z| z.im >= 0.0)
            .min_by(|a, b| a.re.abs().total_cmp(&b.re.abs()))
            .map_or(f64::NAN, |z| z.im)
    }
}

/// The eigenvalue baseline: scan `p1` with step 1, bisect on stability.
pub fn eigen_scan(j: &LinearJacobian) -> Result<FlutterPoint> {
    let stable = |p1: f64| Ok(j.abscissa(p1) < 0.0);
    let bracket = bracket_by_scan(1.0, stable)?;
    let p1_cr = bisect(bracket, 1e-12, stable)?;
    Ok(FlutterPoint { p1_cr, omega: j.crossing_frequency(p1_cr) })
}

/// The strongest eigenvalue baseline: bracket by doubling, Brent on the largest real part.
pub fn eigen_brent(j: &LinearJacobian) -> Result<FlutterPoint> {
    let bracket = bracket_by_doubling(|p1| Ok(j.abscissa(p1) < 0.0))?;
    let p1_cr = brent(|p1| Ok(j.abscissa(p1)), bracket.lo, bracket.hi, TOLERANCE)?;
    Ok(FlutterPoint { p1_cr, omega: j.crossing_frequency(p1_cr) })
}

/// The bialternate test function, bracketed by doubling and refined by Brent.
pub fn bialternate(j: &LinearJacobian) -> Result<FlutterPoint> {
    let f = |p1: f64| bialternate_determinant(&j.at(p1));
    let start = f(0.0).signum();
    let bracket = bracket_by_doubling(|p1| Ok(f(p1).signum() == start))?;
    let p1_cr = brent(|p1| Ok(f(p1)), bracket.lo, bracket.hi, TOLERANCE)?;
    Ok(FlutterPoint { p1_cr, omega: j.crossing_frequency(p1_cr) })
}

/// The 2-mode closed form, compiled: `p1_cr = sqrt(p1_cr^2(p2, R_T))`, `omega = sqrt(Q/2)`.
#[derive(Clone, Debug)]
pub struct ClosedFormSolver {
    evaluator: Evaluator,
}

impl ClosedFormSolver {
    /// Derives and compiles the closed forms.
    pub fn new() -> Result<ClosedFormSolver> {
        let f = TwoModeFlutter::derive()?;
        let tape = compile(
            &[
                Output::sqrt_of("flutter_p1_cr", f.p1_cr_squared),
                Output::sqrt_of("flutter_omega", f.omega_squared),
            ],
            &["p1", "p2", "R_T"],
        )?;
        Ok(ClosedFormSolver { evaluator: Evaluator::new(&tape) })
    }

    /// The flutter point at `p2`, `R_T`.
    pub fn solve(&mut self, p2: f64, r_t: f64) -> Result<FlutterPoint> {
        let mut out = [0.0; 2];
        self.evaluator.evaluate(&[0.0, p2, r_t], &mut out);
        if !out[0].is_finite() || !out[1].is_finite() {
            return Err(Error::NoFlutter(format!("the closed form has no real value at p2 = {p2}, R_T = {r_t}")));
        }
        Ok(FlutterPoint { p1_cr: out[0], omega: out[1] })
    }
}

/// The algebraic criterion on compiled polynomials: outputs are `Delta_(n-1)`, then `a_1..a_n`,
/// then `Delta_1..Delta_(n-2)`.
#[derive(Clone, Debug)]
pub struct HurwitzSolver {
    evaluator: Evaluator,
    n: usize,
    values: Vec<f64>,
}

impl HurwitzSolver {
    /// Derives the characteristic polynomial and minors of the N-mode Jacobian and compiles them.
    pub fn new(modes: usize) -> Result<HurwitzSolver> {
        let jacobian = PanelModel::new(modes)?.jacobian();
        let a = characteristic_coefficients(&jacobian)?;
        let d = hurwitz_minors(&a)?;
        HurwitzSolver::from_polynomials(&a, &d)
    }

    /// Compiles given coefficients `a0..an` and minors `Delta_1..Delta_n` (in `p1, p2, R_T, pi`).
    pub fn from_polynomials(a: &[hopf_poly::Poly], d: &[hopf_poly::Poly]) -> Result<HurwitzSolver> {
        let n = a.len() - 1;
        let mut outputs = vec![Output::poly("delta_n_minus_1", d[n - 2].clone())];
        outputs.extend((1..=n).map(|k| Output::poly(&format!("a{k}"), a[k].clone())));
        outputs.extend((1..n - 1).map(|k| Output::poly(&format!("delta{k}"), d[k - 1].clone())));
        let tape = compile(&outputs, &["p1", "p2", "R_T"])?;
        let count = outputs.len();
        Ok(HurwitzSolver { evaluator: Evaluator::new(&tape), n, values: vec![0.0; count] })
    }

    fn evaluate(&mut self, p1: f64, p2: f64, r_t: f64) -> &[f64] {
        self.evaluator.evaluate(&[p1, p2, r_t], &mut self.values);
        &self.values
    }

    /// Routh-Hurwitz stability: every `a_i > 0` and every `Delta_i > 0` (i < n).
    fn stable(&mut self, p1: f64, p2: f64, r_t: f64) -> bool {
        self.evaluate(p1, p2, r_t).iter().all(|&v| v > 0.0)
    }

    /// The flutter point at `p2`, `R_T`: the smallest `p1 > 0` with `Delta_(n-1) = 0` where
    /// Theorem 2 holds (a neutral saddle, with some `a_i <= 0`, is not taken).
    pub fn solve(&mut self, p2: f64, r_t: f64) -> Result<FlutterPoint> {
        let bracket = bracket_by_doubling(|p1| Ok(self.stable(p1, p2, r_t)))?;
        let at_hi = self.evaluate(bracket.hi, p2, r_t).to_vec();
        let n = self.n;
        if at_hi[0] > 0.0 {
            // Stability was lost through another condition (e.g. a_n = 0: divergence).
            let failing = if at_hi[n] <= 0.0 { "a_n = 0 (a real eigenvalue crosses zero: divergence)" } else { "a condition other than Delta_(n-1)" };
            return Err(Error::NoFlutter(format!(
                "the flat panel loses stability between p1 = {} and {} through {failing}, not by a Hopf bifurcation",
                bracket.lo, bracket.hi
            )));
        }
        let p1_cr = brent(|p1| Ok(self.evaluate(p1, p2, r_t)[0]), bracket.lo, bracket.hi, TOLERANCE)?;
        let v = self.evaluate(p1_cr, p2, r_t).to_vec();
        if !theorem2_holds(&v[1..=n], &v[n + 1..]) {
            return Err(Error::NoFlutter(format!("Delta_(n-1) vanishes at p1 = {p1_cr} but Theorem 2's other conditions fail there")));
        }
        // Theorem 3: omega^2 = Delta_(n-3) / Delta_(n-2) * a_n, with Delta_0 = Delta_(-1) = 1.
        let minor = |k: isize| if k <= 0 { 1.0 } else { v[n + k as usize] };
        let omega = (minor(n as isize - 3) / minor(n as isize - 2) * v[n]).sqrt();
        Ok(FlutterPoint { p1_cr, omega })
    }
}

/// Theorem 2 without `Delta_(n-1) = 0` (checked by the caller): `a_1..a_n > 0` and
/// `Delta_i > 0` for `i = n-3, n-5, ... >= 1`. `deltas` holds `Delta_1..Delta_(n-2)`.
pub fn theorem2_holds(a: &[f64], deltas: &[f64]) -> bool {
    let n = a.len();
    let positive_coefficients = a.iter().all(|&x| x > 0.0);
    let minors_ok = (1..=n.saturating_sub(3)).rev().step_by(2).all(|i| deltas[i - 1] > 0.0);
    positive_coefficients && minors_ok
}
