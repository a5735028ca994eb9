//! Two-parameter stability maps from the compiled coefficients and minors, without eigenvalue
//! solves: at each grid point the number of roots with positive real part from the signs of
//! Routh's first column `1, Delta_1, Delta_2/Delta_1, .., Delta_(n-1)/Delta_(n-2), a_n`, the
//! side of the Hopf curve (`Delta_(n-1)`) and of the fold curve (`a_n`). A quantity within
//! [`ZERO_TOLERANCE`] of its rounding scale is zero, and a
//! point where a Routh entry is zero is reported as on a curve or degenerate, never counted.

use crate::linear::ModelAnalysis;
use crate::model::Model;
use hopf_derive::{liu_quantities, Quantity};
use hopf_eval::MapAxis;
use rayon::prelude::*;

use super::compiled::CompiledModel;
use crate::error::{Error, Result};
use hopf_eval::compile::{compile, Evaluator, Output, PI};

/// Relative size below which a computed value counts as zero: far above the rounding error of
/// evaluating a polynomial (a small multiple of `1e-16` times its scale), far below any value
/// that decides a sign.
pub const ZERO_TOLERANCE: f64 = 1e-10;

/// `p` with every coefficient replaced by its magnitude: at `|x|` it bounds the terms' sum
/// (the rounding scale of `p`).
fn magnitudes(p: &hopf_poly::Poly) -> hopf_poly::Poly {
    let terms = p
        .terms()
        .map(|(c, e)| (num_traits::Signed::abs(c), e.to_vec()))
        .collect();
    hopf_poly::Poly::from_terms(p.vars(), terms)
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
    /// A quantity or its rounding scale overflows `f64` there: no sign is decided, no class is
    /// given.
    Overflow,
}

impl PointStatus {
    /// Every status.
    pub const ALL: [PointStatus; 7] = [
        PointStatus::Stable,
        PointStatus::Unstable,
        PointStatus::OnHopfCurve,
        PointStatus::OnFoldCurve,
        PointStatus::Degenerate,
        PointStatus::NoEquilibrium,
        PointStatus::Overflow,
    ];

    /// The status whose CSV word is `name`.
    pub fn from_name(name: &str) -> Option<PointStatus> {
        PointStatus::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The CSV word.
    pub fn name(self) -> &'static str {
        match self {
            PointStatus::Stable => "stable",
            PointStatus::Unstable => "unstable",
            PointStatus::OnHopfCurve => "hopf",
            PointStatus::OnFoldCurve => "fold",
            PointStatus::Degenerate => "degenerate",
            PointStatus::NoEquilibrium => "no_equilibrium",
            PointStatus::Overflow => "overflow",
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

/// One quantity of `J` whose sign a classification reads: where its `D J` value and rounding
/// scale stand in a batch, and whether its weight in `D` is odd (its sign flips with `D`'s).
#[derive(Clone, Copy, Debug)]
struct Tracked {
    value: usize,
    scale: usize,
    odd: bool,
}

/// The quantities a classification reads, fixed per degree: `Delta_1..Delta_(n-1)` and `a_n`
/// (Liu's positive quantities are among them).
#[derive(Clone, Debug)]
struct Layout {
    n: usize,
    tracked: Vec<Tracked>,
    /// Indices into `tracked` of Liu's positive quantities.
    liu: Vec<usize>,
    /// The point of every sign pattern (degree up to `MAX_TABLE_DEGREE`).
    table: Option<Vec<MapPoint>>,
}

impl Layout {
    fn new(n: usize, liu: &[Quantity]) -> Layout {
        let mut tracked: Vec<Tracked> = (1..n)
            .map(|k| Tracked {
                value: k - 1,
                scale: k - 1,
                odd: (k * (k + 1) / 2) % 2 == 1,
            })
            .collect();
        tracked.push(Tracked {
            value: n - 1,
            scale: n - 1,
            odd: n % 2 == 1,
        });
        let liu = liu
            .iter()
            .map(|q| match q {
                Quantity::Minor(k) => k - 1,
                Quantity::Coefficient(_) => n - 1,
            })
            .collect();
        let mut layout = Layout {
            n,
            tracked,
            liu,
            table: None,
        };
        layout.table = pattern_table(&layout);
        layout
    }
}

/// The sign of `J`'s quantity for every point of a batch, 0 where it is zero to rounding (or not
/// finite): one tight loop per quantity.
fn sign_codes(
    values: &[f64],
    bounds: &[f64],
    m: usize,
    layout: &Layout,
    codes: &mut Vec<f64>,
) -> bool {
    let n = layout.n;
    codes.clear();
    codes.resize(layout.tracked.len() * m, 0.0);
    let d = &values[n * m..(n + 1) * m];
    let mut undecided = false;
    for (t, q) in layout.tracked.iter().enumerate() {
        let v = &values[q.value * m..(q.value + 1) * m];
        let threshold = ZERO_TOLERANCE * bounds[q.scale];
        let out = &mut codes[t * m..(t + 1) * m];
        // In f64 lanes throughout, so that the loop vectorises: +1, -1, or 0 where undecided.
        for ((o, &v), &d) in out.iter_mut().zip(v).zip(d) {
            let sign = f64::from(u8::from(v > threshold)) - f64::from(u8::from(v < -threshold));
            let flip = if q.odd {
                1.0 - 2.0 * f64::from(u8::from(d < 0.0))
            } else {
                1.0
            };
            *o = sign * flip;
            undecided |= sign == 0.0;
        }
    }
    undecided
}

/// Re-decides point `j`'s undecided codes against its own rounding scales `scales` (the bound
/// over the batch was too coarse for them).
fn recheck(values: &[f64], scales: &[f64], m: usize, j: usize, layout: &Layout, codes: &mut [f64]) {
    let n = layout.n;
    let d = values[n * m + j];
    for (t, q) in layout.tracked.iter().enumerate() {
        let v = values[q.value * m + j];
        if codes[t * m + j] == 0.0 && v.abs() > ZERO_TOLERANCE * scales[q.scale] {
            let flip = if q.odd && d < 0.0 { -1.0 } else { 1.0 };
            codes[t * m + j] = if v > 0.0 { flip } else { -flip };
        }
    }
}

/// The point with sign codes `codes` (`J`'s signs of `Delta_1..Delta_(n-1)`, `a_n`; 0 where
/// zero to rounding). Routh's first column `1, Delta_1, Delta_2/Delta_1, .., a_n` has the
/// signs `1, s_1, s_2 s_1, .., s_(n-1) s_(n-2), s_n`; its sign changes are the roots with
/// positive real part. The first zero entry decides instead: `Delta_(n-1)` on the Hopf curve,
/// `a_n` on the fold curve, another minor degenerate.
fn classify_codes(codes: &[i8], layout: &Layout) -> MapPoint {
    let n = layout.n;
    let last = codes[n - 1];
    let mut point = MapPoint {
        unstable_roots: None,
        status: PointStatus::Degenerate,
        hopf_side: if n >= 2 { codes[n - 2] } else { 0 },
        fold_side: last,
        liu_positive: layout.liu.iter().all(|&t| codes[t] > 0),
    };
    let mut changes = 0u8;
    let (mut entry, mut previous) = (1i8, 1i8);
    for (t, &s) in codes[..n - 1].iter().enumerate() {
        if s == 0 {
            if t + 2 == n {
                point.status = if last == 0 {
                    PointStatus::OnFoldCurve
                } else {
                    PointStatus::OnHopfCurve
                };
            }
            return point;
        }
        let e = s * previous;
        changes += u8::from(e != entry);
        entry = e;
        previous = s;
    }
    if last == 0 {
        point.status = PointStatus::OnFoldCurve;
        return point;
    }
    changes += u8::from(last != entry);
    point.unstable_roots = Some(changes);
    point.status = if changes == 0 {
        PointStatus::Stable
    } else {
        PointStatus::Unstable
    };
    point
}

/// Largest degree whose every sign pattern (`3^n`) is tabulated.
const MAX_TABLE_DEGREE: usize = 10;

/// Every sign pattern's point, indexed by `sum (code_t + 1) 3^t`.
fn pattern_table(layout: &Layout) -> Option<Vec<MapPoint>> {
    let n = layout.n;
    (n <= MAX_TABLE_DEGREE).then(|| {
        (0..3usize.pow(n as u32))
            .map(|index| {
                let codes: Vec<i8> = (0..n)
                    .map(|t| ((index / 3usize.pow(t as u32)) % 3) as i8 - 1)
                    .collect();
                classify_codes(&codes, layout)
            })
            .collect()
    })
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

/// Reused buffers of a batch.
#[derive(Clone, Debug, Default)]
struct Buffers {
    inputs: Vec<f64>,
    abs_inputs: Vec<f64>,
    values: Vec<f64>,
    scales: Vec<f64>,
    squares: Vec<f64>,
    missing: Vec<bool>,
    overflow: Vec<bool>,
    codes: Vec<f64>,
    index: Vec<f64>,
    point_codes: Vec<i8>,
}

/// The compiled pieces a map needs, cloned per worker thread.
#[derive(Clone, Debug)]
pub struct MapEvaluator {
    model: CompiledModel,
    /// `Delta_1..Delta_(n-1)`, `a_n` and `D` of `D J`.
    values: Evaluator,
    /// The rounding scales of `Delta_1..Delta_(n-1)` and `a_n`.
    scales: Evaluator,
    /// Where the parameters start in the input vector.
    offset: usize,
    inputs: usize,
    layout: Layout,
    buffers: Buffers,
}

/// A batch's points and where `D` is zero or of each sign.
struct Batch {
    points: Vec<MapPoint>,
    /// Index of a point with `D = 0`, and whether positive and negative `D` occur.
    zero: Option<usize>,
    positive: Option<usize>,
    negative: Option<usize>,
}

impl MapEvaluator {
    /// The evaluator of `model` with its exact `analysis`.
    pub fn for_model(model: &Model, analysis: &ModelAnalysis) -> Result<MapEvaluator> {
        let compiled = CompiledModel::new(model)?;
        let owned: Vec<String> = compiled.input_names().to_vec();
        let names: Vec<&str> = owned.iter().map(String::as_str).collect();
        let h = &analysis.hurwitz;
        let n = h.coefficients.len() - 1;
        let mut tracked: Vec<(String, &hopf_poly::Poly)> = (1..n)
            .map(|k| (format!("Delta_{k}"), &h.minors[k - 1]))
            .collect();
        tracked.push((format!("a{n}"), &h.coefficients[n]));
        let mut values: Vec<Output> = tracked
            .iter()
            .map(|(name, p)| Output::poly(name, (*p).clone()))
            .collect();
        values.push(Output::poly(
            "D",
            analysis.linearisation.denominator.clone(),
        ));
        let scales: Vec<Output> = tracked
            .iter()
            .map(|(name, p)| Output::poly(&format!("abs_{name}"), magnitudes(p)))
            .collect();
        let (_, liu) = liu_quantities(n).ok_or(Error::Eval(hopf_eval::Error::NoComplexPair))?;
        Ok(MapEvaluator {
            offset: model.states.len(),
            inputs: names.len(),
            model: compiled,
            values: Evaluator::new(&compile(&values, &names, &[PI])?),
            scales: Evaluator::new(&compile(&scales, &names, &[PI])?),
            layout: Layout::new(n, &liu),
            buffers: Buffers::default(),
        })
    }

    /// Classifies the points whose parameters are `base`, except parameter `varying.0`, which
    /// takes the values `varying.1` (one point each).
    fn batch(&mut self, base: &[f64], varying: (usize, &[f64])) -> Batch {
        let m = varying.1.len();
        let root_count = self.model.root_count();
        let parameters = self.inputs - self.offset - root_count;
        let b = &mut self.buffers;
        b.inputs.clear();
        b.inputs.resize(self.inputs * m, 0.0);
        for (p, &value) in base.iter().enumerate().take(parameters) {
            let row = &mut b.inputs[(self.offset + p) * m..(self.offset + p + 1) * m];
            if p == varying.0 {
                row.copy_from_slice(varying.1);
            } else {
                row.fill(value);
            }
        }
        b.missing.clear();
        b.missing.resize(m, false);
        if root_count > 0 {
            self.model.root_squares_batch(&b.inputs, &mut b.squares, m);
            let first = self.offset + parameters;
            for r in 0..root_count {
                for j in 0..m {
                    let s2 = b.squares[r * m + j];
                    if s2.is_nan() || s2 < 0.0 {
                        b.missing[j] = true;
                    }
                    b.inputs[(first + r) * m + j] = s2.max(0.0).sqrt();
                }
            }
        }
        let n = self.layout.n;
        b.values.resize((n + 1) * m, 0.0);
        b.scales.resize(n, 0.0);
        self.values.evaluate_batch(&b.inputs, &mut b.values);
        // A quantity (or D) that is not finite has overflowed: its sign is not known.
        b.overflow.clear();
        b.overflow.resize(m, false);
        for t in 0..=n {
            for (o, v) in b.overflow.iter_mut().zip(&b.values[t * m..(t + 1) * m]) {
                *o |= !v.is_finite();
            }
        }
        // The scales are polynomials with non-negative coefficients at the inputs' magnitudes,
        // so at the largest magnitude of each input over the batch they bound every point's.
        // Only the varying parameter and the root symbols change along a batch.
        b.abs_inputs.clear();
        b.abs_inputs.resize(self.inputs, 0.0);
        for (p, value) in base.iter().enumerate().take(parameters) {
            b.abs_inputs[self.offset + p] = if p == varying.0 {
                varying
                    .1
                    .iter()
                    .fold(0.0f64, |a, v| if v.abs() > a { v.abs() } else { a })
            } else {
                value.abs()
            };
        }
        for r in self.offset + parameters..self.inputs {
            b.abs_inputs[r] =
                b.inputs[r * m..(r + 1) * m]
                    .iter()
                    .fold(0.0f64, |a, v| if *v > a { *v } else { a });
        }
        self.scales.evaluate(&b.abs_inputs, &mut b.scales);
        if sign_codes(&b.values, &b.scales, m, &self.layout, &mut b.codes) {
            for j in 0..m {
                if (0..n).any(|t| b.codes[t * m + j] == 0.0) {
                    b.abs_inputs.clear();
                    b.abs_inputs
                        .extend((0..self.inputs).map(|i| b.inputs[i * m + j].abs()));
                    self.scales.evaluate(&b.abs_inputs, &mut b.scales);
                    // A point's own rounding scale beyond f64 leaves its signs undecidable.
                    b.overflow[j] |= b.scales.iter().any(|s| !s.is_finite());
                    recheck(&b.values, &b.scales, m, j, &self.layout, &mut b.codes);
                }
            }
        }
        let d = &b.values[n * m..(n + 1) * m];
        let mut batch = Batch {
            points: Vec::with_capacity(m),
            zero: None,
            positive: None,
            negative: None,
        };
        b.index.clear();
        b.index.resize(m, 0.0);
        for t in 0..n {
            let weight = 3f64.powi(t as i32);
            for (i, &c) in b.index.iter_mut().zip(&b.codes[t * m..(t + 1) * m]) {
                *i += (c + 1.0) * weight;
            }
        }
        let no_equilibrium = MapPoint {
            unstable_roots: None,
            status: PointStatus::NoEquilibrium,
            hopf_side: 0,
            fold_side: 0,
            liu_positive: false,
        };
        let overflow = MapPoint {
            status: PointStatus::Overflow,
            ..no_equilibrium
        };
        match &self.layout.table {
            Some(table) => {
                batch
                    .points
                    .extend(b.index.iter().zip(&b.missing).zip(&b.overflow).map(
                        |((&i, &gone), &over)| {
                            if gone {
                                no_equilibrium
                            } else if over {
                                overflow
                            } else {
                                table[i as usize]
                            }
                        },
                    ))
            }
            None => {
                for j in 0..m {
                    b.point_codes.clear();
                    b.point_codes
                        .extend((0..n).map(|t| b.codes[t * m + j] as i8));
                    batch.points.push(if b.missing[j] {
                        no_equilibrium
                    } else if b.overflow[j] {
                        overflow
                    } else {
                        classify_codes(&b.point_codes, &self.layout)
                    });
                }
            }
        }
        // One vectorisable pass for the signs of D; the positions only where one occurs. A
        // point whose values overflowed says nothing about D.
        let (mut zero, mut positive, mut negative) = (false, false, false);
        for ((&dj, &gone), &over) in d.iter().zip(&b.missing).zip(&b.overflow) {
            let seen = !gone & !over;
            positive |= seen & (dj > 0.0);
            negative |= seen & (dj < 0.0);
            zero |= seen & (dj == 0.0);
        }
        let present = |j: &usize| !b.missing[*j] && !b.overflow[*j];
        if zero {
            batch.zero = (0..m).filter(present).find(|&j| d[j] == 0.0);
        }
        if positive {
            batch.positive = (0..m).filter(present).find(|&j| d[j] > 0.0);
        }
        if negative {
            batch.negative = (0..m).filter(present).find(|&j| d[j] < 0.0);
        }
        batch
    }

    /// The point at parameter values `values`.
    pub fn point(&mut self, values: &[f64]) -> MapPoint {
        self.batch(values, (0, &values[..1])).points[0]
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

/// The map over the rows `rows` (all rows, or a shard's), in parallel, calling `progress` after
/// each row. `Err(DenominatorVanishes)` where `D` is zero at a grid point or takes both signs
/// over the rows (then, being a polynomial, it vanishes between them).
pub fn stability_map(
    evaluator: &MapEvaluator,
    base: &[f64],
    x: &MapAxis,
    y: &MapAxis,
    rows: &[usize],
    progress: &(dyn Fn() + Sync),
) -> Result<StabilityMap> {
    let xs: Vec<f64> = (0..x.count).map(|i| x.value(i)).collect();
    let computed: Vec<(usize, Batch)> = rows
        .par_iter()
        .map_init(
            || (evaluator.clone(), base.to_vec()),
            |(e, values), &j| {
                values[y.parameter] = y.value(j);
                let batch = e.batch(values, (x.parameter, &xs));
                progress();
                (j, batch)
            },
        )
        .collect();
    let at = |j: usize, i: usize| Error::DenominatorVanishes {
        x: x.value(i),
        y: y.value(j),
    };
    if let Some((j, b)) = computed.iter().find(|(_, b)| b.zero.is_some()) {
        return Err(at(*j, b.zero.expect("found")));
    }
    let positive = computed
        .iter()
        .find_map(|(j, b)| b.positive.map(|i| (*j, i)));
    let negative = computed
        .iter()
        .find_map(|(j, b)| b.negative.map(|i| (*j, i)));
    if let (Some(_), Some((j, i))) = (positive, negative) {
        return Err(at(j, i));
    }
    Ok(StabilityMap {
        x: x.clone(),
        y: y.clone(),
        rows: computed.into_iter().map(|(j, b)| (j, b.points)).collect(),
    })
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
