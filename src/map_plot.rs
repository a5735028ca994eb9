//! The SVG of a stability map: cells shaded by the number of unstable roots (downsampled to
//! at most 250 x 250 blocks), the Hopf curve and the fold curve drawn along the cell edges
//! where their quantity changes sign, and the legend in a panel beside the plot.

use hopf_eval::model::{MapPoint, PointStatus, StabilityMap};
use plotters::prelude::*;

use crate::plot::{draw_legend, Swatch, HEIGHT, PLOT_WIDTH, WIDTH};

/// Most blocks drawn along an axis.
const MAX_BLOCKS: usize = 250;

const SHADES: [RGBColor; 5] = [
    RGBColor(199, 233, 192),
    RGBColor(253, 208, 162),
    RGBColor(252, 146, 114),
    RGBColor(222, 45, 38),
    RGBColor(165, 15, 21),
];
const NO_EQUILIBRIUM: RGBColor = RGBColor(210, 210, 210);
const UNDECIDED: RGBColor = RGBColor(90, 90, 90);
const HOPF: RGBColor = RGBColor(31, 119, 180);
const FOLD: RGBColor = RGBColor(20, 20, 20);

fn colour(p: &MapPoint) -> RGBColor {
    match (p.status, p.unstable_roots) {
        (PointStatus::NoEquilibrium, _) => NO_EQUILIBRIUM,
        (_, Some(k)) => SHADES[(k as usize).min(SHADES.len() - 1)],
        _ => UNDECIDED,
    }
}

/// The SVG of `map` (every row present), titled `title`, axes named `x_name`, `y_name`.
pub fn map_svg(
    map: &StabilityMap,
    title: &str,
    x_name: &str,
    y_name: &str,
) -> Result<String, String> {
    let (nx, ny) = (map.x.count, map.y.count);
    let mut rows: Vec<&Vec<MapPoint>> = vec![&map.rows[0].1; ny];
    for (j, row) in &map.rows {
        rows[*j] = row;
    }
    let step_x = nx.div_ceil(MAX_BLOCKS);
    let step_y = ny.div_ceil(MAX_BLOCKS);
    let xs: Vec<usize> = (0..nx).step_by(step_x).collect();
    let ys: Vec<usize> = (0..ny).step_by(step_y).collect();
    let half = |axis: &hopf_eval::model::MapAxis, step: usize| {
        0.5 * step as f64 * (axis.hi - axis.lo) / (axis.count.max(2) - 1) as f64
    };
    let (hx, hy) = (half(&map.x, step_x), half(&map.y, step_y));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| format!("plotting failed: {e}");
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let (plot_area, legend_area) = root.split_horizontally(PLOT_WIDTH);
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(title, ("sans-serif", 18))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (map.x.lo - hx)..(map.x.hi + hx),
                (map.y.lo - hy)..(map.y.hi + hy),
            )
            .map_err(|x| e(&x))?;
        chart
            .configure_mesh()
            .x_desc(x_name)
            .y_desc(y_name)
            .disable_mesh()
            .draw()
            .map_err(|x| e(&x))?;
        let cell = |i: usize, j: usize| rows[j][i];
        let centre = |i: usize, j: usize| (map.x.value(i), map.y.value(j));
        chart
            .draw_series(ys.iter().flat_map(|&j| {
                xs.iter().map(move |&i| {
                    let (x, y) = centre(i, j);
                    Rectangle::new(
                        [(x - hx, y - hy), (x + hx, y + hy)],
                        colour(&cell(i, j)).filled(),
                    )
                })
            }))
            .map_err(|x| e(&x))?;
        let mut hopf_edges = Vec::new();
        let mut fold_edges = Vec::new();
        for (b, &j) in ys.iter().enumerate() {
            for (a, &i) in xs.iter().enumerate() {
                let p = cell(i, j);
                let (x, y) = centre(i, j);
                let mut edge = |q: MapPoint, segment: [(f64, f64); 2]| {
                    if p.hopf_side * q.hopf_side < 0 && p.liu_positive && q.liu_positive {
                        hopf_edges.push(segment);
                    }
                    if p.fold_side * q.fold_side < 0 {
                        fold_edges.push(segment);
                    }
                };
                if let Some(&i2) = xs.get(a + 1) {
                    edge(cell(i2, j), [(x + hx, y - hy), (x + hx, y + hy)]);
                }
                if let Some(&j2) = ys.get(b + 1) {
                    edge(cell(i, j2), [(x - hx, y + hy), (x + hx, y + hy)]);
                }
            }
        }
        for (edges, c) in [(&fold_edges, FOLD), (&hopf_edges, HOPF)] {
            chart
                .draw_series(
                    edges
                        .iter()
                        .map(|s| PathElement::new(s.to_vec(), c.stroke_width(2))),
                )
                .map_err(|x| e(&x))?;
        }
        let mut legend: Vec<(String, Swatch)> = (0..SHADES.len())
            .map(|k| {
                let label = match k {
                    0 => "0 unstable roots (stable)".to_string(),
                    k if k == SHADES.len() - 1 => format!("{k} or more unstable roots"),
                    k => format!("{k} unstable roots"),
                };
                (label, Swatch::Fill(SHADES[k].to_rgba()))
            })
            .collect();
        legend.push((
            "Hopf curve: Delta_(n-1) = 0 with Liu's other conditions".into(),
            Swatch::Line(HOPF),
        ));
        legend.push(("fold or branch curve: a_n = 0".into(), Swatch::Line(FOLD)));
        legend.push((
            "no equilibrium".into(),
            Swatch::Fill(NO_EQUILIBRIUM.to_rgba()),
        ));
        legend.push((
            "on a curve or degenerate (a Routh entry is zero)".into(),
            Swatch::Fill(UNDECIDED.to_rgba()),
        ));
        draw_legend(&legend_area, &legend).map_err(|x| e(&x))?;
        root.present().map_err(|x| e(&x))?;
    }
    Ok(svg)
}
