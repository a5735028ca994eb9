//! The reports of a sweep of a configured panel: `sweep.svg` (U_cr and U_div against the swept
//! key, the buckled steps shaded) and the summaries of a run and of a merge.

use std::path::Path;

use hopf_panel::config::numeric_key_unit;
use hopf_panel::sweep::{PlottedStep, SweepRow, SweepTable};

use crate::plot::{line_plot_svg, Plot, Series, Shade};
use crate::Result;

/// U_cr (and U_div where the panel is buckled) against the parameter, the buckled region shaded.
pub fn svg(csv: &SweepTable) -> Result<String> {
    let unit = numeric_key_unit(&csv.key).unwrap_or("");
    let x_label = if unit.is_empty() {
        csv.key.clone()
    } else {
        format!("{} ({unit})", csv.key)
    };
    let rows: Vec<&PlottedStep> = csv.rows.iter().map(|(r, _)| r).collect();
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
}

/// One polygon under U_div per run of consecutive buckled steps.
fn buckled_regions(rows: &[&PlottedStep]) -> Vec<Shade> {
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

/// What a run did: its steps by status and the `files` it wrote in `dir`.
pub fn summary(dir: &Path, rows: &[SweepRow], files: &[&str]) -> String {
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

/// What a merge of `shards` shards into `dir` did.
pub fn merge_summary(shards: usize, table: &SweepTable, dir: &Path) -> String {
    format!(
        "merged {shards} shards ({} steps) into {}/sweep.csv and {}/sweep.svg\n",
        table.rows.len(),
        dir.display(),
        dir.display()
    )
}
