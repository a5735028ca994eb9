//! `hopf-model`: users' ODE models `x' = f(x, p)` with rational right-hand sides, from a TOML
//! model file or an XPPAUT `.ode` file as it is written.
//!
//! The exact side: [`Model`] (read and checked: names, equations, the equilibrium modulo the
//! `[roots]` relations), its [`Linearisation`] at the equilibrium with denominators cleared and
//! the Hurwitz analysis of that ([`ModelAnalysis`], by `hopf-derive`), the sign [`Assumption`]s
//! under which it holds, the [`TaylorTerms`] up to order three, and the [`model_formulas`] that
//! `hopf-eval` prints as code. The numeric side, on `hopf-eval`: the [`CompiledModel`], every
//! Hopf point along a parameter with `alpha`, `l1` and an optional simulation just past onset
//! ([`find_hopf_points`]), and two-parameter stability maps from Routh's signs ([`MapPlan`]),
//! whole or in shards merged by [`merge_map`]; for a model whose equilibrium is numeric (an
//! XPPAUT file), [`analyse_numeric_equilibrium`]: the equilibrium, its eigenvalues and
//! [`Stability`], and the exact analysis of `J(x, p)`. It knows no command line: names of options are
//! the caller's.
//!
//! ```
//! use hopf_model::{find_hopf_points, HopfQuery, Model};
//! let model = Model::from_toml(r#"
//! [model]
//! name = "Brusselator"
//! states = ["x", "y"]
//! parameters = ["a", "b"]
//! [equations]
//! x = "a - (b + 1)*x + x^2*y"
//! y = "b*x - x^2*y"
//! [equilibrium]
//! x = "a"
//! y = "b/a"
//! [values]
//! a = 1
//! "#).unwrap();
//! let analysis = model.analyse(f64::INFINITY).unwrap();
//! assert_eq!(analysis.hurwitz.coefficients[1].to_plain(), "a^2 - b + 1");
//! // The Hopf point b = 1 + a^2 (Strogatz 8.3), supercritical.
//! let b = model.parameter_index("b", "the query").unwrap();
//! let values = model.parameter_values(&[], "the query", &[b]).unwrap();
//! let found = find_hopf_points(&model, &HopfQuery::new(b, values)).unwrap();
//! assert!((found.points[0].point.value - 2.0).abs() < 1e-9);
//! assert_eq!(found.points[0].point.kind, hopf_eval::HopfKind::Supercritical);
//! assert!(found.rejected.is_empty());
//! ```

#![deny(missing_docs)]

mod codim2;
mod codim2_exact;
mod compiled;
mod curve;
mod curve_trace;
mod error;
mod exact_roots;
mod formulas;
mod hopf_points;
mod hopf_query;
mod integrate;
mod linear;
mod map;
mod map_denominator;
mod map_job;
mod map_plan;
mod model;
mod numeric_equilibrium;
mod quantities;
mod source;
mod taylor;
mod toml_file;
mod values;
mod xpp;
mod xpp_features;
mod xpp_inline;

pub use codim2::{ExactLocation, SpecialKind, SpecialPoint, BAUTIN_TOLERANCE};
pub use compiled::{CompiledModel, ModelForms, ParameterDerivative};
pub use curve::{
    hopf_curves, hopf_curves_within, parse_range, CurveDiagram, CurvePoint, CurveRange,
    CurveRequest, HopfSegment, CURVE_GRID,
};
pub use error::{AxisProblem, Error, NoEquilibrium, Result};
pub use formulas::{model_formulas, Formulas, LiuConditions, ModelFormulas, FORMULAS_MAX_TERMS};
pub use hopf_points::{
    HopfSearch, HopfSearchResult, ModelHopfPoint, ModelHopfSolver, RejectedCandidate, Rejection,
    CENTRE_TOLERANCE, EIGENVALUE_TOLERANCE, MAX_EXACT_DEGREE, TRANSVERSALITY_TOLERANCE,
};
pub use hopf_query::{find_hopf_points, HopfFindings, HopfQuery, HopfReport, SEARCH_LIMIT};
pub use integrate::{integrate, onset_check, OnsetCheck};
pub use linear::{Assumption, CheckedAssumption, Linearisation, ModelAnalysis};
pub use map::{
    eigen_map, stability_map, MapEvaluator, MapPoint, PointStatus, StabilityMap, ZERO_TOLERANCE,
};
pub use map_job::{map_table, merge_map, AxisRecord, MapRecord, MergedMap, MAP_PREFIX};
pub use map_plan::{
    parse_axis, MapPlan, MapRequest, PlaneRequest, MAX_AXIS_POINTS, MAX_MAP_POINTS, MIN_AXIS_POINTS,
};
pub use model::{Equilibrium, Model, ModelFormat, RootSymbol, PI_NAME};
pub use numeric_equilibrium::{
    analyse_numeric_equilibrium, NumericAnalysis, NumericEquilibrium, Stability, AXIS_TOLERANCE,
};
pub use quantities::{numeric_quantities, CompiledQuantities, Quantities};
pub use source::MAX_STATES;
pub use taylor::{TaylorTerms, TensorEntry};
pub use xpp_features::{Ignored, IgnoredLines, XppFeature};
