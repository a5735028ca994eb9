//! `hopf sweep`: the flutter speed of a configured panel while one numeric key varies, as
//! `sweep.csv` and `sweep.svg`; shards for job arrays (`--shard I/N`) and their merge.

use std::path::Path;

use hopf_panel::config::numeric_key_unit;
use hopf_panel::si_flutter::PanelSolver;
use hopf_panel::sweep::{sweep_panel, sweep_values, Shard, SweepRow, SweepStatus};

use crate::shard::{
    first_difference, parse_shard, read_shard_text, read_shards, shard_file, sidecar_file,
};

/// The shard files' prefix: `sweep.shard-I-of-N.csv`.
const PREFIX: &str = "sweep";
use hopf_panel::Method;

use crate::cli::SweepArgs;
use crate::convert::analysis;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::panel_config::LoadedConfig;
use crate::plot::{line_plot_svg, Plot, Series, Shade};
use crate::progress::progress_bar;

/// The CSV columns after the step and the parameter; `note` (last, quoted) says why a step is
/// `no-hopf`.
const COLUMNS: [&str; 10] = [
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

/// Runs a sweep (or one shard of it), or merges the shards.
pub fn run(args: &SweepArgs) -> Outcome {
    if args.merge {
        return merge(&args.out);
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
    let csv = rows_csv(key, &rows, shard.index == 1);
    if shard == Shard::WHOLE {
        if let Some(why) = no_flutter_anywhere(&rows) {
            return Err(Failure::NoResult(format!(
                "{}: no step of the sweep has a flutter point; at step 1: {why}",
                loaded.path.display()
            )));
        }
        let svg = plot(&parse_csv(&csv, "sweep.csv")?)?;
        write_all(&args.out, &[("sweep.csv", csv), ("sweep.svg", svg)]).map_err(Failure::Input)?;
        Ok(summary(&args.out, &rows, &["sweep.csv", "sweep.svg"]))
    } else {
        let name = shard_file(PREFIX, shard);
        let provenance = Provenance {
            hopf: env!("CARGO_PKG_VERSION").to_string(),
            config: loaded.digest(),
            param: key.clone(),
            from,
            to,
            steps,
            matched: args.matched,
            shard: format!("{}/{}", shard.index, shard.count),
        };
        let sidecar =
            serde_json::to_string_pretty(&provenance).expect("plain values serialise") + "\n";
        let side = sidecar_file(PREFIX, shard);
        write_all(&args.out, &[(name.as_str(), csv), (side.as_str(), sidecar)])
            .map_err(Failure::Input)?;
        Ok(summary(&args.out, &rows, &[name.as_str(), side.as_str()]))
    }
}

/// What produced a shard, in `sweep.shard-I-of-N.json` beside its CSV (so `cat` of the CSVs
/// stays a clean table): a merge takes only shards of one command.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
#[serde(deny_unknown_fields)]
struct Provenance {
    hopf: String,
    config: String,
    param: String,
    from: f64,
    to: f64,
    steps: u32,
    matched: bool,
    shard: String,
}

impl Provenance {
    /// The first field in which two shards' provenance differs, ignoring the shard itself.
    fn difference(&self, other: &Provenance) -> Option<&'static str> {
        first_difference([
            ("hopf version", self.hopf == other.hopf),
            ("configuration file", self.config == other.config),
            ("--param", self.param == other.param),
            ("--from", self.from == other.from),
            ("--to", self.to == other.to),
            ("--steps", self.steps == other.steps),
            ("--matched", self.matched == other.matched),
        ])
    }
}

/// The first step's reason when no step has a flutter point.
fn no_flutter_anywhere(rows: &[SweepRow]) -> Option<&str> {
    let mut reasons = rows.iter().map(|r| match &r.status {
        SweepStatus::NoHopf(why) => Some(why.as_str()),
        SweepStatus::Flutter(_) => None,
    });
    let first = reasons.next()??;
    reasons.all(|r| r.is_some()).then_some(first)
}

fn rows_csv(key: &str, rows: &[SweepRow], header: bool) -> String {
    let mut csv = String::new();
    if header {
        csv += &format!("step,{key},{}\n", COLUMNS.join(","));
    }
    for row in rows {
        let fields = match &row.status {
            SweepStatus::Flutter(f) => {
                let u_div = f.divergence.map_or(String::new(), |d| d.speed.to_string());
                format!(
                    "{},{},{},{},{},{},{},{u_div}",
                    f.speed, f.dynamic_pressure, f.p1_cr, f.p2_cr, f.r_t, f.omega, f.frequency_hz
                )
            }
            SweepStatus::NoHopf(_) => ",,,,,,,".to_string(),
        };
        let note = match &row.status {
            SweepStatus::NoHopf(why) => format!("\"{}\"", why.replace('"', "'")),
            SweepStatus::Flutter(_) => String::new(),
        };
        csv += &format!(
            "{},{},{fields},{},{note}\n",
            row.step + 1,
            row.value,
            row.status.name()
        );
    }
    csv
}

/// What the plot needs of one CSV row.
struct PlotRow {
    step: usize,
    value: f64,
    u_cr: Option<f64>,
    u_div: Option<f64>,
}

/// A parsed sweep CSV: the parameter's key, and each row with its line.
struct SweepCsv {
    header: String,
    key: String,
    rows: Vec<(PlotRow, String)>,
}

/// Reads a sweep CSV written by `rows_csv` (header first).
fn parse_csv(text: &str, name: &str) -> Result<SweepCsv, Failure> {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default();
    let columns: Vec<&str> = header.split(',').collect();
    if columns.len() != COLUMNS.len() + 2 || columns[0] != "step" || columns[2..] != COLUMNS {
        return Err(Failure::input(format!(
            "{name}: not a sweep CSV: the header must be step,<param>,{}",
            COLUMNS.join(",")
        )));
    }
    let mut csv = SweepCsv {
        header: header.to_string(),
        key: columns[1].to_string(),
        rows: Vec::new(),
    };
    for (k, line) in lines.enumerate() {
        let bad = || Failure::input(format!("{name}: line {}: not a sweep row", k + 2));
        // The note, last, may hold commas.
        let fields: Vec<&str> = line.splitn(columns.len(), ',').collect();
        if fields.len() != columns.len() {
            return Err(bad());
        }
        // The status is one of three words, and the note empty or one quoted field (so a row
        // glued to the next one is caught).
        let (status, note) = (fields[columns.len() - 2], fields[columns.len() - 1]);
        let quoted = note.len() >= 2
            && note.starts_with('"')
            && note.ends_with('"')
            && !note[1..note.len() - 1].contains('"');
        if !["flutter", "window", "no-hopf"].contains(&status) || !(note.is_empty() || quoted) {
            return Err(bad());
        }
        let number = |s: &str| -> Result<Option<f64>, Failure> {
            if s.is_empty() {
                Ok(None)
            } else {
                s.parse().map(Some).map_err(|_| bad())
            }
        };
        let row = PlotRow {
            step: fields[0].parse().map_err(|_| bad())?,
            value: number(fields[1])?.ok_or_else(bad)?,
            u_cr: number(fields[2])?,
            u_div: number(fields[9])?,
        };
        csv.rows.push((row, line.to_string()));
    }
    Ok(csv)
}

/// U_cr (and U_div where the panel is buckled) against the parameter, the buckled region shaded.
fn plot(csv: &SweepCsv) -> Result<String, Failure> {
    let unit = numeric_key_unit(&csv.key).unwrap_or("");
    let x_label = if unit.is_empty() {
        csv.key.clone()
    } else {
        format!("{} ({unit})", csv.key)
    };
    let rows: Vec<&PlotRow> = csv.rows.iter().map(|(r, _)| r).collect();
    let flutter: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.u_cr.map(|u| (r.value, u)))
        .collect();
    let divergence: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.u_div.map(|u| (r.value, u)))
        .collect();
    let mut series = vec![Series {
        name: "U_cr: flutter speed (unstable above)".into(),
        points: flutter,
    }];
    if !divergence.is_empty() {
        series.push(Series {
            name: "U_div: divergence speed (buckled below)".into(),
            points: divergence,
        });
    }
    let shades = buckled_regions(&rows);
    line_plot_svg(&Plot {
        title: &format!("Flutter speed against {}", csv.key),
        x_label: &x_label,
        y_label: "flow speed U (m/s)",
        integer_x: false,
        series: &series,
        marker: None,
        shades: &shades,
    })
    .map_err(Failure::NoResult)
}

/// One polygon under U_div per run of consecutive buckled steps.
fn buckled_regions(rows: &[&PlotRow]) -> Vec<Shade> {
    let mut shades: Vec<Shade> = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    let mut previous_step = None;
    let close = |run: &mut Vec<(f64, f64)>, shades: &mut Vec<Shade>| {
        if let (Some(first), Some(last)) = (run.first().copied(), run.last().copied()) {
            let mut polygon = vec![(first.0, 0.0)];
            polygon.append(run);
            polygon.push((last.0, 0.0));
            let label = if shades.is_empty() {
                "flat panel buckled (statically unstable)".to_string()
            } else {
                String::new()
            };
            shades.push(Shade { polygon, label });
        }
    };
    for r in rows {
        match r.u_div {
            Some(u) if previous_step.is_some_and(|s| s + 1 == r.step) || run.is_empty() => {
                run.push((r.value, u))
            }
            Some(u) => {
                close(&mut run, &mut shades);
                run.push((r.value, u));
            }
            None => close(&mut run, &mut shades),
        }
        previous_step = Some(r.step);
    }
    close(&mut run, &mut shades);
    shades
}

/// `--merge`: the shards of `dir` into one sorted `sweep.csv` and its `sweep.svg`.
fn merge(dir: &Path) -> Outcome {
    let (shards, records) = read_shards::<Provenance>(dir, PREFIX, "hopf sweep")?;
    let count = shards.len();
    let first = &records[0];
    let mut header = String::new();
    let mut rows = Vec::new();
    for ((shard, path), provenance) in shards.iter().zip(&records) {
        if let Some(what) = first.difference(provenance) {
            return Err(Failure::input(format!(
                "{}: shard {} of {count} came from another command than shard 1: its {what} differs; \
                 merge the shards of one sweep only",
                path.display(),
                shard.index
            )));
        }
        let text = read_shard_text(path, *shard)?;
        if shard.index == 1 {
            header = text.lines().next().unwrap_or_default().to_string();
        }
        let body = if shard.index == 1 {
            text
        } else {
            format!("{header}\n{text}")
        };
        let part = parse_csv(&body, &path.display().to_string())?;
        for (row, line) in part.rows {
            if row.step == 0 || row.step > first.steps as usize || !shard.takes(row.step - 1) {
                return Err(Failure::input(format!(
                    "{}: step {} does not belong in shard {} of {count} of a {}-step sweep",
                    path.display(),
                    row.step,
                    shard.index,
                    first.steps
                )));
            }
            rows.push((row, line));
        }
    }
    let mut csv = SweepCsv {
        key: first.param.clone(),
        header,
        rows,
    };
    csv.rows.sort_by_key(|(r, _)| r.step);
    if let Some(w) = csv.rows.windows(2).find(|w| w[0].0.step == w[1].0.step) {
        return Err(Failure::input(format!(
            "{}: step {} occurs twice in the shards",
            dir.display(),
            w[0].0.step
        )));
    }
    if csv.rows.len() != first.steps as usize {
        let missing = (1..=first.steps as usize)
            .find(|s| !csv.rows.iter().any(|(r, _)| r.step == *s))
            .unwrap_or(0);
        return Err(Failure::input(format!(
            "{}: the shards hold {} of the sweep's {} steps (step {missing} is missing); re-run the shard that takes it",
            dir.display(),
            csv.rows.len(),
            first.steps
        )));
    }
    let merged: String = std::iter::once(csv.header.as_str())
        .chain(csv.rows.iter().map(|(_, line)| line.as_str()))
        .map(|line| format!("{line}\n"))
        .collect();
    let svg = plot(&csv)?;
    write_all(dir, &[("sweep.csv", merged), ("sweep.svg", svg)]).map_err(Failure::Input)?;
    Ok(format!(
        "merged {count} shards ({} steps) into {}/sweep.csv and {}/sweep.svg\n",
        csv.rows.len(),
        dir.display(),
        dir.display()
    ))
}

fn summary(dir: &Path, rows: &[SweepRow], files: &[&str]) -> String {
    let count = |name: &str| rows.iter().filter(|r| r.status.name() == name).count();
    let written: Vec<String> = files
        .iter()
        .map(|f| format!("{}/{f}", dir.display()))
        .collect();
    format!(
        "{} steps: {} flutter, {} window (buckled below U_div), {} no-hopf; wrote {}\n",
        rows.len(),
        count("flutter"),
        count("window"),
        count("no-hopf"),
        written.join(" and ")
    )
}
