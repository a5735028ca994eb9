//! What hopf says of a model whose equilibrium is numeric (an XPPAUT file): the equilibrium
//! by Newton's method from the starting point at the default parameter values, its
//! eigenvalues and stability, and the exact characteristic polynomial and Hurwitz minors of
//! `J(x, p)` in the states and parameters, valid where `f(x, p) = 0`.

use nalgebra::Complex;

use crate::error::{Error, Result};
use crate::linear::ModelAnalysis;
use crate::model::Model;
use crate::CompiledModel;

/// An eigenvalue is taken as on the imaginary axis when `|Re| <= AXIS_TOLERANCE * (1 + s)`,
/// `s` the largest magnitude of an entry of the Jacobian there.
pub const AXIS_TOLERANCE: f64 = 1e-9;

/// The stability of an equilibrium from its eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stability {
    /// Every eigenvalue has a negative real part.
    Stable,
    /// Some eigenvalues have a positive real part and none is on the imaginary axis.
    Unstable {
        /// How many.
        unstable_roots: usize,
    },
    /// Some eigenvalues are on the imaginary axis (within [`AXIS_TOLERANCE`]): linear
    /// stability does not decide.
    NotHyperbolic {
        /// How many are on the axis.
        on_axis: usize,
        /// How many have a positive real part.
        unstable_roots: usize,
    },
}

impl Stability {
    /// The stability of eigenvalues `eigenvalues` of a matrix whose largest entry is `scale`.
    pub fn of(eigenvalues: &[Complex<f64>], scale: f64) -> Stability {
        let tolerance = AXIS_TOLERANCE * (1.0 + scale);
        let on_axis = eigenvalues
            .iter()
            .filter(|l| l.re.abs() <= tolerance)
            .count();
        let unstable_roots = eigenvalues.iter().filter(|l| l.re > tolerance).count();
        match (on_axis, unstable_roots) {
            (0, 0) => Stability::Stable,
            (0, k) => Stability::Unstable { unstable_roots: k },
            (m, k) => Stability::NotHyperbolic {
                on_axis: m,
                unstable_roots: k,
            },
        }
    }
}

impl std::fmt::Display for Stability {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stability::Stable => write!(f, "stable (every eigenvalue has Re < 0)"),
            Stability::Unstable { unstable_roots } => {
                write!(f, "unstable ({unstable_roots} eigenvalue(s) with Re > 0)")
            }
            Stability::NotHyperbolic {
                on_axis,
                unstable_roots,
            } => write!(
                f,
                "not hyperbolic ({on_axis} eigenvalue(s) on the imaginary axis, {unstable_roots} with Re > 0): linear stability does not decide"
            ),
        }
    }
}

/// The equilibrium Newton's method found, with its spectrum.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericEquilibrium {
    /// The states' values, in the model's order.
    pub states: Vec<f64>,
    /// The eigenvalues of the Jacobian there, by decreasing real part.
    pub eigenvalues: Vec<Complex<f64>>,
    /// What they say.
    pub stability: Stability,
}

/// What [`analyse_numeric_equilibrium`] finds.
#[derive(Clone, Debug)]
pub struct NumericAnalysis {
    /// The parameters' values used (the model's defaults), in order.
    pub parameters: Vec<f64>,
    /// The starting point of Newton's method (`init`, 0 for a state without one).
    pub start: Vec<f64>,
    /// The equilibrium, or why Newton's method found none from `start`.
    pub equilibrium: std::result::Result<NumericEquilibrium, Error>,
    /// The exact Hurwitz analysis of `J(x, p)` in the states and parameters (the side
    /// condition: every right-hand side of [`Model::equations`] vanishes), or why there is none
    /// within the term budget.
    pub exact: std::result::Result<ModelAnalysis, Error>,
}

/// The numeric equilibrium of `model` at its default parameter values (Newton's method from
/// its starting point), its eigenvalues and stability, and the exact analysis of `J(x, p)`
/// within `max_terms` terms per quantity. A model with an exact equilibrium is analysed the
/// same way, from the equilibrium's values.
///
/// ```
/// use hopf_model::{analyse_numeric_equilibrium, Model, Stability};
/// // Brusselator, a = 1, b = 3: the equilibrium (1, 3) is unstable (b > 1 + a^2).
/// let m = Model::from_xpp("x'=a-(b+1)*x+x^2*y\ny'=b*x-x^2*y\npar a=1,b=3\ninit x=1.2,y=2.5\n").unwrap();
/// let r = analyse_numeric_equilibrium(&m, 1e6).unwrap();
/// let e = r.equilibrium.unwrap();
/// assert!((e.states[0] - 1.0).abs() < 1e-12 && (e.states[1] - 3.0).abs() < 1e-12);
/// assert_eq!(e.stability, Stability::Unstable { unstable_roots: 2 });
/// // a1 = -trace J(x, p); at x = a, y = b/a it is a^2 - b + 1.
/// assert_eq!(r.exact.unwrap().hurwitz.coefficients[1].to_plain(), "x^2 - 2*x*y + b + 1");
/// ```
pub fn analyse_numeric_equilibrium(model: &Model, max_terms: f64) -> Result<NumericAnalysis> {
    let parameters = model.parameter_values(&[], "the model's values", &[])?;
    let exact = model.analyse_in_states(max_terms);
    let mut compiled = CompiledModel::new(model)?;
    let start = match &model.equilibrium {
        crate::Equilibrium::Numeric(start) => start.clone(),
        crate::Equilibrium::Exact(_) => compiled.point(&parameters)?[..model.states.len()].to_vec(),
    };
    let equilibrium = compiled
        .point_from(&parameters, &start)
        .map(|x| spectrum(&mut compiled, &x, model.states.len()));
    Ok(NumericAnalysis {
        parameters,
        start,
        equilibrium,
        exact,
    })
}

fn spectrum(compiled: &mut CompiledModel, x: &[f64], n: usize) -> NumericEquilibrium {
    let j = compiled.jacobian(x);
    let scale = j.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut eigenvalues = hopf_eval::eigenvalues(&j);
    eigenvalues.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    NumericEquilibrium {
        states: x[..n].to_vec(),
        stability: Stability::of(&eigenvalues, scale),
        eigenvalues,
    }
}
