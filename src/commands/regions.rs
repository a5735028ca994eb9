//! `hopf regions`: the heated panel's stability chart in the (p1, R_T) plane, a shard of it, or
//! the merge of its shards: `regions.csv` and `regions.svg`.

use std::path::Path;

use hopf_eval::MapAxis;
use hopf_jobs::{shard_files, Shard};
use hopf_panel::regions::{chart, merge, table, ChartAxis, ChartRecord, ChartSpec, SHARD_PREFIX};
use hopf_report::regions::{merge_summary, summary, svg};

use crate::cli::RegionsArgs;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::validate_values;
use crate::panel_curves::panel_diagram;
use crate::progress::progress_bar;
use crate::range::parse_values;
use crate::shard::{job_failure, parse_shard};

/// The whole chart's files.
const FILES: [&str; 2] = ["regions.csv", "regions.svg"];

/// A range `start:stop:count` as an axis.
fn axis(option: &str, text: &str) -> Result<MapAxis, Failure> {
    let values = parse_values(option, text).map_err(Failure::Input)?;
    Ok(MapAxis {
        parameter: 0,
        lo: values[0],
        hi: values[values.len() - 1],
        count: values.len(),
    })
}

/// `hopf curves`' diagram of the chart's box (R_T, p1) at its p2.
fn curves_of(modes: usize, spec: &ChartSpec) -> Result<hopf_model::CurveDiagram, Failure> {
    let (x, y) = (
        format!("R_T={}:{}", spec.r_t.lo, spec.r_t.hi),
        format!("p1={}:{}", spec.p1.lo, spec.p1.hi),
    );
    let assignments = [format!("p2={}", spec.p2)];
    let request = hopf_model::CurveRequest {
        x: &x,
        y: &y,
        assignments: &assignments,
        max_terms: 1e7,
        axis_place: "the chart's box",
        assignment_place: "the chart's p2",
    };
    panel_diagram(modes, &request, |e, name| {
        Failure::from_error(&format!("--curves ({name})"), &e)
    })
}

/// Runs the chart, a shard of it, or the merge.
pub fn run(args: &RegionsArgs) -> Outcome {
    if args.merge {
        return run_merge(&args.out);
    }
    let (p2_text, p1_text, rt_text) = (
        args.p2.as_deref().expect("clap requires --p2"),
        args.p1.as_deref().expect("clap requires --p1"),
        args.rt.as_deref().expect("clap requires --rt"),
    );
    let p2 = match parse_values("--p2", p2_text).map_err(Failure::Input)?[..] {
        [v] => v,
        _ => {
            return Err(Failure::input(format!(
                "--p2 {p2_text}: the chart takes one value of p2"
            )))
        }
    };
    let (x, y) = (axis("--p1", p1_text)?, axis("--rt", rt_text)?);
    let r_t_values: Vec<f64> = (0..y.count).map(|j| y.value(j)).collect();
    validate_values((p2_text, &[p2]), (rt_text, &r_t_values))?;
    let spec = ChartSpec::new(args.modes as usize, p2, x, y).map_err(|e| match e {
        hopf_panel::Error::ChartAxis { axis, why } => {
            let (option, text) = match axis {
                ChartAxis::P1 => ("--p1", p1_text),
                ChartAxis::RT => ("--rt", rt_text),
            };
            Failure::input(format!("{option} {text}: {why}"))
        }
        other => Failure::input(format!("--p1 and --rt give {other}")),
    })?;
    let shard = parse_shard(args.shard.as_deref())?;
    let bar = progress_bar(shard.share(spec.r_t.count) as u64);
    let result = chart(&spec, shard, &|| bar.inc(1));
    bar.finish_and_clear();
    let result = result.map_err(|e| Failure::NoResult(e.to_string()))?;
    let csv = table(&result, shard.index == 1);
    if shard == Shard::WHOLE {
        let diagram = if args.curves {
            Some(curves_of(args.modes as usize, &spec)?)
        } else {
            None
        };
        let svg = svg(&result, diagram.as_ref())?;
        write_all(&args.out, &[(FILES[0], csv), (FILES[1], svg)]).map_err(Failure::input)?;
        return Ok(summary(&result, &args.out, &FILES));
    }
    let record = ChartRecord::of(&spec, shard);
    let [(name, csv), (side, json)] = shard_files(SHARD_PREFIX, shard, csv, &record);
    write_all(&args.out, &[(name.as_str(), csv), (side.as_str(), json)]).map_err(Failure::input)?;
    Ok(summary(&result, &args.out, &[&name, &side]))
}

/// `--merge`: the shards in `dir` into `regions.csv` and `regions.svg`.
fn run_merge(dir: &Path) -> Outcome {
    let (chart, shards) = merge(dir).map_err(|e| match e {
        hopf_panel::Error::Jobs(e) => job_failure(&e, "chart", &[]),
        other => Failure::input(other),
    })?;
    let csv = table(&chart, true);
    let svg = svg(&chart, None)?;
    write_all(dir, &[(FILES[0], csv), (FILES[1], svg)]).map_err(Failure::input)?;
    Ok(merge_summary(shards, &chart, dir, &FILES))
}
