//! Every Hopf point of a model along one parameter. The candidates are the roots of
//! `Delta_(n-1)`: for an exact model whose minor is a polynomial in the parameter, isolated on
//! its exact coefficients; otherwise sign changes of the numeric minor on a scan. By Orlando's
//! formula `Delta_(n-1)` vanishes wherever two eigenvalues sum to zero, so each candidate is
//! checked against the eigenvalues: a pair `+-i omega` makes it a Hopf point (of a stable
//! equilibrium where Liu's other conditions hold, otherwise of one with unstable roots, whose
//! number is stated); anything else (a neutral saddle `+-r`, no equilibrium, an eigenvalue off
//! the axis) is rejected with its reason, and the search goes on. At each point `alpha = Re
//! dlambda/dmu = Re(-(dP/dmu)/(dP/dlambda))` at `i omega` for `P = det(lambda I - J)`, from the
//! exact derivative of `J` in the parameter, and Kuznetsov's `l1`. A minor that
//! vanishes identically along the parameter is a family of centres, reported as such.

use crate::exact_roots::{exact_value, ExactPolynomial};
use crate::linear::ModelAnalysis;
use crate::model::Model;
use hopf_derive::{liu_quantities, omega_squared_quantities};
use nalgebra::{Complex, DMatrix};

use super::compiled::{CompiledModel, ParameterDerivative};
use super::quantities::{numeric_quantities, CompiledQuantities, Quantities};
use crate::error::{Error, Result};
use hopf_eval::roots::brent;
use hopf_eval::{format_number, HopfKind, HopfNormalForm};

/// One Hopf point of a model.
#[derive(Clone, Debug)]
pub struct ModelHopfPoint {
    /// The parameter's value.
    pub value: f64,
    /// `omega`: from Liu's `omega^2` formula where Liu's other conditions hold, otherwise the
    /// crossing eigenvalue's imaginary part.
    pub omega: f64,
    /// `d Re(lambda) / d parameter`: `Re(-(dP/dmu)/(dP/dlambda))` at `i omega` for
    /// `P = det(lambda I - J)`, with `J'` the exact derivative of the Jacobian along the
    /// equilibrium; 0 where the crossing is not transversal.
    pub alpha: f64,
    /// Whether the pair crosses transversally: `|alpha|` above [`TRANSVERSALITY_TOLERANCE`]
    /// times the Frobenius norm of `J'` (otherwise a non-crossing point, of kind degenerate).
    pub transversal: bool,
    /// The eigenvalues with positive real part (beside the crossing pair) at the point: 0 at a
    /// Hopf point of a stable equilibrium (Liu's criterion), more for an unstable one.
    pub unstable_roots: usize,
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

impl ModelHopfPoint {
    /// The numbers of this point that are not finite (written `null` in JSON), each with why:
    /// `l1` (and `c1`) where `omega -> 0` (a Bogdanov-Takens point nearby, `l1 = Re(c1)/omega`
    /// diverges) or the normal form's linear solves are singular; `alpha` where `J'` is not
    /// finite.
    pub fn undefined(&self) -> Vec<(&'static str, &'static str)> {
        let mut out = Vec::new();
        let c1 = self.normal_form.c1;
        if !(c1.re.is_finite() && c1.im.is_finite()) {
            out.push((
                "c1",
                "a linear solve of Kuznetsov's formula is singular or overflows (omega -> 0, or a zero or 2 i omega eigenvalue beside the pair)",
            ));
        }
        if !self.normal_form.l1.is_finite() {
            out.push(("l1", "l1 = Re(c1)/omega is not finite: omega -> 0 (a Bogdanov-Takens point nearby) or c1 is not finite"));
        }
        if !self.alpha.is_finite() {
            out.push(("alpha", "dJ/dmu or the adjugate at i omega is not finite"));
        }
        out
    }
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

/// The eigenvalue check: an eigenvalue is on the imaginary axis (and at `i omega`) to within
/// this times the Frobenius norm of the Jacobian.
pub const EIGENVALUE_TOLERANCE: f64 = 1e-6;

/// `|alpha|` at or below this times the Frobenius norm of `dJ/dmu` is no crossing.
pub const TRANSVERSALITY_TOLERANCE: f64 = 1e-8;

/// A numeric `Delta_(n-1)` within this of `prod_(i<j) (|lambda_i| + |lambda_j|)` (its size by
/// Orlando's formula) at every scanned point is identically zero: a family of centres.
pub const CENTRE_TOLERANCE: f64 = 1e-10;

/// The highest degree in the parameter at which `Delta_(n-1)`'s roots are isolated exactly
/// (Sturm sequences in rational arithmetic); above it the numeric minor is scanned.
pub const MAX_EXACT_DEGREE: u32 = 64;

/// Why a root of `Delta_(n-1)` is not a Hopf point.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Rejection {
    /// No equilibrium there.
    NoEquilibrium(Error),
    /// The Jacobian there is not finite.
    NotFinite,
    /// A pair of real eigenvalues `+-root`: a neutral saddle (Orlando's formula).
    NeutralSaddle {
        /// The positive one.
        root: f64,
    },
    /// No eigenvalue on the imaginary axis (or none near Liu's `i omega`).
    OffAxis {
        /// The eigenvalue nearest the axis (or `i omega`).
        nearest: Complex<f64>,
    },
    /// The normal form or `alpha` failed there.
    Failed(Error),
}

impl std::fmt::Display for Rejection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Rejection::NoEquilibrium(e) => write!(f, "no equilibrium: {e}"),
            Rejection::NotFinite => write!(f, "the Jacobian is not finite there"),
            Rejection::NeutralSaddle { root } => write!(
                f,
                "a neutral saddle: real eigenvalues {} and {}, no pair on the imaginary axis",
                format_number(*root),
                format_number(-root)
            ),
            Rejection::OffAxis { nearest } => write!(
                f,
                "no eigenvalue on the imaginary axis: the nearest is {} {:+}i",
                format_number(nearest.re),
                nearest.im
            ),
            Rejection::Failed(e) => write!(f, "{e}"),
        }
    }
}

/// A root of `Delta_(n-1)` that is not a Hopf point, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct RejectedCandidate {
    /// The parameter's value.
    pub value: f64,
    /// Why it was dropped.
    pub reason: Rejection,
}

/// What a search found: the Hopf points, in increasing order of the parameter, and the
/// candidates it dropped.
#[derive(Clone, Debug, Default)]
pub struct HopfSearchResult {
    /// The Hopf points.
    pub points: Vec<ModelHopfPoint>,
    /// The roots of `Delta_(n-1)` that are not Hopf points.
    pub rejected: Vec<RejectedCandidate>,
}
/// The Hopf-point finder of one model.
#[derive(Clone, Debug)]
pub struct ModelHopfSolver {
    compiled: CompiledModel,
    quantities: Option<CompiledQuantities>,
    analysis: Option<ModelAnalysis>,
    model: Model,
    n: usize,
}

/// Liu's `omega^2` at a candidate, where Liu's positivity conditions hold there.
pub(crate) fn liu_omega(q: &Quantities, n: usize) -> Option<f64> {
    let (_, positive) = liu_quantities(n)?;
    let (top, bottom) = omega_squared_quantities(n)?;
    if !q.denominator.is_finite() || q.denominator == 0.0 {
        return None;
    }
    if !positive
        .iter()
        .all(|c| *c.of(&q.coefficients, &q.minors) > 0.0)
    {
        return None;
    }
    let mut w2: f64 = top
        .iter()
        .map(|c| *c.of(&q.coefficients, &q.minors))
        .product();
    if let Some(b) = &bottom {
        w2 /= *b.of(&q.coefficients, &q.minors);
    }
    (w2 > 0.0).then(|| w2.sqrt())
}

/// The crossing pair's frequency from the eigenvalues `eigen` of a Jacobian of norm `scale`:
/// the one nearest Liu's `i omega` where Liu's conditions hold, otherwise the eigenvalue with
/// positive imaginary part nearest the axis; with that eigenvalue.
pub(crate) fn crossing_pair(
    eigen: &[Complex<f64>],
    scale: f64,
    liu: Option<f64>,
) -> Result<(f64, Complex<f64>), Rejection> {
    let tolerance = EIGENVALUE_TOLERANCE * scale;
    let nearest_to = |target: Complex<f64>| {
        eigen
            .iter()
            .copied()
            .min_by(|a, b| (a - target).norm().total_cmp(&(b - target).norm()))
    };
    if let Some(omega) = liu {
        let target = Complex::new(0.0, omega);
        let nearest = nearest_to(target).ok_or(Rejection::OffAxis { nearest: target })?;
        return if (nearest - target).norm() <= tolerance {
            Ok((omega, nearest))
        } else {
            Err(Rejection::OffAxis { nearest })
        };
    }
    let pair = eigen
        .iter()
        .copied()
        .filter(|z| z.im > tolerance)
        .min_by(|a, b| a.re.abs().total_cmp(&b.re.abs()));
    match pair {
        Some(z) if z.re.abs() <= tolerance => Ok((z.im, z)),
        _ => {
            // Orlando: Delta_(n-1) = 0 where two eigenvalues sum to zero; real ones +-r are a
            // neutral saddle.
            let saddle = eigen.iter().find(|a| {
                a.im.abs() <= tolerance
                    && a.re > tolerance
                    && eigen
                        .iter()
                        .any(|b| b.im.abs() <= tolerance && (a.re + b.re).abs() <= tolerance)
            });
            match (saddle, pair) {
                (Some(r), _) => Err(Rejection::NeutralSaddle { root: r.re }),
                (None, Some(nearest)) => Err(Rejection::OffAxis { nearest }),
                (None, None) => Err(Rejection::OffAxis {
                    nearest: nearest_to(Complex::new(0.0, 0.0))
                        .unwrap_or(Complex::new(f64::NAN, f64::NAN)),
                }),
            }
        }
    }
}

/// `dlambda/dmu = -(dP/dmu)/(dP/dlambda)` at `(i omega, mu)` for `P = det(lambda I - J(mu))`:
/// with `M = i omega I - J`, `dP/dlambda = tr adj(M)` and `dP/dmu = -tr(adj(M) J')` (Jacobi's
/// formula), so `dlambda/dmu = tr(adj(M) J') / tr(adj(M))`, the adjugate by cofactors. No
/// eigenvector is normalised, so it stays exact as `omega -> 0` (a Bogdanov-Takens point).
fn crossing_speed(j: &DMatrix<f64>, dj: &DMatrix<f64>, omega: f64) -> Complex<f64> {
    let n = j.nrows();
    let m = DMatrix::from_fn(n, n, |r, c| {
        let shift = if r == c {
            Complex::new(0.0, omega)
        } else {
            Complex::new(0.0, 0.0)
        };
        shift - Complex::new(j[(r, c)], 0.0)
    });
    let cofactor = |r: usize, c: usize| -> Complex<f64> {
        let minor = m.clone().remove_row(r).remove_column(c);
        let sign = if (r + c).is_multiple_of(2) { 1.0 } else { -1.0 };
        minor.determinant() * sign
    };
    let (mut top, mut bottom) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
    for r in 0..n {
        for c in 0..n {
            // adj(M)[c][r] is the cofactor of M at (r, c).
            let adjugate = cofactor(r, c);
            top += adjugate * dj[(r, c)];
            if r == c {
                bottom += adjugate;
            }
        }
    }
    top / bottom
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
            model: model.clone(),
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

    /// `Delta_(n-1)` at `values` and its size `prod_(i<j) (|lambda_i| + |lambda_j|)` (by
    /// Orlando's formula `|Delta_(n-1)| = |prod_(i<j) (lambda_i + lambda_j)|`, so rounding
    /// alone leaves it a tiny fraction of that); NaN where either fails.
    fn zero_minor(&mut self, values: &[f64]) -> (f64, f64) {
        let k = self.n - 1;
        let minor = self
            .quantities(values)
            .map_or(f64::NAN, |q| q.minors[k - 1]);
        let size = self.compiled.point(values).map_or(f64::NAN, |x| {
            let moduli: Vec<f64> = hopf_eval::eigenvalues(&self.compiled.jacobian(&x))
                .iter()
                .map(|z| z.norm())
                .collect();
            let mut size = 1.0;
            for i in 0..moduli.len() {
                for j in i + 1..moduli.len() {
                    size *= moduli[i] + moduli[j];
                }
            }
            size
        });
        (minor, size)
    }

    /// `Delta_(n-1)` as an exact polynomial in the searched parameter at the others' values,
    /// where it is one (an exact equilibrium without root symbols in the minor) of degree at
    /// most [`MAX_EXACT_DEGREE`].
    fn exact_minor(&self, search: &HopfSearch) -> Option<ExactPolynomial> {
        let a = self.analysis.as_ref()?;
        let zero = &a.hurwitz.minors[self.n - 2];
        let roots = &self.compiled.input_names()[self.n + self.model.parameters.len()..];
        if roots.iter().any(|r| zero.degree_in(r) > 0) {
            return None;
        }
        let name = &self.model.parameters[search.parameter];
        if zero.degree_in(name) > MAX_EXACT_DEGREE {
            return None;
        }
        let values: Vec<(&str, f64)> = self
            .model
            .parameters
            .iter()
            .map(String::as_str)
            .zip(search.values.iter().copied())
            .filter(|(p, _)| p != name)
            .collect();
        ExactPolynomial::new(&zero.coefficients_in_var(name), &values)
    }

    /// The Jacobian at the equilibrium for parameter values `values`, each entry computed
    /// exactly and then rounded (the compiled, expanded entries cancel catastrophically near
    /// clustered roots), where the exact Jacobian is rational in the parameters alone.
    fn exact_jacobian(&self, values: &[f64]) -> Option<nalgebra::DMatrix<f64>> {
        let jacobian = &self.analysis.as_ref()?.linearisation.jacobian;
        let named: Vec<(&str, f64)> = self
            .model
            .parameters
            .iter()
            .map(String::as_str)
            .zip(values.iter().copied())
            .collect();
        let mut m = nalgebra::DMatrix::zeros(self.n, self.n);
        for (i, row) in jacobian.iter().enumerate() {
            for (j, entry) in row.iter().enumerate() {
                let top = exact_value(entry.numerator(), &named)?;
                let bottom = exact_value(entry.denominator(), &named)?;
                if num_traits::Zero::is_zero(&bottom) {
                    return None;
                }
                m[(i, j)] = hopf_poly::rational_to_f64(&(top / bottom));
            }
        }
        Some(m)
    }

    /// The candidate roots of `Delta_(n-1)` along the search; `Err(CentreFamily)` where it
    /// vanishes identically there.
    fn candidates(&mut self, search: &HopfSearch) -> Result<Vec<f64>> {
        let name = self.model.parameters[search.parameter].clone();
        if let Some(exact) = self.exact_minor(search) {
            if exact.is_zero() {
                return Err(Error::CentreFamily {
                    parameter: name,
                    exact: true,
                });
            }
            return Ok(exact
                .roots(search.lo, search.hi)
                .into_iter()
                .map(|r| r.value)
                .collect());
        }
        let mut values = search.values.clone();
        let mut g = |mu: f64| {
            values[search.parameter] = mu;
            self.zero_minor(&values)
        };
        let xs = scan_points(search.lo, search.hi);
        let (gs, sizes): (Vec<f64>, Vec<f64>) = xs.iter().map(|&x| g(x)).unzip();
        let measured: Vec<(f64, f64)> = gs
            .iter()
            .zip(&sizes)
            .map(|(a, b)| (*a, *b))
            .filter(|(m, s)| m.is_finite() && s.is_finite())
            .collect();
        if !measured.is_empty()
            && measured
                .iter()
                .all(|(m, s)| m.abs() <= CENTRE_TOLERANCE * s)
        {
            return Err(Error::CentreFamily {
                parameter: name,
                exact: false,
            });
        }
        let mut roots = Vec::new();
        let mut h = |mu: f64| -> Result<f64> { Ok(g(mu).0) };
        for k in 1..xs.len() {
            let (a, b) = (gs[k - 1], gs[k]);
            // A grid point where the minor is exactly zero is a root when the sign changes
            // across it.
            if b == 0.0 && k + 1 < xs.len() && a * gs[k + 1] < 0.0 {
                roots.push(xs[k]);
            }
            if a.is_finite() && b.is_finite() && a * b < 0.0 {
                if let Ok(r) = brent(&mut h, xs[k - 1], xs[k], 1e-15) {
                    roots.push(r);
                }
            }
        }
        Ok(roots)
    }

    /// Every Hopf point of the search, in increasing order of the parameter (the candidates
    /// that fail a check dropped; [`ModelHopfSolver::search`] says why).
    pub fn hopf_points(&mut self, search: &HopfSearch) -> Result<Vec<ModelHopfPoint>> {
        Ok(self.search(search)?.points)
    }

    /// Every Hopf point of the search and every candidate dropped, with its reason; an error
    /// only where no search is possible (fewer than 2 states, a family of centres, the
    /// derivatives not compiled).
    pub fn search(&mut self, search: &HopfSearch) -> Result<HopfSearchResult> {
        if self.n < 2 {
            return Err(Error::Eval(hopf_eval::Error::NoComplexPair));
        }
        let mut derivative = self
            .compiled
            .parameter_derivative(&self.model, search.parameter)?;
        let mut result = HopfSearchResult::default();
        for value in self.candidates(search)? {
            let mut values = search.values.clone();
            values[search.parameter] = value;
            match self.examine(values, search.parameter, &mut derivative) {
                Ok(point) => result.points.push(point),
                Err(reason) => result.rejected.push(RejectedCandidate { value, reason }),
            }
        }
        Ok(result)
    }

    /// The eigenvalue check, `alpha`, `l1` and the kind at a candidate, or why it is none.
    fn examine(
        &mut self,
        values: Vec<f64>,
        parameter: usize,
        derivative: &mut ParameterDerivative,
    ) -> Result<ModelHopfPoint, Rejection> {
        let x = self
            .compiled
            .point(&values)
            .map_err(Rejection::NoEquilibrium)?;
        let n = self.n;
        let j = self
            .exact_jacobian(&values)
            .unwrap_or_else(|| self.compiled.jacobian(&x));
        if !j.iter().all(|v| v.is_finite()) {
            return Err(Rejection::NotFinite);
        }
        let scale = j.norm();
        let eigen = hopf_eval::eigenvalues(&j);
        let liu = self.quantities(&values).ok().and_then(|q| liu_omega(&q, n));
        let (omega, eigenvalue) = crossing_pair(&eigen, scale, liu)?;
        let unstable_roots = eigen
            .iter()
            .filter(|z| z.re > EIGENVALUE_TOLERANCE * scale)
            .count();
        let forms = self.compiled.forms(&x);
        let normal_form =
            HopfNormalForm::at(&j, &forms).map_err(|e| Rejection::Failed(Error::Eval(e)))?;
        let dj = self
            .compiled
            .jacobian_derivative(derivative, &x)
            .map_err(Rejection::Failed)?;
        let alpha = crossing_speed(&j, &dj, omega).re;
        let transversal = alpha.abs() > TRANSVERSALITY_TOLERANCE * dj.norm();
        let alpha = if transversal { alpha } else { 0.0 };
        let kind = HopfKind::of(&normal_form, alpha);
        Ok(ModelHopfPoint {
            value: values[parameter],
            omega,
            alpha,
            transversal,
            unstable_roots,
            kind,
            equilibrium: x[..n].to_vec(),
            eigenvalue,
            normal_form,
            parameters: values,
        })
    }
}
