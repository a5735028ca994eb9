//! `hopf regions`: the heated panel's stability chart in the (p1, R_T) plane, with shards and
//! their merge.

use std::path::Path;

use hopf_eval::format_number;
use hopf_eval::model::MapAxis;
use hopf_jobs::Shard;
use hopf_panel::regions::{chart_parts, Region, RegionCell, RegionRow};
use hopf_panel::{FlutterSolver, Method};
use plotters::style::{Color, RGBColor};
use rayon::prelude::*;

use crate::cli::RegionsArgs;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::validate_values;
use crate::map_plot::{grid_svg, Grid};
use crate::plot::Swatch;
use crate::progress::progress_bar;
use crate::range::parse_values;
use crate::shard::{parse_shard, read_shard_text, read_shards, shard_file, sidecar_file};

/// The shard files' prefix.
const PREFIX: &str = "regions";
/// The most cells a chart takes (each may need a simulation).
const MAX_CELLS: usize = 1_000_000;

/// What produced a chart (and, in a shard's record, which shard).
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug, Clone)]
#[serde(deny_unknown_fields)]
struct Provenance {
    hopf: String,
    modes: u32,
    p2: f64,
    p1: String,
    rt: String,
    shard: String,
}

/// A range `start:stop:count` as an axis.
fn axis(option: &str, text: &str) -> Result<MapAxis, Failure> {
    let values = parse_values(option, text).map_err(Failure::Input)?;
    if values.len() < 2 {
        return Err(Failure::input(format!(
            "{option} {text}: a chart needs a range start:stop:count with at least 2 points"
        )));
    }
    Ok(MapAxis {
        parameter: 0,
        lo: values[0],
        hi: values[values.len() - 1],
        count: values.len(),
    })
}

/// Runs the chart, a shard of it, or the merge.
pub fn run(args: &RegionsArgs) -> Outcome {
    if args.merge {
        return merge(&args.out);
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
    if x.lo < 0.0 {
        return Err(Failure::input(format!(
            "--p1 {p1_text}: p1 must not be negative"
        )));
    }
    if x.count * y.count > MAX_CELLS {
        return Err(Failure::input(format!(
            "--p1 and --rt give {} cells, more than the {MAX_CELLS} a chart takes",
            x.count * y.count
        )));
    }
    let shard = parse_shard(args.shard.as_deref())?;
    let provenance = Provenance {
        hopf: env!("CARGO_PKG_VERSION").to_string(),
        modes: args.modes,
        p2,
        p1: p1_text.to_string(),
        rt: rt_text.to_string(),
        shard: format!("{}/{}", shard.index, shard.count),
    };
    let rows: Vec<usize> = (0..y.count).filter(|&j| shard.takes(j)).collect();
    let cells = compute(args.modes as usize, p2, &x, &y, &rows)?;
    let csv = cells_csv(&cells, &x, &y, shard.index == 1);
    if shard == Shard::WHOLE {
        let svg = chart(&provenance, &x, &y, &cells)?;
        write_all(&args.out, &[("regions.csv", csv), ("regions.svg", svg)])
            .map_err(Failure::input)?;
        return Ok(summary(&cells, &args.out, &["regions.csv", "regions.svg"]));
    }
    let (name, side) = (shard_file(PREFIX, shard), sidecar_file(PREFIX, shard));
    let record = serde_json::to_string_pretty(&provenance).expect("serialises") + "\n";
    write_all(&args.out, &[(name.as_str(), csv), (side.as_str(), record)])
        .map_err(Failure::input)?;
    Ok(summary(&cells, &args.out, &[&name, &side]))
}

/// The cells of `rows` (R_T indices), each row in parallel.
fn compute(
    modes: usize,
    p2: f64,
    x: &MapAxis,
    y: &MapAxis,
    rows: &[usize],
) -> Result<Vec<(usize, Vec<RegionCell>)>, Failure> {
    let failed = |e: hopf_panel::Error| Failure::NoResult(e.to_string());
    let (dynamics, criterion) = chart_parts(modes).map_err(failed)?;
    let bar = progress_bar(rows.len() as u64);
    let cells: Result<Vec<(usize, Vec<RegionCell>)>, hopf_panel::Error> = rows
        .par_iter()
        .map(|&j| {
            let mut row = RegionRow::new(&dynamics, criterion.clone(), p2, y.value(j), x.hi)?;
            let cells = (0..x.count)
                .map(|i| row.cell(x.value(i)))
                .collect::<Result<Vec<_>, _>>()?;
            bar.inc(1);
            Ok((j, cells))
        })
        .collect();
    bar.finish_and_clear();
    cells.map_err(failed)
}

fn cells_csv(cells: &[(usize, Vec<RegionCell>)], x: &MapAxis, y: &MapAxis, header: bool) -> String {
    let mut s = if header {
        String::from("p1,R_T,region,amplitude,decided_by\n")
    } else {
        String::new()
    };
    for (j, row) in cells {
        for (i, c) in row.iter().enumerate() {
            s += &format!(
                "{},{},{},{},{}\n",
                format_number(x.value(i)),
                format_number(y.value(*j)),
                c.region.name(),
                format_number(c.amplitude),
                c.decided_by.name()
            );
        }
    }
    s
}

fn summary(cells: &[(usize, Vec<RegionCell>)], dir: &Path, files: &[&str]) -> String {
    let count = |r: Region| {
        cells
            .iter()
            .flat_map(|(_, c)| c)
            .filter(|c| c.region == r)
            .count()
    };
    let parts: Vec<String> = Region::ALL
        .iter()
        .map(|r| format!("{}: {}", r.name(), count(*r)))
        .collect();
    let written: Vec<String> = files
        .iter()
        .map(|f| dir.join(f).display().to_string())
        .collect();
    format!("{}\nWrote {}\n", parts.join(", "), written.join(" and "))
}

const COLOURS: [(Region, RGBColor); 5] = [
    (Region::FlatStable, RGBColor(199, 233, 192)),
    (Region::BuckledStatic, RGBColor(198, 219, 239)),
    (Region::LimitCycle, RGBColor(252, 146, 114)),
    (Region::NonPeriodic, RGBColor(117, 107, 177)),
    (Region::Undecided, RGBColor(90, 90, 90)),
];

fn region_colour(r: Region) -> RGBColor {
    COLOURS
        .iter()
        .find(|(k, _)| *k == r)
        .map_or(RGBColor(0, 0, 0), |(_, c)| *c)
}

/// The SVG: cells shaded by region, the flat panel's Hopf curve and divergence line on top.
fn chart(
    p: &Provenance,
    x: &MapAxis,
    y: &MapAxis,
    cells: &[(usize, Vec<RegionCell>)],
) -> Result<String, Failure> {
    let mut rows: Vec<Option<&Vec<RegionCell>>> = vec![None; y.count];
    for (j, row) in cells {
        rows[*j] = Some(row);
    }
    let mut solver =
        FlutterSolver::new(Method::Hurwitz, p.modes as usize).map_err(Failure::input)?;
    let (mut hopf, mut divergence) = (Vec::new(), Vec::new());
    for j in 0..y.count {
        let r_t = y.value(j);
        if let Ok(f) = solver.solve(p.p2, r_t) {
            if f.p1_cr <= x.hi {
                hopf.push((f.p1_cr, r_t));
            }
            if let Some(d) = f.p1_div.filter(|d| *d <= x.hi) {
                divergence.push((d, r_t));
            }
        }
    }
    let colour = |i: usize, j: usize| {
        rows[j].map_or(RGBColor(255, 255, 255), |r| region_colour(r[i].region))
    };
    let mut legend: Vec<(String, Swatch)> = COLOURS
        .iter()
        .map(|(r, c)| (r.name().replace('-', " "), Swatch::Fill(c.to_rgba())))
        .collect();
    let hopf_colour = RGBColor(31, 119, 180);
    let divergence_colour = RGBColor(20, 20, 20);
    legend.push((
        "flat panel's Hopf curve p1_cr(R_T) (exact criterion)".into(),
        Swatch::Line(hopf_colour),
    ));
    legend.push((
        "divergence line det A = 0 below p1_cr (p1_div)".into(),
        Swatch::Line(divergence_colour),
    ));
    let title = format!(
        "Heated panel, {} modes, p2 = {}: stability chart",
        p.modes,
        format_number(p.p2)
    );
    grid_svg(&Grid {
        title: &title,
        x_name: "p1 (dimensionless aerodynamic pressure)",
        y_name: "R_T (dimensionless thermal load)",
        x,
        y,
        colour: &colour,
        lines: vec![(hopf, hopf_colour), (divergence, divergence_colour)],
        legend,
    })
    .map_err(Failure::NoResult)
}

/// `--merge`: the shards in `dir` into `regions.csv` and `regions.svg`.
fn merge(dir: &Path) -> Outcome {
    let (shards, records) = read_shards::<Provenance>(dir, PREFIX, "hopf regions")?;
    let count = shards.len();
    let first = records[0].clone();
    let (x, y) = (axis("--p1", &first.p1)?, axis("--rt", &first.rt)?);
    let mut rows: Vec<Option<Vec<RegionCell>>> = vec![None; y.count];
    for ((shard, path), record) in shards.iter().zip(&records) {
        let same = Provenance {
            shard: first.shard.clone(),
            ..record.clone()
        } == first;
        if !same {
            return Err(Failure::input(format!(
                "{}: shard {} of {count} came from another command than shard 1; merge the shards of one chart only",
                path.display(),
                shard.index
            )));
        }
        let text = read_shard_text(path, *shard)?;
        let lines: Vec<&str> = text.lines().skip(usize::from(shard.index == 1)).collect();
        for (k, chunk) in lines.chunks(x.count).enumerate() {
            let bad = || {
                Failure::input(format!(
                    "{}: row {} is not a chart row written by hopf regions",
                    path.display(),
                    k + 1
                ))
            };
            let mut cells = Vec::with_capacity(x.count);
            let mut row_j = None;
            for (i, line) in chunk.iter().enumerate() {
                let f: Vec<&str> = line.split(',').collect();
                let [p1, r_t, region, amplitude, decided] = f[..] else {
                    return Err(bad());
                };
                let j = (0..y.count)
                    .find(|&j| format_number(y.value(j)) == r_t)
                    .ok_or_else(bad)?;
                if format_number(x.value(i)) != p1
                    || row_j.is_some_and(|r| r != j)
                    || !shard.takes(j)
                {
                    return Err(bad());
                }
                row_j = Some(j);
                cells.push(RegionCell {
                    region: Region::from_name(region).ok_or_else(bad)?,
                    amplitude: amplitude.parse().map_err(|_| bad())?,
                    decided_by: match decided {
                        "criterion" => hopf_panel::regions::DecidedBy::Criterion,
                        "continuation" => hopf_panel::regions::DecidedBy::Continuation,
                        "simulation" => hopf_panel::regions::DecidedBy::Simulation,
                        _ => return Err(bad()),
                    },
                });
            }
            let j = row_j.ok_or_else(bad)?;
            if cells.len() != x.count || rows[j].replace(cells).is_some() {
                return Err(bad());
            }
        }
    }
    if let Some(j) = rows.iter().position(Option::is_none) {
        return Err(Failure::input(format!(
            "{}: the shards lack the row R_T = {}; re-run the shard that takes it",
            dir.display(),
            format_number(y.value(j))
        )));
    }
    let cells: Vec<(usize, Vec<RegionCell>)> = rows
        .into_iter()
        .enumerate()
        .map(|(j, r)| (j, r.expect("checked")))
        .collect();
    let csv = cells_csv(&cells, &x, &y, true);
    let svg = chart(&first, &x, &y, &cells)?;
    write_all(dir, &[("regions.csv", csv), ("regions.svg", svg)]).map_err(Failure::input)?;
    Ok(format!(
        "merged {count} shards ({} x {} cells) into {} and {}\n",
        x.count,
        y.count,
        dir.join("regions.csv").display(),
        dir.join("regions.svg").display()
    ))
}
