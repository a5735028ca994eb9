//! `hopf sweep`: the flutter speed of a configured panel while one numeric key varies, as
//! `sweep.csv` and `sweep.svg`; shards for job arrays (`--shard I/N`) and their merge.

use std::path::Path;

use hopf_jobs::{shard_files, Shard};
use hopf_panel::si_flutter::PanelSolver;
use hopf_panel::sweep::{
    merge, sweep_panel, sweep_values, table, SweepRecord, SweepRow, SweepTable, SHARD_PREFIX,
};
use hopf_panel::Method;
use hopf_report::sweep::{merge_summary, summary, svg};

use crate::cli::SweepArgs;
use crate::convert::analysis;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::panel_config::LoadedConfig;
use crate::progress::progress_bar;
use crate::shard::{job_failure, parse_shard};

/// The whole sweep's files.
const FILES: [&str; 2] = ["sweep.csv", "sweep.svg"];

/// The options that set each field of a shard's record, for messages.
const RECORD_OPTIONS: [(&str, &str); 7] = [
    ("hopf", "hopf version"),
    ("config", "configuration file"),
    ("param", "--param"),
    ("from", "--from"),
    ("to", "--to"),
    ("steps", "--steps"),
    ("matched", "--matched"),
];

/// Runs a sweep (or one shard of it), or merges the shards.
pub fn run(args: &SweepArgs) -> Outcome {
    if args.merge {
        return run_merge(&args.out);
    }
    let (Some(path), Some(key), Some(from), Some(to), Some(steps)) =
        (&args.config, &args.param, args.from, args.to, args.steps)
    else {
        return Err(Failure::input(
            "give --config, --param, --from, --to and --steps (or --merge)",
        ));
    };
    for (name, v) in [("--from", from), ("--to", to)] {
        if !v.is_finite() {
            return Err(Failure::input(format!(
                "{name} = {v} is not allowed: it must be a finite number"
            )));
        }
    }
    if args.matched && key == "flow.mach" {
        return Err(Failure::input(
            "--param flow.mach with --matched is not allowed: the matched analysis solves for the Mach number, so flow.mach is not used",
        ));
    }
    let shard = parse_shard(args.shard.as_deref())?;
    let loaded = LoadedConfig::load(path)?;
    let config = loaded.table.config().map_err(|e| loaded.failure(e))?;
    let modes = config
        .model
        .checked_modes()
        .map_err(|e| loaded.failure(e))?;
    let values = sweep_values(from, to, steps as usize);
    let solver = PanelSolver::new(Method::Hurwitz, modes).map_err(|e| loaded.failure(e))?;
    let bar = progress_bar(values.len().div_ceil(shard.count) as u64);
    let rows = sweep_panel(
        &loaded.table,
        key,
        &values,
        shard,
        analysis(args.matched),
        &solver,
        &|| bar.inc(1),
    )
    .map_err(|e| loaded.failure(e))?;
    bar.finish_and_clear();
    let csv = table(key, &rows, shard.index == 1);
    if shard == Shard::WHOLE {
        if let Some(why) = SweepRow::no_flutter_anywhere(&rows) {
            return Err(Failure::NoResult(format!(
                "{}: no step of the sweep has a flutter point; at step 1: {why}",
                loaded.path.display()
            )));
        }
        let svg = svg(&SweepTable::of(key, &rows))?;
        write_all(&args.out, &[(FILES[0], csv), (FILES[1], svg)]).map_err(Failure::Input)?;
        Ok(summary(&args.out, &rows, &FILES))
    } else {
        let record = SweepRecord {
            hopf: env!("CARGO_PKG_VERSION").to_string(),
            config: loaded.digest(),
            param: key.clone(),
            from,
            to,
            steps,
            matched: args.matched,
            shard: shard.to_string(),
        };
        let [(name, csv), (side, json)] = shard_files(SHARD_PREFIX, shard, csv, &record);
        write_all(&args.out, &[(name.as_str(), csv), (side.as_str(), json)])
            .map_err(Failure::Input)?;
        Ok(summary(&args.out, &rows, &[name.as_str(), side.as_str()]))
    }
}

/// `--merge`: the shards of `dir` into one `sweep.csv` and its `sweep.svg`.
fn run_merge(dir: &Path) -> Outcome {
    let (_, table, shards) = merge(dir).map_err(|e| match e {
        hopf_panel::Error::Jobs(e) => job_failure(&e, "sweep", &RECORD_OPTIONS),
        other => Failure::input(other),
    })?;
    let svg = svg(&table)?;
    write_all(dir, &[(FILES[0], table.to_csv()), (FILES[1], svg)]).map_err(Failure::Input)?;
    Ok(merge_summary(shards, &table, dir))
}
