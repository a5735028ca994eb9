//! Sweeps of a physical panel over one numeric configuration key: every step's configuration is
//! checked first (bad input stops the whole sweep before any work), then the flutter points are
//! solved in parallel (rayon). Steps can be shared out between shards (`I/N`: every N-th step).

use std::path::Path;

use hopf_jobs::{Provenance, Shard};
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

impl SweepRow {
    /// The reason of the first step when no step of `rows` has a flutter point.
    pub fn no_flutter_anywhere(rows: &[SweepRow]) -> Option<&str> {
        let mut reasons = rows.iter().map(|r| match &r.status {
            SweepStatus::NoHopf(why) => Some(why.as_str()),
            SweepStatus::Flutter(_) => None,
        });
        let first = reasons.next()??;
        reasons.all(|r| r.is_some()).then_some(first)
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

/// The shard files' prefix: `sweep.shard-I-of-N.csv`.
pub const SHARD_PREFIX: &str = "sweep";

/// The columns of `sweep.csv` after the step and the swept key; `note` (last) says why a step
/// is `no-hopf`.
pub const COLUMNS: [&str; 10] = [
    "U_cr",
    "q_cr",
    "p1_cr",
    "p2_cr",
    "R_T",
    "omega",
    "frequency_hz",
    "U_div",
    "status",
    "note",
];

/// The header of a sweep of `key`: `step`, the key, then [`COLUMNS`].
pub fn header(key: &str) -> Vec<String> {
    ["step", key]
        .into_iter()
        .chain(COLUMNS)
        .map(str::to_string)
        .collect()
}

/// A row's CSV fields: the 1-based step, the value, the flutter point's numbers (empty for
/// `no-hopf`), the status and the note.
pub fn row_fields(row: &SweepRow) -> Vec<String> {
    let mut fields = vec![(row.step + 1).to_string(), row.value.to_string()];
    match &row.status {
        SweepStatus::Flutter(f) => {
            let u_div = f.divergence.map_or(String::new(), |d| d.speed.to_string());
            fields.extend(
                [
                    f.speed,
                    f.dynamic_pressure,
                    f.p1_cr,
                    f.p2_cr,
                    f.r_t,
                    f.omega,
                    f.frequency_hz,
                ]
                .map(|x| x.to_string()),
            );
            fields.push(u_div);
        }
        SweepStatus::NoHopf(_) => fields.extend(std::iter::repeat_n(String::new(), 8)),
    }
    fields.push(row.status.name().to_string());
    fields.push(match &row.status {
        SweepStatus::NoHopf(why) => why.clone(),
        SweepStatus::Flutter(_) => String::new(),
    });
    fields
}

/// The CSV table of a sweep's rows (`sweep.csv`, or a shard's table with the header only in
/// shard 1).
pub fn table(key: &str, rows: &[SweepRow], with_header: bool) -> String {
    let head = header(key);
    hopf_jobs::csv::write_rows(
        with_header.then_some(&head[..]),
        rows.iter().map(row_fields),
    )
}

/// What the sweep's plot needs of one row of its table.
#[derive(Clone, Debug, PartialEq)]
pub struct PlottedStep {
    /// The 1-based step.
    pub step: usize,
    /// The swept value.
    pub value: f64,
    /// The flutter speed, where there is one.
    pub u_cr: Option<f64>,
    /// The divergence speed, where the flat panel is buckled below it.
    pub u_div: Option<f64>,
}

/// A sweep's table read back: the swept key, and each row's plotted numbers and fields.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepTable {
    /// The swept configuration key.
    pub key: String,
    /// The rows in step order: what is plotted, and the fields as written.
    pub rows: Vec<(PlottedStep, Vec<String>)>,
}

impl SweepTable {
    /// The table of rows just computed.
    pub fn of(key: &str, rows: &[SweepRow]) -> SweepTable {
        let fields: Vec<Vec<String>> = rows.iter().map(row_fields).collect();
        SweepTable {
            key: key.to_string(),
            rows: fields
                .into_iter()
                .map(|f| (plotted(&f).expect("a row as written reads back"), f))
                .collect(),
        }
    }

    /// The table's CSV text with its header.
    pub fn to_csv(&self) -> String {
        let head = header(&self.key);
        hopf_jobs::csv::write_rows(Some(&head[..]), self.rows.iter().map(|(_, f)| f))
    }
}

/// The plotted numbers of a row's fields, or why the row is not a sweep row.
fn plotted(fields: &[String]) -> std::result::Result<PlottedStep, String> {
    let number = |s: &str| -> std::result::Result<Option<f64>, String> {
        if s.is_empty() {
            Ok(None)
        } else {
            s.parse()
                .map(Some)
                .map_err(|_| format!("{s:?} is not a number"))
        }
    };
    let status = &fields[fields.len() - 2];
    if !["flutter", "window", "no-hopf"].contains(&status.as_str()) {
        return Err(format!("{status:?} is not a status of a sweep row"));
    }
    Ok(PlottedStep {
        step: fields[0]
            .parse()
            .map_err(|_| "the step is not a whole number".to_string())?,
        value: number(&fields[1])?.ok_or("the value is empty")?,
        u_cr: number(&fields[2])?,
        u_div: number(&fields[9])?,
    })
}

/// What produced a sweep's shard (`sweep.shard-I-of-N.json`, beside its CSV so that `cat` of
/// the CSVs stays a clean table): shards merge only when every field but `shard` agrees.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct SweepRecord {
    /// The version of hopf that wrote it.
    pub hopf: String,
    /// The digest of the configuration file's text.
    pub config: String,
    /// The swept key.
    pub param: String,
    /// The first value.
    pub from: f64,
    /// The last value.
    pub to: f64,
    /// The number of steps.
    pub steps: u32,
    /// Whether the analysis is matched (solves for the Mach number).
    pub matched: bool,
    /// `I/N`.
    pub shard: String,
}

impl Provenance for SweepRecord {
    const WRITER: &'static str = "hopf sweep";

    fn items(&self) -> usize {
        self.steps as usize
    }
}

/// The shards of a sweep in `dir`, merged into the whole table, each row checked to be the
/// step the job puts where it stands.
pub fn merge(dir: &Path) -> Result<(SweepRecord, SweepTable, usize)> {
    let layout = hopf_jobs::Table {
        prefix: SHARD_PREFIX,
        header: &|r: &SweepRecord| header(&r.param),
        width: COLUMNS.len() + 2,
    };
    let merged = hopf_jobs::merge(dir, &layout, |row, slot, _| {
        let step = plotted(&row.fields)?;
        if step.step != slot + 1 {
            return Err(format!(
                "step {} stands where the sweep has step {}",
                step.step,
                slot + 1
            ));
        }
        Ok((step, row.fields.clone()))
    })?;
    let table = SweepTable {
        key: merged.provenance.param.clone(),
        rows: merged.rows,
    };
    Ok((merged.provenance, table, merged.shards))
}
