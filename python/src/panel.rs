//! `hopf.panel`: what `hopf derive`, `hopf flutter`, `hopf lco` and `hopf regions` do, each the
//! library call of the command and the command's renderer (CSV and JSON text, which the Python
//! side reads into arrays).

use std::path::PathBuf;

use hopf_derive::HurwitzAnalysis;
use hopf_eval::MapAxis;
use hopf_jobs::{shard_files, Shard};
use hopf_panel::config::{Analysis, ConfigTable};
use hopf_panel::grid::{flutter_grid, grid_l1};
use hopf_panel::lco::lco_run;
use hopf_panel::point::analyse_point;
use hopf_panel::regions::{chart, merge, table, ChartAxis, ChartRecord, ChartSpec, SHARD_PREFIX};
use hopf_panel::si_flutter::PanelSolver;
use hopf_panel::{analyse_panel, check_point_values, Method};
use hopf_report::hurwitz::panel_report;
use hopf_report::SymbolicFormat;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::boundary::{guarded, input_error, no_result, of_kind};
use crate::hurwitz::{algorithm, analysis_dict};
use crate::long_call::run_long;
use crate::rendering::Report;

/// A panel error by its kind.
fn failure(e: hopf_panel::Error) -> PyErr {
    of_kind(e.kind(), &e)
}

/// The method named `name`, as the CLI's `--method`.
fn method(name: &str) -> PyResult<Method> {
    Ok(match name {
        "closed-form" => Method::ClosedForm,
        "hurwitz" => Method::Hurwitz,
        "eigen" => Method::Eigen,
        "eigen-brent" => Method::EigenBrent,
        "bialternate" => Method::Bialternate,
        other => {
            return Err(input_error(format!(
                "method = {other:?} is not allowed: use \"hurwitz\", \"closed-form\", \"eigen\", \"eigen-brent\" or \"bialternate\""
            )))
        }
    })
}

/// `hopf derive --modes N`: the panel's exact analysis.
#[pyfunction]
pub fn panel_derive<'py>(
    py: Python<'py>,
    modes: usize,
    algorithm_name: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let algorithm = algorithm(algorithm_name)?;
    let derived = run_long(py, 0, None, move |_| {
        guarded(|| analyse_panel(modes, algorithm).map_err(failure))
    })?;
    let report = PanelReport {
        analysis: derived.analysis,
        modes,
    };
    analysis_dict(py, report)
}

/// The panel's analysis and its number of modes, for `hopf derive`'s report.
struct PanelReport {
    analysis: HurwitzAnalysis,
    modes: usize,
}

impl Report for PanelReport {
    fn hurwitz(&self) -> &HurwitzAnalysis {
        &self.analysis
    }

    fn variables(&self) -> Vec<String> {
        self.analysis.coefficients[0].vars().names().to_vec()
    }

    fn text(&self) -> String {
        panel_report(&self.analysis, self.modes, SymbolicFormat::Text)
    }
}

/// `hopf flutter --p2 .. --rt ..`: one point's JSON report (`point` true, one value each), or
/// the grid of every `(p2, R_T)` pair as the CLI's CSV, with each point's `l1`
/// (`hopf_panel::grid::grid_l1`).
#[pyfunction]
#[pyo3(signature = (modes, p2, r_t, method_name, point, progress=None))]
pub fn panel_flutter(
    py: Python<'_>,
    modes: usize,
    p2: Vec<f64>,
    r_t: Vec<f64>,
    method_name: &str,
    point: bool,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<(String, Vec<Option<f64>>)> {
    let m = method(method_name)?;
    if point {
        let ([p2], [r_t]) = (&p2[..], &r_t[..]) else {
            return Err(input_error("a point takes one value of p2 and one of R_T"));
        };
        let (p2, r_t) = (*p2, *r_t);
        return run_long(py, 0, None, move |_| {
            guarded(|| {
                let point = analyse_point(m, modes, p2, r_t).map_err(failure)?;
                let json = hopf_report::flutter::point_json(modes as u32, m, p2, r_t, &point);
                Ok((json, Vec::new()))
            })
        });
    }
    check_point_values(Some(modes), &p2, &r_t).map_err(failure)?;
    let total = (p2.len() * r_t.len()) as u64;
    run_long(py, total, progress.as_ref(), move |hook| {
        guarded(|| {
            let grid = flutter_grid(m, modes, &p2, &r_t, &|| hook.step()).map_err(failure)?;
            let l1 = grid_l1(modes, &grid).map_err(failure)?;
            Ok((hopf_report::flutter::grid_csv(&grid), l1))
        })
    })
}

/// `hopf lco`: the limit cycles over `p1s`, as the JSON report and the CSV table.
#[pyfunction]
#[pyo3(signature = (modes, p2, r_t, p1s, max_steps, progress=None))]
pub fn panel_lco(
    py: Python<'_>,
    modes: usize,
    p2: f64,
    r_t: f64,
    p1s: Vec<f64>,
    max_steps: u32,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<(String, String)> {
    check_point_values(None, &[p2], &[r_t]).map_err(failure)?;
    let total = p1s.len() as u64;
    run_long(py, total, progress.as_ref(), move |hook| {
        guarded(|| {
            let run = lco_run(modes, p2, r_t, &p1s, max_steps, &|| hook.step()).map_err(failure)?;
            if run.undecided() == run.rows.len() && !run.rows.is_empty() {
                return Err(no_result(
                    "no p1 value was decided: the integration failed at every one; max_steps raises the budget per chunk",
                ));
            }
            Ok((
                hopf_report::lco::json(&run, modes, p2, r_t),
                hopf_report::lco::csv(&run.rows),
            ))
        })
    })
}

/// An axis `(lo, hi, count)`.
fn axis((lo, hi, count): (f64, f64, usize)) -> MapAxis {
    MapAxis {
        parameter: 0,
        lo,
        hi,
        count,
    }
}

/// `hopf regions`: the stability chart over `p1` x `R_T` (a shard of it with `shard != (1, 1)`)
/// as the CLI's files (`[("regions.csv", ..)]`, or a shard's table and record) and the rows
/// computed as a table with its header.
#[pyfunction]
#[pyo3(signature = (modes, p2, p1, r_t, shard, progress=None))]
pub fn panel_regions(
    py: Python<'_>,
    modes: usize,
    p2: f64,
    p1: (f64, f64, usize),
    r_t: (f64, f64, usize),
    shard: (usize, usize),
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<(Vec<(String, String)>, String)> {
    let shard: Shard = format!("{}/{}", shard.0, shard.1)
        .parse()
        .map_err(|e| input_error(format!("shard {e}")))?;
    let (x, y) = (axis(p1), axis(r_t));
    let r_t_values: Vec<f64> = (0..y.count).map(|j| y.value(j)).collect();
    check_point_values(None, &[p2], &r_t_values).map_err(failure)?;
    let spec = ChartSpec::new(modes, p2, x, y).map_err(|e| match e {
        hopf_panel::Error::ChartAxis { axis, why } => {
            let (name, (lo, hi, n)) = match axis {
                ChartAxis::P1 => ("p1", p1),
                ChartAxis::RT => ("rt", r_t),
            };
            input_error(format!("{name} = ({lo}, {hi}, {n}): {why}"))
        }
        other => failure(other),
    })?;
    let total = shard.share(spec.r_t.count) as u64;
    run_long(py, total, progress.as_ref(), move |hook| {
        guarded(|| {
            let result = chart(&spec, shard, &|| hook.step()).map_err(|e| no_result(&e))?;
            let whole = table(&result, true);
            if shard == Shard::WHOLE {
                return Ok((vec![("regions.csv".to_string(), whole.clone())], whole));
            }
            let csv = table(&result, shard.index == 1);
            let record = ChartRecord::of(&spec, shard);
            Ok((
                shard_files(SHARD_PREFIX, shard, csv, &record).to_vec(),
                whole,
            ))
        })
    })
}

/// `hopf regions --merge --out DIR`: the shards in `dir` merged; the chart's CSV and the number
/// of shards.
#[pyfunction]
pub fn panel_regions_merge(py: Python<'_>, dir: PathBuf) -> PyResult<(String, usize)> {
    run_long(py, 0, None, move |_| {
        guarded(|| {
            let (chart, shards) = merge(&dir).map_err(failure)?;
            Ok((table(&chart, true), shards))
        })
    })
}

/// `hopf flutter --config FILE [--matched]`: the flutter speed of the physical panel in the
/// configuration `text` (named `name` in messages) as the JSON report.
#[pyfunction]
pub fn panel_config_flutter(
    py: Python<'_>,
    text: String,
    name: String,
    method_name: &str,
    matched: bool,
) -> PyResult<String> {
    let m = method(method_name)?;
    let analysis = if matched {
        Analysis::Matched
    } else {
        Analysis::Unmatched
    };
    run_long(py, 0, None, move |_| {
        guarded(|| {
            let fail = |e: hopf_panel::Error| of_kind(e.kind(), format!("{name}: {e}"));
            let table = ConfigTable::parse(&text).map_err(fail)?;
            let config = table.config().map_err(fail)?;
            let panel = config.resolve(analysis).map_err(fail)?;
            let mut solver = PanelSolver::new(m, panel.modes).map_err(fail)?;
            let f = solver.solve(&panel, analysis).map_err(fail)?;
            Ok(hopf_report::flutter::panel_json(&f, &panel, m))
        })
    })
}
