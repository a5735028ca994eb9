//! Two-parameter stability maps from the compiled coefficients and minors, without eigenvalue
//! solves: at each grid point the number of roots with positive real part from the signs of
//! Routh's first column `1, Delta_1, Delta_2/Delta_1, .., Delta_(n-1)/Delta_(n-2), a_n`, the
//! side of the Hopf curve (`Delta_(n-1)`) and of the fold curve (`a_n`). A quantity within
//! [`ZERO_TOLERANCE`](super::quantities::ZERO_TOLERANCE) of its rounding scale is zero, and a
//! point where a Routh entry is zero is reported as on a curve or degenerate, never counted.

use hopf_derive::liu_quantities;
use rayon::prelude::*;

use super::compiled::CompiledModel;
use super::quantities::{CompiledQuantities, Quantities};
use crate::error::{Error, Result};

/// One axis of a map: parameter index, ends (included) and number of points.
#[derive(Clone, Debug)]
pub struct MapAxis {
    /// The parameter's index.
    pub parameter: usize,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values (at least 2).
    pub count: usize,
}

impl MapAxis {
    /// The `k`-th value.
    pub fn value(&self, k: usize) -> f64 {
        if self.count <= 1 {
            return self.lo;
        }
        self.lo + (self.hi - self.lo) * k as f64 / (self.count - 1) as f64
    }
}

/// What a grid point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointStatus {
    /// Every root has a negative real part.
    Stable,
    /// Some root has a positive real part.
    Unstable,
    /// `Delta_(n-1) = 0` there with the other Routh entries non-zero: a pair of roots on the
    /// imaginary axis (the Hopf curve when Liu's other conditions hold).
    OnHopfCurve,
    /// `a_n = 0`: a zero root (the fold or branch curve).
    OnFoldCurve,
    /// Another Routh entry is zero: the count is not decided by the signs.
    Degenerate,
    /// The equilibrium does not exist there (a root symbol's square is negative).
    NoEquilibrium,
}

impl PointStatus {
    /// The CSV word.
    pub fn name(self) -> &'static str {
        match self {
            PointStatus::Stable => "stable",
            PointStatus::Unstable => "unstable",
            PointStatus::OnHopfCurve => "hopf",
            PointStatus::OnFoldCurve => "fold",
            PointStatus::Degenerate => "degenerate",
            PointStatus::NoEquilibrium => "no_equilibrium",
        }
    }
}

/// One grid point of a map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapPoint {
    /// Roots with positive real part, where decided.
    pub unstable_roots: Option<u8>,
    /// The status.
    pub status: PointStatus,
    /// The sign of `Delta_(n-1)` (0 where zero or undefined).
    pub hopf_side: i8,
    /// The sign of `a_n`.
    pub fold_side: i8,
    /// Whether Liu's conditions other than `Delta_(n-1) = 0` hold (where the Hopf curve is).
    pub liu_positive: bool,
}

fn sign(v: f64, zero: bool) -> i8 {
    if zero || !v.is_finite() {
        0
    } else if v > 0.0 {
        1
    } else {
        -1
    }
}

/// Classifies one point from its quantities.
pub fn classify(q: &Quantities, liu: &[hopf_derive::Quantity]) -> MapPoint {
    let n = q.coefficients.len() - 1;
    let last_zero = q.last_is_zero();
    let hopf_zero = n >= 2 && q.minor_is_zero(n - 1);
    let liu_positive = liu.iter().all(|c| *c.of(&q.coefficients, &q.minors) > 0.0);
    let mut point = MapPoint {
        unstable_roots: None,
        status: PointStatus::Degenerate,
        hopf_side: if n >= 2 {
            sign(q.minors[n - 2], hopf_zero)
        } else {
            0
        },
        fold_side: sign(q.coefficients[n], last_zero),
        liu_positive,
    };
    if !q
        .minors
        .iter()
        .chain(&q.coefficients)
        .all(|v| v.is_finite())
    {
        return point;
    }
    let inner_zero = (1..n.saturating_sub(1)).any(|k| q.minor_is_zero(k));
    if inner_zero {
        return point;
    }
    if last_zero {
        point.status = PointStatus::OnFoldCurve;
        return point;
    }
    if hopf_zero {
        point.status = PointStatus::OnHopfCurve;
        return point;
    }
    // Routh's first column: 1, Delta_1, Delta_2/Delta_1, ..., a_n.
    let mut signs = vec![1.0f64];
    let mut previous = 1.0;
    for k in 1..n {
        signs.push(q.minors[k - 1].signum() * previous);
        previous = q.minors[k - 1].signum();
    }
    signs.push(q.coefficients[n].signum());
    let changes = signs.windows(2).filter(|w| w[0] != w[1]).count() as u8;
    point.unstable_roots = Some(changes);
    point.status = if changes == 0 {
        PointStatus::Stable
    } else {
        PointStatus::Unstable
    };
    point
}

/// A stability map: `rows[j][i]` is the point `(x_i, y_j)`.
#[derive(Clone, Debug)]
pub struct StabilityMap {
    /// The x axis.
    pub x: MapAxis,
    /// The y axis.
    pub y: MapAxis,
    /// The rows computed (all, or a shard's), each with its index.
    pub rows: Vec<(usize, Vec<MapPoint>)>,
}

/// The compiled pieces a map needs, cloned per worker thread.
#[derive(Clone, Debug)]
pub struct MapEvaluator {
    model: CompiledModel,
    quantities: CompiledQuantities,
    liu: Vec<hopf_derive::Quantity>,
    q: Quantities,
}

impl MapEvaluator {
    /// From a compiled model and its compiled quantities.
    pub fn new(model: CompiledModel, quantities: CompiledQuantities, n: usize) -> Result<Self> {
        let (_, liu) = liu_quantities(n).ok_or(Error::NoComplexPair)?;
        Ok(MapEvaluator {
            model,
            quantities,
            liu,
            q: Quantities::default(),
        })
    }

    /// The point at parameter values `values`.
    pub fn point(&mut self, values: &[f64]) -> MapPoint {
        match self.model.parameter_point(values) {
            Ok(x) => {
                self.quantities.evaluate(&x, &mut self.q);
                classify(&self.q, &self.liu)
            }
            Err(_) => MapPoint {
                unstable_roots: None,
                status: PointStatus::NoEquilibrium,
                hopf_side: 0,
                fold_side: 0,
                liu_positive: false,
            },
        }
    }

    /// The common denominator at `values` (NaN where the equilibrium does not exist).
    pub fn denominator(&mut self, values: &[f64]) -> f64 {
        match self.model.parameter_point(values) {
            Ok(x) => {
                self.quantities.evaluate(&x, &mut self.q);
                self.q.denominator
            }
            Err(_) => f64::NAN,
        }
    }

    /// Roots with positive real part at `values` by the eigenvalues of the numeric Jacobian
    /// at the equilibrium (the baseline); `None` where there is no equilibrium.
    pub fn eigen_unstable_roots(&mut self, values: &[f64]) -> Option<u8> {
        let x = self.model.point(values).ok()?;
        let j = self.model.jacobian(&x);
        Some(
            j.complex_eigenvalues()
                .iter()
                .filter(|z| z.re > 0.0)
                .count() as u8,
        )
    }
}

/// Checks that the denominators keep one sign over the grid: `Err(DenominatorVanishes)` names
/// the first grid point where one is zero or changes sign from its neighbour.
pub fn check_denominators(
    evaluator: &MapEvaluator,
    base: &[f64],
    x: &MapAxis,
    y: &MapAxis,
) -> Result<()> {
    let bad: Option<(f64, f64)> = (0..y.count).into_par_iter().find_map_any(|j| {
        let mut e = evaluator.clone();
        let mut values = base.to_vec();
        values[y.parameter] = y.value(j);
        let mut previous = f64::NAN;
        for i in 0..x.count {
            values[x.parameter] = x.value(i);
            let d = e.denominator(&values);
            let crossed = d.is_finite() && previous.is_finite() && d.signum() != previous.signum();
            if d == 0.0 || crossed || d.is_infinite() {
                return Some((x.value(i), y.value(j)));
            }
            if d.is_finite() {
                previous = d;
            }
        }
        None
    });
    match bad {
        Some((a, b)) => Err(Error::DenominatorVanishes { x: a, y: b }),
        None => Ok(()),
    }
}

/// The map over the rows `rows` (all rows, or a shard's), in parallel, calling `progress` after
/// each row.
pub fn stability_map(
    evaluator: &MapEvaluator,
    base: &[f64],
    x: &MapAxis,
    y: &MapAxis,
    rows: &[usize],
    progress: &(dyn Fn() + Sync),
) -> StabilityMap {
    let computed: Vec<(usize, Vec<MapPoint>)> = rows
        .par_iter()
        .map_init(
            || (evaluator.clone(), base.to_vec()),
            |(e, values), &j| {
                values[y.parameter] = y.value(j);
                let row = (0..x.count)
                    .map(|i| {
                        values[x.parameter] = x.value(i);
                        e.point(values)
                    })
                    .collect();
                progress();
                (j, row)
            },
        )
        .collect();
    StabilityMap {
        x: x.clone(),
        y: y.clone(),
        rows: computed,
    }
}

/// The eigenvalue map of the same grid (the baseline the bench compares with).
pub fn eigen_map(
    evaluator: &MapEvaluator,
    base: &[f64],
    x: &MapAxis,
    y: &MapAxis,
) -> Vec<Vec<Option<u8>>> {
    (0..y.count)
        .into_par_iter()
        .map_init(
            || (evaluator.clone(), base.to_vec()),
            |(e, values), j| {
                values[y.parameter] = y.value(j);
                (0..x.count)
                    .map(|i| {
                        values[x.parameter] = x.value(i);
                        e.eigen_unstable_roots(values)
                    })
                    .collect()
            },
        )
        .collect()
}
