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

use hopf_derive::Algorithm;
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use nalgebra::DVector;

use crate::buckled::{buckled_branch, BuckledBranch};
use crate::derivation::derive_panel;
use crate::dynamics::PanelDynamics;
use crate::error::Result;
use crate::lco::{settle, MotionKind, DEFAULT_CHUNK_STEPS};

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
    /// The `q1` amplitude of the motion (half its range), or `|q|` of the rest state.
    pub amplitude: f64,
    /// What decided it.
    pub decided_by: DecidedBy,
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
                amplitude: 0.0,
                decided_by: DecidedBy::Criterion,
            });
        }
        let buckled = self.buckled_at(p1);
        if let Some((q, abscissa)) = &buckled {
            if *abscissa < 0.0 {
                return Ok(RegionCell {
                    region: Region::BuckledStatic,
                    amplitude: q.iter().map(|v| v * v).sum::<f64>().sqrt(),
                    decided_by: DecidedBy::Continuation,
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
        let Ok(motion) = settle(
            self.dynamics,
            p1,
            self.p2,
            self.r_t,
            x0,
            DEFAULT_CHUNK_STEPS,
        ) else {
            return Ok(RegionCell {
                region: Region::Undecided,
                amplitude: f64::NAN,
                decided_by: DecidedBy::Simulation,
            });
        };
        let region = match motion.kind {
            MotionKind::Static => Region::BuckledStatic,
            MotionKind::Periodic => Region::LimitCycle,
            MotionKind::NonPeriodic => Region::NonPeriodic,
        };
        Ok(RegionCell {
            region,
            amplitude: if region == Region::BuckledStatic {
                motion.mean_q1.abs()
            } else {
                motion.amplitude
            },
            decided_by: DecidedBy::Simulation,
        })
    }
}

/// The model of `modes` modes with its dynamics and criterion.
pub fn chart_parts(modes: usize) -> Result<(PanelDynamics, FlatCriterion)> {
    Ok((PanelDynamics::of_modes(modes)?, FlatCriterion::new(modes)?))
}
