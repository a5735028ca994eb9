//! The codimension-2 points of a model's Hopf curve in a box. Bogdanov-Takens (BT) and
//! zero-Hopf (ZH) points are the common real points of `Delta_(n-1) = 0` and `a_n = 0`, double
//! Hopf (HH) points real singular points of `Delta_(n-1) = 0`: both are found exactly
//! ([`crate::codim2_exact`]). Generalised Hopf (GH, Bautin) points are the zeros of `l1` along
//! the Hopf segments, refined by bisection along the curve to `1e-10`, with the second Lyapunov
//! coefficient `l2` by Kuznetsov's formula on the exact derivatives up to the fifth
//! ([`hopf_eval::bautin_coefficients`]).

use crate::curve::{BoxMap, HopfSegment, PointProbe};
use crate::curve_trace::Tracer;
use crate::error::Result;
use crate::model::Model;

/// The kinds of codimension-2 point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpecialKind {
    /// Bogdanov-Takens: a double zero eigenvalue, where the Hopf curve ends on the fold curve.
    BogdanovTakens,
    /// Zero-Hopf: a zero eigenvalue and a pair `+-i omega`.
    ZeroHopf,
    /// Double Hopf: two pairs `+-i omega_1`, `+-i omega_2`.
    DoubleHopf,
    /// Generalised Hopf (Bautin): `l1 = 0` on the Hopf curve.
    Bautin,
}

impl SpecialKind {
    /// `BT`, `ZH`, `HH` or `GH`.
    pub fn name(self) -> &'static str {
        match self {
            SpecialKind::BogdanovTakens => "BT",
            SpecialKind::ZeroHopf => "ZH",
            SpecialKind::DoubleHopf => "HH",
            SpecialKind::Bautin => "GH",
        }
    }
}

/// A point's exact description: the square-free univariate polynomial in the first
/// parameter whose root its first coordinate is, and an isolating interval of that root.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactLocation {
    /// The polynomial, in the first parameter's name.
    pub polynomial: String,
    /// The isolating interval's ends, as exact rationals.
    pub interval: (String, String),
}

/// A codimension-2 point.
#[derive(Clone, Debug, PartialEq)]
pub struct SpecialPoint {
    /// Its kind.
    pub kind: SpecialKind,
    /// The first parameter.
    pub x: f64,
    /// The second parameter.
    pub y: f64,
    /// The frequencies of the pairs on the imaginary axis there (one for ZH and GH, two for
    /// HH, none for BT).
    pub omegas: Vec<f64>,
    /// The second Lyapunov coefficient (GH only).
    pub l2: Option<f64>,
    /// The exact description (BT, ZH, HH).
    pub exact: Option<ExactLocation>,
}

/// What the exact side finds: the points, extra seeds of the Hopf curve (its extremal and
/// singular points, in the unit square) and notes on degenerate features.
#[derive(Clone, Debug, Default)]
pub(crate) struct Special {
    pub points: Vec<SpecialPoint>,
    pub seeds: Vec<[f64; 2]>,
    pub notes: Vec<String>,
}

/// How many times the typical `|l1|` of a Hopf segment the refined ends of a sign change of
/// `l1` must exceed for the change to be through a pole: near a zero `|l1|` falls to about
/// its slope times [`BAUTIN_TOLERANCE`]; near a pole (where `omega -> 0`) it grows without
/// bound.
const POLE_FACTOR: f64 = 1e3;

/// The median of the finite `|v|`, zero for none.
fn median_abs(values: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.filter(|x| x.is_finite()).map(f64::abs).collect();
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(0.0)
}

/// The distance in the parameters to which a GH point is refined.
pub const BAUTIN_TOLERANCE: f64 = 1e-10;

/// The sign of `l1` at unit point `z`, `None` where it is not finite or no pair crosses.
fn l1_at(probe: &mut PointProbe, map: &BoxMap, z: [f64; 2]) -> Option<f64> {
    probe
        .hopf_point(map.point(z))
        .map(|p| p.l1)
        .filter(|l| l.is_finite())
}

/// The bracket `[a, b]` (unit points on the curve) of a sign change of `l1` from `l1s` at its
/// ends, halved along the curve until [`BAUTIN_TOLERANCE`] wide in the parameters (or at
/// rounding, or where the curve or `l1` is lost), with `l1` at its ends.
fn bracket_sign_change(
    [mut a, mut b]: [[f64; 2]; 2],
    [mut l1_a, mut l1_b]: [f64; 2],
    tracer: &mut Tracer,
    map: &BoxMap,
    probe: &mut PointProbe,
) -> ([[f64; 2]; 2], [f64; 2]) {
    for _ in 0..200 {
        let (pa, pb) = (map.point(a), map.point(b));
        let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        if (pa[0] - pb[0]).hypot(pa[1] - pb[1]) < BAUTIN_TOLERANCE || mid == a || mid == b {
            break;
        }
        let Some(mid) = tracer.project(mid) else {
            break;
        };
        match l1_at(probe, map, mid) {
            Some(l) if (l < 0.0) == (l1_a < 0.0) => (a, l1_a) = (mid, l),
            Some(l) => (b, l1_b) = (mid, l),
            None => break,
        }
    }
    ([a, b], [l1_a, l1_b])
}

/// The GH points: each sign change of `l1` between neighbours of a Hopf segment, refined by
/// bisection along the curve until the bracket is [`BAUTIN_TOLERANCE`] wide in the parameters
/// (or at rounding), with `omega` and `l2` there. A sign change through a pole (`|l1|` at the
/// refined ends more than [`POLE_FACTOR`] times the segment's median, as where `omega -> 0` at
/// a BT point) is no GH point: it gets a note in `notes` instead.
pub(crate) fn bautin_points(
    segments: &[HopfSegment],
    tracer: &mut Tracer,
    map: &BoxMap,
    probe: &mut PointProbe,
    model: &Model,
    notes: &mut Vec<String>,
) -> Result<Vec<SpecialPoint>> {
    let mut out = Vec::new();
    let mut higher = None;
    for segment in segments {
        let typical = median_abs(segment.points.iter().map(|p| p.l1));
        for pair in segment.points.windows(2) {
            let (la, lb) = (pair[0].l1, pair[1].l1);
            if !(la.is_finite() && lb.is_finite() && la * lb < 0.0) {
                continue;
            }
            let start = [
                map.unit([pair[0].x, pair[0].y]),
                map.unit([pair[1].x, pair[1].y]),
            ];
            let ([a, b], [l1_a, l1_b]) = bracket_sign_change(start, [la, lb], tracer, map, probe);
            let z = map.point([0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]);
            let after = l1_a.abs().min(l1_b.abs());
            if after > POLE_FACTOR * typical {
                notes.push(format!(
                    "l1 changes sign near ({}, {}) through a pole, not through zero (|l1| is {:.3e} at the refined bracket's ends, against {:.3e} typical along the curve): no GH point there",
                    z[0], z[1], after, typical,
                ));
                continue;
            }
            let Some((j, x)) = probe.jacobian(z) else {
                continue;
            };
            if higher.is_none() {
                higher = Some(probe.solver.compiled().higher_forms(model)?);
            }
            let forms = probe.solver.compiled().forms(&x);
            let quintic = higher.as_mut().expect("compiled above").at(&x, forms);
            let Ok(c) = hopf_eval::bautin_coefficients(&j, &quintic) else {
                continue;
            };
            out.push(SpecialPoint {
                kind: SpecialKind::Bautin,
                x: z[0],
                y: z[1],
                omegas: vec![c.omega],
                l2: Some(c.l2),
                exact: None,
            });
        }
    }
    Ok(out)
}
