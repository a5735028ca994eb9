//! A stability map as a job: its two axes `NAME=LO:HI:N` read and checked against the model
//! and the point limit, the parameter values, the exact analysis and the compiled evaluator,
//! then the rows of the whole map or of one shard computed.

use hopf_eval::MapAxis;
use hopf_jobs::Shard;

use crate::error::{AxisProblem, Error, Result};
use crate::map::{stability_map, MapEvaluator, StabilityMap};
use crate::map_denominator::vanishing_on_grid_lines;
use crate::model::Model;

/// The fewest points an axis of a map takes.
pub const MIN_AXIS_POINTS: usize = 2;

/// The most points an axis of a map takes.
pub const MAX_AXIS_POINTS: usize = 100_000;

/// The most grid points a map takes (10^7: a CSV of about 300 MB).
pub const MAX_MAP_POINTS: usize = 10_000_000;

/// The axis `NAME=LO:HI:N` of a map: the parameter's name as written (trimmed) and the axis.
/// `place` says where the text comes from, for the error that names an unknown parameter.
///
/// ```
/// let model = hopf_model::Model::from_toml(r#"
/// [model]
/// states = ["x"]
/// parameters = ["a", "b"]
/// [equations]
/// x = "a - b*x"
/// [equilibrium]
/// x = "a/b"
/// "#).unwrap();
/// let (name, axis) = hopf_model::parse_axis(&model, "b=1:2:11", "the axis").unwrap();
/// assert_eq!((name.as_str(), axis.parameter, axis.count), ("b", 1, 11));
/// assert!(hopf_model::parse_axis(&model, "b=2:1:11", "the axis").is_err());
/// ```
pub fn parse_axis(model: &Model, text: &str, place: &str) -> Result<(String, MapAxis)> {
    let bad = |problem: AxisProblem| Error::BadAxis {
        text: text.to_string(),
        problem,
    };
    let (name, range) = text.split_once('=').ok_or(bad(AxisProblem::Form))?;
    let parameter = model.parameter_index(name.trim(), place)?;
    let parts: Vec<&str> = range.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(bad(AxisProblem::Form));
    };
    let ends = parse_ends(lo, hi);
    if ends == Err(AxisProblem::NotFinite) {
        return Err(bad(AxisProblem::NotFinite));
    }
    let count: usize = n
        .trim()
        .parse()
        .ok()
        .filter(|c| (MIN_AXIS_POINTS..=MAX_AXIS_POINTS).contains(c))
        .ok_or(bad(AxisProblem::Count))?;
    let (lo, hi) = ends.map_err(bad)?;
    Ok((
        name.trim().to_string(),
        MapAxis {
            parameter,
            lo,
            hi,
            count,
        },
    ))
}

/// The ends `LO`, `HI` of a range: finite numbers, `LO < HI`, with a finite span.
pub(crate) fn parse_ends(lo: &str, hi: &str) -> Result<(f64, f64), AxisProblem> {
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(lo), Some(hi)) = (number(lo), number(hi)) else {
        return Err(AxisProblem::NotFinite);
    };
    if lo >= hi {
        return Err(AxisProblem::Order);
    }
    if !(hi - lo).is_finite() {
        return Err(AxisProblem::SpanNotFinite);
    }
    Ok((lo, hi))
}

/// What a map or a curve diagram is asked for in the plane of two parameters, as the caller
/// received it.
#[derive(Clone, Copy, Debug)]
pub struct PlaneRequest<'a> {
    /// The first axis: `NAME=LO:HI:N` for a map, `NAME=LO:HI` for curves.
    pub x: &'a str,
    /// The second axis, likewise.
    pub y: &'a str,
    /// `name=value` assignments of the other parameters (over the model's defaults).
    pub assignments: &'a [String],
    /// The term budget of the exact analysis.
    pub max_terms: f64,
    /// Where the axes come from, for the error that names an unknown parameter.
    pub axis_place: &'a str,
    /// Where the assignments come from, likewise.
    pub assignment_place: &'a str,
}

/// What a map is asked for (its axes `NAME=LO:HI:N`).
pub type MapRequest<'a> = PlaneRequest<'a>;

/// A checked map, ready to compute: its axes, the other parameters' values and the compiled
/// evaluator.
#[derive(Clone, Debug)]
pub struct MapPlan {
    /// The x parameter's name.
    pub x_name: String,
    /// The y parameter's name.
    pub y_name: String,
    /// The x axis.
    pub x: MapAxis,
    /// The y axis.
    pub y: MapAxis,
    /// Every parameter's value (`NaN` for the two mapped).
    pub values: Vec<f64>,
    evaluator: MapEvaluator,
}

impl MapPlan {
    /// Checks the request against `model` (at least 2 states, two axes on two different
    /// parameters, at most [`MAX_MAP_POINTS`] points, an exact equilibrium, a value for every
    /// other parameter),
    /// analyses it within the budget, refuses it where the denominator `D` vanishes on a
    /// grid line (found exactly, whatever rows a shard computes) and compiles the map's
    /// quantities.
    pub fn new(model: &Model, request: &MapRequest) -> Result<MapPlan> {
        if model.states.len() < 2 {
            return Err(Error::MapNeedsTwoStates {
                states: model.states.len(),
            });
        }
        let (x_name, x) = parse_axis(model, request.x, request.axis_place)?;
        let (y_name, y) = parse_axis(model, request.y, request.axis_place)?;
        if x.parameter == y.parameter {
            return Err(Error::SameAxes { parameter: x_name });
        }
        if x.count * y.count > MAX_MAP_POINTS {
            return Err(Error::TooManyPoints {
                x: x.count,
                y: y.count,
                limit: MAX_MAP_POINTS,
            });
        }
        model.exact_equilibrium()?;
        let values = model.parameter_values(
            request.assignments,
            request.assignment_place,
            &[x.parameter, y.parameter],
        )?;
        let analysis = model.analyse(request.max_terms)?;
        let vars = model.parameter_vars();
        let mut at: Vec<f64> = vec![0.0; vars.len()];
        at[..values.len()].copy_from_slice(&values);
        if let Some(pi) = vars.index_of(crate::PI_NAME) {
            at[pi] = std::f64::consts::PI;
        }
        if let Some((x, y)) = vanishing_on_grid_lines(
            &analysis.linearisation.denominator_factors,
            &at,
            (x.parameter, &x),
            (y.parameter, &y),
        ) {
            return Err(Error::DenominatorVanishes { x, y });
        }
        let evaluator = MapEvaluator::for_model(model, &analysis)?;
        Ok(MapPlan {
            x_name,
            y_name,
            x,
            y,
            values,
            evaluator,
        })
    }

    /// The rows (indices along y) that `shard` computes.
    pub fn rows(&self, shard: Shard) -> Vec<usize> {
        (0..self.y.count).filter(|&j| shard.takes(j)).collect()
    }

    /// The map over `rows`, in parallel, calling `progress` after each row (see
    /// [`stability_map`]).
    pub fn run(&self, rows: &[usize], progress: &(dyn Fn() + Sync)) -> Result<StabilityMap> {
        stability_map(
            &self.evaluator,
            &self.values,
            &self.x,
            &self.y,
            rows,
            progress,
        )
    }
}
