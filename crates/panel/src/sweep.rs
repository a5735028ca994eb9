//! Sweeps of a physical panel over one numeric configuration key: every step's configuration is
//! checked first (bad input stops the whole sweep before any work), then the flutter points are
//! solved in parallel (rayon). Steps can be shared out between shards (`I/N`: every N-th step).

use rayon::prelude::*;

use crate::config::{numeric_key_unit, Analysis, ConfigTable, ResolvedPanel};
use crate::error::{Error, Result};
use crate::si_flutter::{PanelFlutter, PanelSolver};

/// What one step of a sweep found.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepStatus {
    /// A flutter point: the flat panel is stable below U_cr (or, with a divergence, inside its
    /// stable window).
    Flutter(PanelFlutter),
    /// The criterion does not apply or finds no Hopf point here; the reason.
    NoHopf(String),
}

impl SweepStatus {
    /// `flutter`, `window` (buckled below U_div) or `no-hopf`, as in the CSV.
    pub fn name(&self) -> &'static str {
        match self {
            SweepStatus::Flutter(f) if f.divergence.is_some() => "window",
            SweepStatus::Flutter(_) => "flutter",
            SweepStatus::NoHopf(_) => "no-hopf",
        }
    }
}

/// One step: its index (0-based, over the whole sweep), the parameter's value, the result.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// Step index, 0-based.
    pub step: usize,
    /// The swept parameter's value.
    pub value: f64,
    /// What was found.
    pub status: SweepStatus,
}

pub use hopf_jobs::Shard;

/// `steps` values from `from` to `to`, both included (one step: `from`), each rounded to 13
/// significant digits so that the decimal steps a user asks for (0.02, 0.04, ..) are the values
/// used and printed, not their neighbours in binary.
pub fn sweep_values(from: f64, to: f64, steps: usize) -> Vec<f64> {
    if steps <= 1 {
        return vec![from];
    }
    let decimal = |x: f64| format!("{x:.12e}").parse().unwrap_or(x);
    (0..steps)
        .map(|k| decimal(from + (to - from) * k as f64 / (steps - 1) as f64))
        .collect()
}

/// A step ready to solve: its panel, or why the criterion does not apply.
type Prepared = (usize, f64, std::result::Result<ResolvedPanel, String>);

/// Checks every step of `shard` with `key` set to its value. Bad input at any step is an error
/// naming the step; a step where the criterion does not apply becomes a `no-hopf` row.
fn prepare(
    table: &ConfigTable,
    key: &str,
    values: &[f64],
    shard: Shard,
    analysis: Analysis,
) -> Result<Vec<Prepared>> {
    values
        .iter()
        .enumerate()
        .filter(|(step, _)| shard.takes(*step))
        .map(|(step, &value)| {
            let at_step = |e: Error| Error::Config {
                line: None,
                message: format!("at step {} of the sweep ({key} = {value}): {e}", step + 1),
            };
            let config = table.with_value(key, value).map_err(at_step)?;
            match config.resolve(analysis) {
                Ok(panel) => Ok((step, value, Ok(panel))),
                Err(Error::CriterionDoesNotApply(why)) => Ok((step, value, Err(why))),
                Err(e) => Err(at_step(e)),
            }
        })
        .collect()
}

/// The sweep of `key` over `values` (the steps of `shard`), every step checked before any is
/// solved; `solver` must be for the configuration's number of modes (cloned per worker), and
/// `progress` is called once per solved step.
pub fn sweep_panel(
    table: &ConfigTable,
    key: &str,
    values: &[f64],
    shard: Shard,
    analysis: Analysis,
    solver: &PanelSolver,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepRow>> {
    numeric_key_unit(key)?;
    let steps = prepare(table, key, values, shard, analysis)?;
    Ok(steps
        .into_par_iter()
        .map_init(
            || solver.clone(),
            |solver, (step, value, panel)| {
                let status = match panel {
                    Ok(panel) => match solver.solve(&panel, analysis) {
                        Ok(f) => SweepStatus::Flutter(f),
                        Err(e) => SweepStatus::NoHopf(e.to_string()),
                    },
                    Err(why) => SweepStatus::NoHopf(why),
                };
                progress();
                SweepRow {
                    step,
                    value,
                    status,
                }
            },
        )
        .collect())
}
