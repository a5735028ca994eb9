//! The reports of the heated panel's stability chart: `regions.svg` (cells shaded by region,
//! the flat panel's Hopf curve and divergence line on top) and the summaries of a run and of a
//! merge.

use std::path::Path;

use hopf_eval::format_number;
use hopf_model::CurveDiagram;
use hopf_panel::regions::{flat_curves, Chart, Region};
use plotters::style::{Color, RGBColor};

use crate::grid::{grid_svg, Grid};
use crate::palette;
use crate::plot::Swatch;
use crate::Result;

/// Each region's colour, in the legend's order.
const COLOURS: [(Region, RGBColor); 5] = [
    (Region::FlatStable, palette::STABLE),
    (Region::BuckledStatic, palette::BUCKLED_STATIC),
    (Region::LimitCycle, palette::OSCILLATING),
    (Region::NonPeriodic, palette::NON_PERIODIC),
    (Region::Undecided, palette::UNDECIDED),
];

fn region_colour(r: Region) -> RGBColor {
    COLOURS
        .iter()
        .find(|(k, _)| *k == r)
        .map_or(palette::TEXT, |(_, c)| *c)
}

/// The chart's cells by region and the `files` written in `dir`.
pub fn summary(chart: &Chart, dir: &Path, files: &[&str]) -> String {
    let mut parts: Vec<String> = Region::ALL
        .iter()
        .map(|r| format!("{}: {}", r.name(), chart.count(*r)))
        .collect();
    let multistable = chart.multistable();
    if multistable > 0 {
        parts.push(format!(
            "multistable (another attractor from the flat state): {multistable}"
        ));
    }
    let written: Vec<String> = files
        .iter()
        .map(|f| dir.join(f).display().to_string())
        .collect();
    format!("{}\nWrote {}\n", parts.join(", "), written.join(" and "))
}

/// The SVG: cells shaded by region, the flat panel's Hopf curve and divergence line on top,
/// and, given the (R_T, p1) `curves` of the same box (`hopf_model::hopf_curves_within` on the
/// panel), their Hopf segments with other roots unstable and their codimension-2 points.
pub fn svg(chart: &Chart, diagram: Option<&CurveDiagram>) -> Result<String> {
    let spec = &chart.spec;
    let mut rows: Vec<Option<&Vec<_>>> = vec![None; spec.r_t.count];
    for (j, row) in &chart.rows {
        rows[*j] = Some(row);
    }
    let curves = flat_curves(spec)?;
    let colour =
        |i: usize, j: usize| rows[j].map_or(palette::BACKGROUND, |r| region_colour(r[i].region));
    let mut legend: Vec<(String, Swatch)> = COLOURS
        .iter()
        .map(|(r, c)| (r.name().replace('-', " "), Swatch::Fill(c.to_rgba())))
        .collect();
    legend.push((
        "flat panel's Hopf curve p1_cr(R_T) (exact criterion)".into(),
        Swatch::Line(palette::HOPF_CURVE),
    ));
    legend.push((
        "divergence line det A = 0 below p1_cr (p1_div)".into(),
        Swatch::Line(palette::FOLD_CURVE),
    ));
    let mut lines = vec![
        (curves.hopf, palette::HOPF_CURVE),
        (curves.divergence, palette::FOLD_CURVE),
    ];
    let mut points = Vec::new();
    if let Some(d) = diagram {
        // The diagram's axes are (R_T, p1); the chart's are (p1, R_T).
        for s in d.hopf.iter().filter(|s| s.unstable_roots > 0) {
            lines.push((
                s.points.iter().map(|p| (p.y, p.x)).collect(),
                palette::SERIES[1],
            ));
        }
        points.extend(d.points.iter().map(|p| ((p.y, p.x), p.kind.name())));
        legend.push((
            "Hopf curves with other roots unstable (hopf curves)".into(),
            Swatch::Line(palette::SERIES[1]),
        ));
        legend.push((
            "BT, ZH, HH, GH: codimension-2 points (hopf curves)".into(),
            Swatch::Line(palette::TEXT),
        ));
    }
    let title = format!(
        "Heated panel, {} modes, p2 = {}: stability chart",
        spec.modes,
        format_number(spec.p2)
    );
    grid_svg(&Grid {
        title: &title,
        x_name: "p1 (dimensionless aerodynamic pressure)",
        y_name: "R_T (dimensionless thermal load)",
        x: &spec.p1,
        y: &spec.r_t,
        colour: &colour,
        lines,
        points,
        legend,
    })
}

/// What a merge of `shards` shards into `dir` (as `files`) did.
pub fn merge_summary(shards: usize, chart: &Chart, dir: &Path, files: &[&str; 2]) -> String {
    format!(
        "merged {shards} shards ({} x {} cells) into {} and {}\n",
        chart.spec.p1.count,
        chart.spec.r_t.count,
        dir.join(files[0]).display(),
        dir.join(files[1]).display()
    )
}
