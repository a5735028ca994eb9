//! The stability chart of the heated panel in the `(p1, R_T)` plane: each cell is "flat and
//! stable", "buckled and static", "limit-cycle flutter" or "non-periodic motion".
//!
//! How a cell is decided, in this order:
//! 1. **The exact criterion.** The flat panel is stable iff Routh-Hurwitz holds for its
//!    compiled coefficients and minors (`a_n > 0`, `Delta_1..Delta_(n-1) > 0`): flat and stable.
//! 2. **Continuation.** Otherwise, where the buckled branch of this `R_T` (continued from
//!    `p1 = 0`) reaches `p1` and is stable there: buckled and static.
//! 3. **Simulation** ([`settle`]), from beside the buckled state where the flat one is
//!    statically unstable, else from the flat state: at rest is buckled and static (a deflected
//!    rest state the continuation did not reach), a closing Poincare section is limit-cycle
//!    flutter, a section that does not close within the budget is non-periodic motion; a cell
//!    whose integration fails (too fast to follow within the step budget) is `undecided`.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use hopf_derive::Algorithm;
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_eval::MapAxis;
use hopf_eval::{format_number, format_optional};
use hopf_jobs::{Provenance, Shard};
use nalgebra::DVector;
use rayon::prelude::*;

use crate::buckled::{buckled_branch, BuckledBranch};
use crate::derivation::derive_panel;
use crate::dynamics::PanelDynamics;
use crate::error::{Error, Result};
use crate::flutter::{FlutterSolver, Method, MAX_P1};
use crate::lco::{settle, LcoPoint, MotionKind, DEFAULT_CHUNK_STEPS};

/// The kind of a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    /// The flat panel is asymptotically stable.
    FlatStable,
    /// The panel rests deflected.
    BuckledStatic,
    /// A stable limit cycle.
    LimitCycle,
    /// Neither at rest nor periodic.
    NonPeriodic,
    /// Not decided: the simulation failed (the motion became too fast to follow within the
    /// step budget). Reported, not guessed.
    Undecided,
}

impl Region {
    /// Every region.
    pub const ALL: [Region; 5] = [
        Region::FlatStable,
        Region::BuckledStatic,
        Region::LimitCycle,
        Region::NonPeriodic,
        Region::Undecided,
    ];

    /// The CSV word.
    pub fn name(self) -> &'static str {
        match self {
            Region::FlatStable => "flat-stable",
            Region::BuckledStatic => "buckled-static",
            Region::LimitCycle => "limit-cycle",
            Region::NonPeriodic => "non-periodic",
            Region::Undecided => "undecided",
        }
    }

    /// The region whose CSV word is `name`.
    pub fn from_name(name: &str) -> Option<Region> {
        Region::ALL.into_iter().find(|r| r.name() == name)
    }
}

impl DecidedBy {
    /// Every way of deciding.
    pub const ALL: [DecidedBy; 3] = [
        DecidedBy::Criterion,
        DecidedBy::Continuation,
        DecidedBy::Simulation,
    ];

    /// The way whose CSV word is `name`.
    pub fn from_name(name: &str) -> Option<DecidedBy> {
        DecidedBy::ALL.into_iter().find(|d| d.name() == name)
    }
}

/// What decided a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DecidedBy {
    /// Routh-Hurwitz on the compiled exact polynomials.
    Criterion,
    /// The continued buckled branch.
    Continuation,
    /// Time integration.
    Simulation,
}

impl DecidedBy {
    /// The CSV word.
    pub fn name(self) -> &'static str {
        match self {
            DecidedBy::Criterion => "criterion",
            DecidedBy::Continuation => "continuation",
            DecidedBy::Simulation => "simulation",
        }
    }
}

/// One cell of the chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionCell {
    /// The region.
    pub region: Region,
    /// What was measured of the panel there (which quantities depends on what decided it).
    pub measured: CellMeasures,
    /// What decided it.
    pub decided_by: DecidedBy,
    /// Where the cell was simulated from beside a buckled state: the region the panel settles in
    /// from the flat state instead, if that differs (two attractors coexist: the cell is
    /// multistable). `None` otherwise.
    pub other_region: Option<Region>,
}

/// The quantities measured in a cell, each named for what it is; `None` where the deciding
/// method does not measure it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CellMeasures {
    /// `|q|` of the rest state: 0 on the flat state (criterion), the continued buckled state's
    /// norm (continuation).
    pub q_norm: Option<f64>,
    /// The mean of `q1` over the last simulated chunk (simulation): the deflection of a rest
    /// state reached by simulation, the centre of a cycle.
    pub mean_q1: Option<f64>,
    /// Half the range of `q1` over the last simulated chunk (simulation): a cycle's amplitude.
    pub q1_half_range: Option<f64>,
}

/// The flat panel's Routh-Hurwitz test on compiled exact polynomials.
#[derive(Clone, Debug)]
pub struct FlatCriterion {
    evaluator: Evaluator,
    values: Vec<f64>,
}

impl FlatCriterion {
    /// Compiles `Delta_1..Delta_(n-1)` and `a_n` of the `modes`-mode flat panel.
    pub fn new(modes: usize) -> Result<FlatCriterion> {
        let d = derive_panel(modes, Algorithm::Modular)?;
        let n = d.coefficients.len() - 1;
        let mut outputs: Vec<Output> = d.minors[..n - 1]
            .iter()
            .enumerate()
            .map(|(k, p)| Output::poly(&format!("Delta_{}", k + 1), p.clone()))
            .collect();
        outputs.push(Output::poly("a_n", d.coefficients[n].clone()));
        let evaluator = Evaluator::new(&compile(&outputs, &["p1", "p2", "R_T"], &[PI])?);
        Ok(FlatCriterion {
            values: vec![0.0; outputs.len()],
            evaluator,
        })
    }

    /// Whether the flat panel is asymptotically stable at `(p1, p2, R_T)`.
    pub fn stable(&mut self, p1: f64, p2: f64, r_t: f64) -> bool {
        self.evaluator.evaluate(&[p1, p2, r_t], &mut self.values);
        self.values.iter().all(|v| *v > 0.0)
    }
}

/// Everything one row of the chart (one `R_T`) needs.
#[derive(Clone)]
pub struct RegionRow<'a> {
    /// The panel.
    pub dynamics: &'a PanelDynamics,
    /// The flat criterion (cloned per worker).
    pub criterion: FlatCriterion,
    /// The buckled branch of this `R_T`, if any.
    pub branch: Option<BuckledBranch>,
    /// The aerodynamic damping.
    pub p2: f64,
    /// The thermal load.
    pub r_t: f64,
}

impl RegionRow<'_> {
    /// Prepares a row: the buckled branch continued up to `p1_max`.
    pub fn new(
        dynamics: &PanelDynamics,
        criterion: FlatCriterion,
        p2: f64,
        r_t: f64,
        p1_max: f64,
    ) -> Result<RegionRow<'_>> {
        Ok(RegionRow {
            branch: buckled_branch(dynamics, p2, r_t, p1_max.max(1.0))?,
            dynamics,
            criterion,
            p2,
            r_t,
        })
    }

    /// The buckled state at `p1` on the branch, refined by Newton's method, if the branch
    /// reaches `p1` (before it ends or loses stability).
    fn buckled_at(&self, p1: f64) -> Option<(Vec<f64>, f64)> {
        let b = self.branch.as_ref()?;
        let last = b.points.last()?;
        if p1 > last.p1 {
            return None;
        }
        let nearest = b
            .points
            .iter()
            .min_by(|u, v| (u.p1 - p1).abs().total_cmp(&(v.p1 - p1).abs()))?;
        let q = crate::buckled::refine(self.dynamics, &nearest.q, p1, self.r_t).ok()?;
        let a = self.dynamics.jacobian_at(&q, p1, self.p2, self.r_t).ok()?;
        Some((q, hopf_eval::spectral_abscissa(&a)))
    }

    /// Classifies the cell at `p1`.
    pub fn cell(&mut self, p1: f64) -> Result<RegionCell> {
        if self.criterion.stable(p1, self.p2, self.r_t) {
            return Ok(RegionCell {
                region: Region::FlatStable,
                measured: CellMeasures {
                    q_norm: Some(0.0),
                    ..CellMeasures::default()
                },
                decided_by: DecidedBy::Criterion,
                other_region: None,
            });
        }
        let buckled = self.buckled_at(p1);
        if let Some((q, abscissa)) = &buckled {
            if *abscissa < 0.0 {
                return Ok(RegionCell {
                    region: Region::BuckledStatic,
                    measured: CellMeasures {
                        q_norm: Some(q.iter().map(|v| v * v).sum::<f64>().sqrt()),
                        ..CellMeasures::default()
                    },
                    decided_by: DecidedBy::Continuation,
                    other_region: None,
                });
            }
        }
        let n = self.dynamics.modes();
        let mut x0 = DVector::zeros(2 * n);
        if let Some((q, _)) = &buckled {
            for (i, v) in q.iter().enumerate() {
                x0[i] = *v;
            }
        }
        x0[0] += 1e-3;
        let Some((region, motion)) = self.settle_from(p1, x0) else {
            return Ok(RegionCell {
                region: Region::Undecided,
                measured: CellMeasures::default(),
                decided_by: DecidedBy::Simulation,
                other_region: None,
            });
        };
        // Where the panel also has a buckled state, the flat state is a second start: the two
        // may settle on different attractors.
        let other_region = buckled.as_ref().and_then(|_| {
            let mut flat = DVector::zeros(2 * n);
            flat[0] = 1e-3;
            self.settle_from(p1, flat)
                .map(|(r, _)| r)
                .filter(|r| *r != region)
        });
        Ok(RegionCell {
            region,
            measured: CellMeasures {
                q_norm: None,
                mean_q1: Some(motion.mean_q1),
                q1_half_range: Some(motion.amplitude),
            },
            decided_by: DecidedBy::Simulation,
            other_region,
        })
    }

    /// The region the panel settles in at `p1` from `x0`, and its motion; `None` where the
    /// integration fails.
    fn settle_from(&self, p1: f64, x0: DVector<f64>) -> Option<(Region, LcoPoint)> {
        let motion = settle(
            self.dynamics,
            p1,
            self.p2,
            self.r_t,
            x0,
            DEFAULT_CHUNK_STEPS,
        )
        .ok()?;
        let region = match motion.kind {
            MotionKind::Static => Region::BuckledStatic,
            MotionKind::Periodic => Region::LimitCycle,
            MotionKind::NonPeriodic => Region::NonPeriodic,
        };
        Some((region, motion))
    }
}

/// The model of `modes` modes with its dynamics and criterion.
pub fn chart_parts(modes: usize) -> Result<(PanelDynamics, FlatCriterion)> {
    Ok((PanelDynamics::of_modes(modes)?, FlatCriterion::new(modes)?))
}

/// The most cells a chart takes (each may need a simulation).
pub const MAX_CELLS: usize = 1_000_000;

/// A chart to compute: the panel (`modes`, `p2`) and the axes of `p1` (columns) and `R_T`
/// (rows), checked: each axis of at least 2 finite values, `p1 >= 0`, at most [`MAX_CELLS`].
#[derive(Clone, Debug)]
pub struct ChartSpec {
    /// Galerkin modes.
    pub modes: usize,
    /// The aerodynamic damping.
    pub p2: f64,
    /// The `p1` values, one per column.
    pub p1: MapAxis,
    /// The `R_T` values, one per row.
    pub r_t: MapAxis,
}

/// One of a chart's two axes, for errors about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChartAxis {
    /// The columns' `p1`.
    P1,
    /// The rows' `R_T`.
    RT,
}

impl ChartSpec {
    /// The chart of `modes` modes at `p2` over the axes, or why it cannot be made.
    pub fn new(modes: usize, p2: f64, p1: MapAxis, r_t: MapAxis) -> Result<ChartSpec> {
        let bad = |axis: ChartAxis, why: &str| Error::ChartAxis {
            axis,
            why: why.to_string(),
        };
        for (name, axis) in [(ChartAxis::P1, &p1), (ChartAxis::RT, &r_t)] {
            if axis.count < 2 {
                return Err(bad(name, "a chart needs at least 2 points on each axis"));
            }
            if !(axis.lo.is_finite() && axis.hi.is_finite()) {
                return Err(bad(name, "the values of a chart's axis must be finite"));
            }
        }
        if p1.lo < 0.0 || p1.hi < 0.0 {
            return Err(bad(ChartAxis::P1, "p1 must not be negative"));
        }
        if p1.lo.max(p1.hi) > MAX_P1 {
            return Err(bad(
                ChartAxis::P1,
                &format!("p1 must be at most {MAX_P1:e}, as far as the flutter search goes"),
            ));
        }
        let cells = p1.count.saturating_mul(r_t.count);
        if cells > MAX_CELLS {
            return Err(Error::TooManyCells {
                cells,
                limit: MAX_CELLS,
            });
        }
        Ok(ChartSpec { modes, p2, p1, r_t })
    }
}

/// A chart, or a shard's rows of it: row `j` (its `R_T` index) and its cells, by `p1`.
#[derive(Clone, Debug)]
pub struct Chart {
    /// What was charted.
    pub spec: ChartSpec,
    /// The rows computed, in increasing `j`.
    pub rows: Vec<(usize, Vec<RegionCell>)>,
}

impl Chart {
    /// How many cells are multistable (another attractor from the flat state).
    pub fn multistable(&self) -> usize {
        self.rows
            .iter()
            .flat_map(|(_, cells)| cells)
            .filter(|c| c.other_region.is_some())
            .count()
    }

    /// How many cells are of region `r`.
    pub fn count(&self, r: Region) -> usize {
        self.rows
            .iter()
            .flat_map(|(_, cells)| cells)
            .filter(|c| c.region == r)
            .count()
    }
}

/// The rows of `spec` that `shard` takes: each row's buckled branch in parallel, then every
/// cell in parallel (a worker per cell: the cells of a row differ in cost by orders of
/// magnitude, a worker per row left a core idle); `progress` is called once per finished row.
pub fn chart(spec: &ChartSpec, shard: Shard, progress: &(dyn Fn() + Sync)) -> Result<Chart> {
    let (dynamics, criterion) = chart_parts(spec.modes)?;
    let (x, y) = (&spec.p1, &spec.r_t);
    let indices: Vec<usize> = shard.items(y.count).collect();
    let rows = indices
        .par_iter()
        .map(|&j| RegionRow::new(&dynamics, criterion.clone(), spec.p2, y.value(j), x.hi))
        .collect::<Result<Vec<_>>>()?;
    let unfinished: Vec<AtomicUsize> = rows.iter().map(|_| AtomicUsize::new(x.count)).collect();
    let cells = (0..rows.len() * x.count)
        .into_par_iter()
        .map(|k| {
            let (row, i) = (k / x.count, k % x.count);
            let cell = rows[row].clone().cell(x.value(i));
            if unfinished[row].fetch_sub(1, Ordering::Relaxed) == 1 {
                progress();
            }
            cell
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Chart {
        spec: spec.clone(),
        rows: indices
            .into_iter()
            .zip(cells.chunks(x.count).map(<[RegionCell]>::to_vec))
            .collect(),
    })
}

/// The flat panel's curves across a chart, from the exact criterion on a fine `R_T` grid of
/// their own ([`CURVE_POINTS`], not the chart's rows): the Hopf curve `(p1_cr, R_T)` and the
/// divergence line `(p1_div, R_T)`, where inside the chart's `p1` range.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FlatCurves {
    /// `(p1_cr, R_T)`, increasing in `R_T`.
    pub hopf: Vec<(f64, f64)>,
    /// `(p1_div, R_T)`, increasing in `R_T`.
    pub divergence: Vec<(f64, f64)>,
}

/// The `R_T` values at which the chart's curves are solved.
pub const CURVE_POINTS: usize = 401;

/// The flat panel's Hopf curve and divergence line over the `R_T` range of `spec`; an `R_T`
/// without a flat flutter point contributes no point. The divergence line starts at
/// `(0, pi^2)`, where `det K(0) = (pi^4 - pi^2 R_T) ...` vanishes (mode 1 buckles), when the
/// range holds `pi^2`.
pub fn flat_curves(spec: &ChartSpec) -> Result<FlatCurves> {
    let mut solver = FlutterSolver::new(Method::Hurwitz, spec.modes)?;
    let grid = MapAxis {
        count: CURVE_POINTS,
        ..spec.r_t.clone()
    };
    let pi2 = std::f64::consts::PI.powi(2);
    let (lo, hi) = (grid.lo.min(grid.hi), grid.lo.max(grid.hi));
    let mut curves = FlatCurves::default();
    for r_t in (0..grid.count).map(|j| grid.value(j)) {
        if (lo..=hi).contains(&pi2) && curves.divergence.is_empty() && r_t > pi2 {
            curves.divergence.push((0.0, pi2));
        }
        if let Ok(f) = solver.solve(spec.p2, r_t) {
            if f.p1_cr <= spec.p1.hi {
                curves.hopf.push((f.p1_cr, r_t));
            }
            if let Some(d) = f.p1_div.filter(|d| *d <= spec.p1.hi) {
                curves.divergence.push((d, r_t));
            }
        }
    }
    Ok(curves)
}

/// The shard files' prefix: `regions.shard-I-of-N.csv`.
pub const SHARD_PREFIX: &str = "regions";

/// The columns of `regions.csv`.
pub const COLUMNS: [&str; 8] = [
    "p1",
    "R_T",
    "region",
    "decided_by",
    "q_norm",
    "mean_q1",
    "q1_half_range",
    "other_region",
];

/// What produced a chart's shard (`regions.shard-I-of-N.json`): shards merge only when every
/// field but `shard` agrees.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ChartRecord {
    /// The version of hopf that wrote it.
    pub hopf: String,
    /// Galerkin modes.
    pub modes: usize,
    /// The aerodynamic damping.
    pub p2: f64,
    /// The `p1` axis: first value, last value, count.
    pub p1: (f64, f64, usize),
    /// The `R_T` axis: first value, last value, count.
    pub r_t: (f64, f64, usize),
    /// `I/N`.
    pub shard: String,
}

impl ChartRecord {
    /// The record of `shard` of `spec`.
    pub fn of(spec: &ChartSpec, shard: Shard) -> ChartRecord {
        let ends = |a: &MapAxis| (a.lo, a.hi, a.count);
        ChartRecord {
            hopf: env!("CARGO_PKG_VERSION").to_string(),
            modes: spec.modes,
            p2: spec.p2,
            p1: ends(&spec.p1),
            r_t: ends(&spec.r_t),
            shard: shard.to_string(),
        }
    }

    /// The chart it describes, checked again (a record is read from a file).
    pub fn spec(&self) -> Result<ChartSpec> {
        let axis = |(lo, hi, count): (f64, f64, usize)| MapAxis {
            parameter: 0,
            lo,
            hi,
            count,
        };
        ChartSpec::new(self.modes, self.p2, axis(self.p1), axis(self.r_t))
    }
}

impl Provenance for ChartRecord {
    const WRITER: &'static str = "hopf regions";

    fn items(&self) -> usize {
        self.r_t.2
    }

    fn rows_per_item(&self) -> usize {
        self.p1.2
    }
}

/// The CSV table of a chart's rows (`regions.csv`, or a shard's table with the header only in
/// shard 1).
pub fn table(chart: &Chart, header: bool) -> String {
    let (x, y) = (&chart.spec.p1, &chart.spec.r_t);
    let rows = chart.rows.iter().flat_map(|(j, cells)| {
        cells.iter().enumerate().map(move |(i, c)| {
            let m = &c.measured;
            [
                format_number(x.value(i)),
                format_number(y.value(*j)),
                c.region.name().to_string(),
                c.decided_by.name().to_string(),
                format_optional(m.q_norm),
                format_optional(m.mean_q1),
                format_optional(m.q1_half_range),
                c.other_region
                    .map_or(String::new(), |r| r.name().to_string()),
            ]
        })
    });
    hopf_jobs::csv::write_rows(header.then_some(&COLUMNS[..]), rows)
}

/// The shards of a chart in `dir`, merged into the whole chart: every shard of one command,
/// each cell where the job puts it (its coordinates as written there).
pub fn merge(dir: &Path) -> Result<(Chart, usize)> {
    let layout = hopf_jobs::Table {
        prefix: SHARD_PREFIX,
        header: &|_: &ChartRecord| COLUMNS.iter().map(|c| c.to_string()).collect(),
        width: COLUMNS.len(),
    };
    let merged = hopf_jobs::merge(dir, &layout, |row, slot, record| {
        let (nx, [lo_x, hi_x], [lo_y, hi_y]) = (
            record.p1.2,
            [record.p1.0, record.p1.1],
            [record.r_t.0, record.r_t.1],
        );
        let at = |lo: f64, hi: f64, count: usize, k: usize| {
            format_number(
                MapAxis {
                    parameter: 0,
                    lo,
                    hi,
                    count,
                }
                .value(k),
            )
        };
        let (i, j) = (slot % nx, slot / nx);
        let f = &row.fields;
        if f[0] != at(lo_x, hi_x, nx, i) || f[1] != at(lo_y, hi_y, record.r_t.2, j) {
            return Err(format!(
                "the cell ({}, {}) stands where the chart has p1 = {}, R_T = {}",
                f[0],
                f[1],
                at(lo_x, hi_x, nx, i),
                at(lo_y, hi_y, record.r_t.2, j)
            ));
        }
        let number = |k: usize| -> std::result::Result<Option<f64>, String> {
            match f[k].as_str() {
                "" => Ok(None),
                text => text
                    .parse()
                    .map(Some)
                    .map_err(|_| format!("{} is not a number", COLUMNS[k])),
            }
        };
        Ok(RegionCell {
            region: Region::from_name(&f[2]).ok_or("not a region")?,
            decided_by: DecidedBy::from_name(&f[3]).ok_or("not a way of deciding a cell")?,
            measured: CellMeasures {
                q_norm: number(4)?,
                mean_q1: number(5)?,
                q1_half_range: number(6)?,
            },
            other_region: match f[7].as_str() {
                "" => None,
                name => Some(Region::from_name(name).ok_or("not a region")?),
            },
        })
    })?;
    let spec = merged.provenance.spec()?;
    let width = spec.p1.count;
    let rows = merged
        .rows
        .chunks(width)
        .enumerate()
        .map(|(j, cells)| (j, cells.to_vec()))
        .collect();
    Ok((Chart { spec, rows }, merged.shards))
}
