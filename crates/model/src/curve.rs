//! The Hopf curve and the fold curve of a model in a box of two parameters, the others fixed.
//! By Orlando's formula the closure of the Hopf curve is part of the plane algebraic curve
//! `Delta_(n-1)(X, Y) = 0` and the fold curve is `a_n(X, Y) = 0` (of `D J`, whose zero sets are
//! those of `J` where `D != 0`): both are exact polynomials in `X`, `Y` once the other
//! parameters are put in as the rationals their `f64` values are. Every branch of each is traced
//! by continuation on the compiled polynomial and its exact gradient
//! ([`crate::curve_trace`]). Each branch of `Delta_(n-1) = 0` is split where Liu's positivity
//! conditions or the eigenvalue check change (boundaries refined by bisection along the curve);
//! the pieces where a pair `+-i omega` crosses are the Hopf segments, reported with `omega`,
//! `l1` and the kind at every point, and the rest (neutral saddles `+-r`, no equilibrium) is
//! dropped. The codimension-2 points are [`crate::codim2`]'s.

use hopf_derive::liu_quantities;
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_eval::HopfKind;
use hopf_poly::{BigRational, Poly, VarMap};

use crate::codim2::SpecialPoint;
use crate::codim2_exact::{special_points, PlanePolynomials};
use crate::curve_trace::{Branch, Tracer};
use crate::error::{AxisProblem, Error, Result};
use crate::hopf_points::{crossing_pair, liu_omega, ModelHopfSolver, EIGENVALUE_TOLERANCE};
use crate::linear::ModelAnalysis;
use crate::model::{Model, PI_NAME};

/// The cells of the seeding grid along each axis of the box.
pub const CURVE_GRID: usize = 64;

/// One axis of the box, `NAME=LO:HI`.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveRange {
    /// The parameter's name, as the model spells it.
    pub name: String,
    /// Its index among the model's parameters.
    pub parameter: usize,
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
}

impl CurveRange {
    /// The parameter's value at `u` in `[0, 1]`.
    pub fn at(&self, u: f64) -> f64 {
        self.lo + u * (self.hi - self.lo)
    }

    fn span(&self) -> f64 {
        self.hi - self.lo
    }
}

/// The axis `NAME=LO:HI` of a curve's box, checked against `model` (`place` says where the
/// text comes from, for the error that names an unknown parameter).
///
/// ```
/// let model = hopf_model::Model::from_toml("[model]\nstates = [\"x\"]\nparameters = [\"a\", \"b\"]\n\
///     [equations]\nx = \"a - b*x\"\n[equilibrium]\nx = \"a/b\"\n").unwrap();
/// let r = hopf_model::parse_range(&model, "b=1:2", "the box").unwrap();
/// assert_eq!((r.parameter, r.lo, r.hi), (1, 1.0, 2.0));
/// assert!(hopf_model::parse_range(&model, "b=2:1", "the box").is_err());
/// ```
pub fn parse_range(model: &Model, text: &str, place: &str) -> Result<CurveRange> {
    let bad = |problem: AxisProblem| Error::BadBox {
        text: text.to_string(),
        problem,
    };
    let (name, range) = text.split_once('=').ok_or(bad(AxisProblem::RangeForm))?;
    let parameter = model.parameter_index(name.trim(), place)?;
    let Some((lo, hi)) = range.split_once(':') else {
        return Err(bad(AxisProblem::RangeForm));
    };
    let (lo, hi) = crate::map_plan::parse_ends(lo, hi).map_err(bad)?;
    Ok(CurveRange {
        name: model.parameters[parameter].clone(),
        parameter,
        lo,
        hi,
    })
}

/// What a curve diagram is asked for (its axes `NAME=LO:HI`).
pub type CurveRequest<'a> = crate::map_plan::PlaneRequest<'a>;

/// One point of a Hopf segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// The first parameter.
    pub x: f64,
    /// The second parameter.
    pub y: f64,
    /// The crossing pair's frequency.
    pub omega: f64,
    /// The first Lyapunov coefficient (not finite where the normal form fails, e.g. omega -> 0).
    pub l1: f64,
    /// The kind by the sign of `l1` (degenerate where it is zero to rounding).
    pub kind: HopfKind,
}

/// A piece of a branch of `Delta_(n-1) = 0` on which a pair `+-i omega` crosses and Liu's
/// positivity conditions keep their signs.
#[derive(Clone, Debug, PartialEq)]
pub struct HopfSegment {
    /// The branch of `Delta_(n-1) = 0` it lies on (0-based, in the order traced).
    pub branch: usize,
    /// The eigenvalues with positive real part beside the pair (0 where Liu's conditions hold:
    /// a Hopf bifurcation of a stable equilibrium).
    pub unstable_roots: usize,
    /// Its points, in order along the branch.
    pub points: Vec<CurvePoint>,
}

/// The Hopf and fold curves of a model in a box, with the codimension-2 points.
#[derive(Clone, Debug)]
pub struct CurveDiagram {
    /// The first axis.
    pub x: CurveRange,
    /// The second axis.
    pub y: CurveRange,
    /// Every parameter's value (the two axes' at the box's lower corner).
    pub values: Vec<f64>,
    /// `Delta_(n-1)(X, Y)` with the other parameters put in (over `X`, `Y` and `pi`).
    pub hopf_polynomial: Poly,
    /// `a_n(X, Y)`, likewise.
    pub fold_polynomial: Poly,
    /// The Hopf segments.
    pub hopf: Vec<HopfSegment>,
    /// The branches of the fold curve, as `(X, Y)` points.
    pub fold: Vec<Vec<[f64; 2]>>,
    /// The codimension-2 points in the box.
    pub points: Vec<SpecialPoint>,
    /// What the caller should know about degenerate features (a curve touching an edge).
    pub notes: Vec<String>,
}

/// An exact polynomial in `X` and `Y`, compiled with its gradient.
pub(crate) struct PlaneCurve {
    evaluator: Evaluator,
    out: [f64; 3],
}

impl PlaneCurve {
    pub(crate) fn new(poly: &Poly) -> Result<PlaneCurve> {
        let outputs = [
            Output::poly("g", poly.clone()),
            Output::poly("g_x", poly.derivative(0)),
            Output::poly("g_y", poly.derivative(1)),
        ];
        let names: Vec<&str> = poly.vars().names()[..2]
            .iter()
            .map(String::as_str)
            .collect();
        Ok(PlaneCurve {
            evaluator: Evaluator::new(&compile(&outputs, &names, &[PI])?),
            out: [0.0; 3],
        })
    }

    /// The value and gradient at `(x, y)`.
    pub(crate) fn at(&mut self, x: f64, y: f64) -> (f64, [f64; 2]) {
        self.evaluator.evaluate(&[x, y], &mut self.out);
        (self.out[0], [self.out[1], self.out[2]])
    }
}

/// The box's unit square mapped onto the parameters.
#[derive(Clone, Debug)]
pub(crate) struct BoxMap {
    pub(crate) x: CurveRange,
    pub(crate) y: CurveRange,
}

impl BoxMap {
    pub(crate) fn point(&self, z: [f64; 2]) -> [f64; 2] {
        [self.x.at(z[0]), self.y.at(z[1])]
    }

    pub(crate) fn unit(&self, p: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.x.lo) / self.x.span(),
            (p[1] - self.y.lo) / self.y.span(),
        ]
    }

    /// The curve's value and gradient in the unit square.
    pub(crate) fn value(&self, curve: &mut PlaneCurve, z: [f64; 2]) -> crate::curve_trace::Value {
        let p = self.point(z);
        let (v, d) = curve.at(p[0], p[1]);
        let d = [d[0] * self.x.span(), d[1] * self.y.span()];
        (v.is_finite() && d[0].is_finite() && d[1].is_finite()).then_some((v, d))
    }
}

/// `p` (over the model's parameter variables) as a polynomial in `X`, `Y` and `pi` (kept a
/// variable, so that the exact side's coefficients stay small; the `f64` nearest it where a
/// number is needed), the other parameters at `values` (as the rationals the `f64`s are);
/// `quantity` names it for the error where a root symbol is left in it.
pub(crate) fn plane_polynomial(
    model: &Model,
    p: &Poly,
    values: &[f64],
    axes: (usize, usize),
    quantity: &str,
) -> Result<Poly> {
    let mut q = p.clone();
    for (k, name) in model.parameters.iter().enumerate() {
        if k == axes.0 || k == axes.1 || q.degree_in(name) == 0 {
            continue;
        }
        let value = BigRational::from_float(values[k]).ok_or(Error::NoValue {
            parameter: name.clone(),
        })?;
        q = q.substitute_by(name, &q.constant(value))?;
    }
    if let Some(root) = model.roots.iter().find(|r| q.degree_in(&r.name) > 0) {
        return Err(Error::CurveNotPolynomial {
            quantity: quantity.to_string(),
            root: root.name.clone(),
        });
    }
    let names = [
        model.parameters[axes.0].clone(),
        model.parameters[axes.1].clone(),
        PI_NAME.to_string(),
    ];
    Ok(q.with_vars(&VarMap::new(&names))?)
}

/// What a point of `Delta_(n-1) = 0` is: Liu's positive quantities' signs, and the number of
/// unstable roots beside a crossing pair (`None`: no pair on the axis there).
#[derive(Clone, Debug, PartialEq)]
struct Label {
    liu: Vec<bool>,
    hopf: Option<usize>,
}

/// The numeric side of a diagram: the model's solver and the values of every parameter.
pub(crate) struct PointProbe {
    pub(crate) solver: ModelHopfSolver,
    pub(crate) values: Vec<f64>,
    pub(crate) axes: (usize, usize),
    n: usize,
}

impl PointProbe {
    pub(crate) fn new(
        model: &Model,
        analysis: &ModelAnalysis,
        values: Vec<f64>,
        axes: (usize, usize),
    ) -> Result<PointProbe> {
        Ok(PointProbe {
            solver: ModelHopfSolver::new(model, Some(analysis))?,
            values,
            axes,
            n: model.states.len(),
        })
    }

    /// Every parameter's value at `(x, y)`.
    pub(crate) fn values_at(&self, p: [f64; 2]) -> Vec<f64> {
        let mut values = self.values.clone();
        values[self.axes.0] = p[0];
        values[self.axes.1] = p[1];
        values
    }

    /// The Jacobian and the full input vector at `(x, y)`, where the equilibrium exists.
    pub(crate) fn jacobian(&mut self, p: [f64; 2]) -> Option<(nalgebra::DMatrix<f64>, Vec<f64>)> {
        let values = self.values_at(p);
        let x = self.solver.compiled().point(&values).ok()?;
        let j = self.solver.compiled().jacobian(&x);
        j.iter().all(|v| v.is_finite()).then_some((j, x))
    }

    fn label(&mut self, p: [f64; 2]) -> Label {
        let values = self.values_at(p);
        let (_, positive) = liu_quantities(self.n).expect("n >= 2");
        let q = self.solver.quantities(&values).ok();
        let liu = match &q {
            Some(q) => positive
                .iter()
                .map(|c| *c.of(&q.coefficients, &q.minors) > 0.0)
                .collect(),
            None => vec![false; positive.len()],
        };
        let hopf = self
            .crossing(p, q.as_ref())
            .map(|(_, unstable, _)| unstable);
        Label { liu, hopf }
    }

    /// The crossing pair at `(x, y)`: `omega`, the unstable roots beside it and the Jacobian.
    fn crossing(
        &mut self,
        p: [f64; 2],
        q: Option<&crate::Quantities>,
    ) -> Option<(f64, usize, nalgebra::DMatrix<f64>)> {
        let (j, _) = self.jacobian(p)?;
        let scale = j.norm();
        let eigen = hopf_eval::eigenvalues(&j);
        let liu = q.and_then(|q| liu_omega(q, self.n));
        let (omega, _) = crossing_pair(&eigen, scale, liu).ok()?;
        let unstable = eigen
            .iter()
            .filter(|z| z.re > EIGENVALUE_TOLERANCE * scale)
            .count();
        Some((omega, unstable, j))
    }

    /// `omega`, `l1` and the kind at a point of a Hopf segment.
    pub(crate) fn hopf_point(&mut self, p: [f64; 2]) -> Option<CurvePoint> {
        let values = self.values_at(p);
        let q = self.solver.quantities(&values).ok();
        let (omega, _, j) = self.crossing(p, q.as_ref())?;
        let (_, x) = self.jacobian(p)?;
        let forms = self.solver.compiled().forms(&x);
        let (l1, kind) = match hopf_eval::HopfNormalForm::at(&j, &forms) {
            Ok(nf) if nf.is_degenerate() => (nf.l1, HopfKind::Degenerate),
            Ok(nf) if nf.l1 < 0.0 => (nf.l1, HopfKind::Supercritical),
            Ok(nf) => (nf.l1, HopfKind::Subcritical),
            Err(_) => (f64::NAN, HopfKind::Degenerate),
        };
        Some(CurvePoint {
            x: p[0],
            y: p[1],
            omega,
            l1,
            kind,
        })
    }
}

/// The Hopf segments of the traced branches of `Delta_(n-1) = 0`.
fn hopf_segments(
    branches: &[Branch],
    tracer: &mut Tracer,
    map: &BoxMap,
    probe: &mut PointProbe,
) -> Vec<HopfSegment> {
    let mut out = Vec::new();
    for (b, branch) in branches.iter().enumerate() {
        let labels: Vec<Label> = branch
            .points
            .iter()
            .map(|z| probe.label(map.point(*z)))
            .collect();
        let mut start = 0;
        while start < labels.len() {
            let mut end = start;
            while end + 1 < labels.len() && labels[end + 1] == labels[start] {
                end += 1;
            }
            if let Some(unstable_roots) = labels[start].hopf {
                let mut zs: Vec<[f64; 2]> = Vec::new();
                if start > 0 {
                    zs.push(boundary(
                        tracer,
                        map,
                        probe,
                        branch.points[start],
                        branch.points[start - 1],
                        &labels[start],
                    ));
                }
                zs.extend_from_slice(&branch.points[start..=end]);
                if end + 1 < labels.len() {
                    zs.push(boundary(
                        tracer,
                        map,
                        probe,
                        branch.points[end],
                        branch.points[end + 1],
                        &labels[start],
                    ));
                }
                let points: Vec<CurvePoint> = zs
                    .iter()
                    .filter_map(|z| probe.hopf_point(map.point(*z)))
                    .collect();
                if points.len() >= 2 {
                    out.push(HopfSegment {
                        branch: b,
                        unstable_roots,
                        points,
                    });
                }
            }
            start = end + 1;
        }
    }
    out
}

/// The last point with label `label` between `inside` (which has it) and `outside` (which
/// has not), by bisection along the curve (midpoints projected onto it) to `1e-12` of the box.
fn boundary(
    tracer: &mut Tracer,
    map: &BoxMap,
    probe: &mut PointProbe,
    mut inside: [f64; 2],
    mut outside: [f64; 2],
    label: &Label,
) -> [f64; 2] {
    for _ in 0..60 {
        if (inside[0] - outside[0]).hypot(inside[1] - outside[1]) < 1e-12 {
            break;
        }
        let mid = [
            0.5 * (inside[0] + outside[0]),
            0.5 * (inside[1] + outside[1]),
        ];
        let Some(mid) = tracer.project(mid) else {
            break;
        };
        if probe.label(map.point(mid)) == *label {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    inside
}

/// The Hopf and fold curves of `model` in the box of `request`, with the codimension-2 points.
///
/// ```
/// use hopf_model::{hopf_curves, CurveRequest, Model};
/// let model = Model::from_toml(r#"
/// [model]
/// states = ["x", "y"]
/// parameters = ["a", "b"]
/// [equations]
/// x = "a - (b + 1)*x + x^2*y"
/// y = "b*x - x^2*y"
/// [equilibrium]
/// x = "a"
/// y = "b/a"
/// "#).unwrap();
/// let request = CurveRequest { x: "a=0.5:2", y: "b=1:4", assignments: &[], max_terms: f64::INFINITY,
///     axis_place: "the box", assignment_place: "the values" };
/// let d = hopf_curves(&model, &request).unwrap();
/// // The Hopf curve b = 1 + a^2 (Strogatz 8.3), supercritical, omega = a.
/// assert_eq!(d.hopf.len(), 1);
/// for p in &d.hopf[0].points {
///     assert!((p.y - 1.0 - p.x * p.x).abs() < 1e-9);
///     assert!((p.omega - p.x).abs() < 1e-6);
///     assert_eq!(p.kind, hopf_eval::HopfKind::Supercritical);
/// }
/// ```
pub fn hopf_curves(model: &Model, request: &CurveRequest) -> Result<CurveDiagram> {
    hopf_curves_within(model, request, None)
}

/// [`hopf_curves`] with the exact minors derived under a weighted `homogeneity`
/// ([`Model::analyse_homogeneous`]): the heated panel's route (`hopf_panel::panel_as_model`).
/// The weights are the caller's claim about `lambda I - D J` (the panel's are proved by its
/// derivation's tests); they are not checked here.
///
/// ```
/// use hopf_derive::Homogeneity;
/// use hopf_model::{hopf_curves_within, CurveRequest, Model};
/// // x'' + b x' + a x + x^3 = 0: homogeneous with a 2, b 1, lambda 1; Hopf at b = 0, omega^2 = a.
/// let m = Model::from_toml("[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n\
///     [equations]\nx = \"y\"\ny = \"-a*x - b*y - x^3\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n").unwrap();
/// let request = CurveRequest { x: "a=1:4", y: "b=-1:1", assignments: &[], max_terms: f64::INFINITY,
///     axis_place: "the box", assignment_place: "the values" };
/// let h = Homogeneity::new("b", &[("a", 2), ("b", 1)], 1);
/// let d = hopf_curves_within(&m, &request, Some(&h)).unwrap();
/// for p in &d.hopf[0].points {
///     assert!(p.y.abs() < 1e-9 && (p.omega - p.x.sqrt()).abs() < 1e-6);
/// }
/// ```
pub fn hopf_curves_within(
    model: &Model,
    request: &CurveRequest,
    homogeneity: Option<&hopf_derive::Homogeneity>,
) -> Result<CurveDiagram> {
    let n = model.states.len();
    if n < 2 {
        return Err(Error::CurveNeedsTwoStates { states: n });
    }
    let x = parse_range(model, request.x, request.axis_place)?;
    let y = parse_range(model, request.y, request.axis_place)?;
    if x.parameter == y.parameter {
        return Err(Error::SameAxes { parameter: x.name });
    }
    model.exact_equilibrium()?;
    let axes = (x.parameter, y.parameter);
    let mut values = model.parameter_values(
        request.assignments,
        request.assignment_place,
        &[axes.0, axes.1],
    )?;
    values[axes.0] = x.lo;
    values[axes.1] = y.lo;
    let analysis = match homogeneity {
        Some(rule) => model.analyse_homogeneous(request.max_terms, rule)?,
        None => model.analyse(request.max_terms)?,
    };
    let h = &analysis.hurwitz;
    let hopf_polynomial = plane_polynomial(model, &h.minors[n - 2], &values, axes, "Delta_(n-1)")?;
    let fold_polynomial = plane_polynomial(model, &h.coefficients[n], &values, axes, "a_n")?;
    if hopf_polynomial.is_zero() {
        return Err(Error::CurveVanishes {
            quantity: format!("Delta_{}", n - 1),
            x: x.name,
            y: y.name,
        });
    }
    let map = BoxMap { x, y };
    let mut probe = PointProbe::new(model, &analysis, values.clone(), axes)?;
    let next = plane_polynomial(model, &h.coefficients[n - 1], &values, axes, "a_(n-1)")?;
    let planes = PlanePolynomials {
        hopf: &hopf_polynomial,
        fold: &fold_polynomial,
        next: &next,
    };
    let special = match special_points(&planes, &map, &mut probe) {
        Err(Error::Poly(e @ hopf_poly::Error::TooLarge(_))) => crate::codim2::Special {
            notes: vec![format!(
                "no exact search for BT, ZH and HH points (and no extremal seeds): {e}"
            )],
            ..Default::default()
        },
        other => other?,
    };
    let mut hopf_curve = PlaneCurve::new(&hopf_polynomial)?;
    let mut g = |z: [f64; 2]| map.value(&mut hopf_curve, z);
    let mut tracer = Tracer::new(&mut g, CURVE_GRID);
    let branches = tracer.branches(&special.seeds);
    let hopf = hopf_segments(&branches, &mut tracer, &map, &mut probe);
    let mut points = special.points;
    let mut notes = special.notes;
    points.extend(crate::codim2::bautin_points(
        &hopf,
        &mut tracer,
        &map,
        &mut probe,
        model,
        &mut notes,
    )?);
    let fold = if fold_polynomial.degree(0) + fold_polynomial.degree(1) == 0 {
        Vec::new()
    } else {
        let mut fold_curve = PlaneCurve::new(&fold_polynomial)?;
        let mut g = |z: [f64; 2]| map.value(&mut fold_curve, z);
        Tracer::new(&mut g, CURVE_GRID)
            .branches(&[])
            .into_iter()
            .map(|b| b.points.iter().map(|z| map.point(*z)).collect())
            .collect()
    };
    Ok(CurveDiagram {
        x: map.x,
        y: map.y,
        values,
        hopf_polynomial,
        fold_polynomial,
        hopf,
        fold,
        points,
        notes,
    })
}
