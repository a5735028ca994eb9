//! SVG charts on a grid of cells: the stability map of a model (cells shaded by the number of
//! unstable roots, the Hopf and fold curves along the cell edges where their quantity changes
//! sign) and the panel's stability chart (cells shaded by region, the exact curves on top).
//! At most 250 x 250 blocks are drawn; the legend is in a panel beside the plot.

use hopf_eval::MapAxis;
use hopf_model::{MapPoint, PointStatus, StabilityMap};
use plotters::prelude::*;

use crate::palette::{FOLD_CURVE, HOPF_CURVE, NO_EQUILIBRIUM, STABILITY_RAMP, UNDECIDED};
use crate::plot::{draw_labelled_points, framed_svg, plot_error, svg_text, Swatch};
use crate::Result;

/// Most blocks drawn along an axis.
const MAX_BLOCKS: usize = 250;

/// A chart of cells: their colours, lines on top and the legend.
pub struct Grid<'a> {
    /// The caption.
    pub title: &'a str,
    /// The x axis's name.
    pub x_name: &'a str,
    /// The y axis's name.
    pub y_name: &'a str,
    /// The x axis.
    pub x: &'a MapAxis,
    /// The y axis.
    pub y: &'a MapAxis,
    /// The colour of cell `(i, j)`.
    pub colour: &'a dyn Fn(usize, usize) -> RGBColor,
    /// Polylines in data coordinates, each with its colour.
    pub lines: Vec<(Vec<(f64, f64)>, RGBColor)>,
    /// Labelled points on top (the codimension-2 points).
    pub points: Vec<((f64, f64), &'a str)>,
    /// The legend entries.
    pub legend: Vec<(String, Swatch)>,
}

/// Every `step`-th cell along `axis` is drawn (at most `MAX_BLOCKS`), as a block `half` wide on
/// each side of its centre: `(step, half)`.
fn blocks(axis: &MapAxis) -> (usize, f64) {
    let step = axis.count.div_ceil(MAX_BLOCKS);
    let half = 0.5 * step as f64 * (axis.hi - axis.lo) / (axis.count.max(2) - 1) as f64;
    (step, half)
}

/// The SVG of `grid`.
pub fn grid_svg(grid: &Grid) -> Result<String> {
    let (x, y) = (grid.x, grid.y);
    let ((step_x, hx), (step_y, hy)) = (blocks(x), blocks(y));
    let ranges = ((x.lo - hx)..(x.hi + hx), (y.lo - hy)..(y.hi + hy));
    framed_svg(grid.title, ranges, |chart| {
        chart
            .configure_mesh()
            .x_desc(svg_text(grid.x_name))
            .y_desc(svg_text(grid.y_name))
            .disable_mesh()
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series((0..y.count).step_by(step_y).flat_map(|j| {
                (0..x.count).step_by(step_x).map(move |i| {
                    let (cx, cy) = (x.value(i), y.value(j));
                    Rectangle::new(
                        [(cx - hx, cy - hy), (cx + hx, cy + hy)],
                        (grid.colour)(i, j).filled(),
                    )
                })
            }))
            .map_err(plot_error)?;
        for (line, c) in &grid.lines {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line.clone(),
                    c.stroke_width(2),
                )))
                .map_err(plot_error)?;
        }
        draw_labelled_points(chart, &grid.points)?;
        Ok(grid.legend.clone())
    })
}

fn colour(p: &MapPoint) -> RGBColor {
    match (p.status, p.unstable_roots) {
        (PointStatus::NoEquilibrium, _) => NO_EQUILIBRIUM,
        (_, Some(k)) => STABILITY_RAMP[(k as usize).min(STABILITY_RAMP.len() - 1)],
        _ => UNDECIDED,
    }
}

/// The SVG of a model's stability `map` (every row present).
pub fn map_svg(map: &StabilityMap, title: &str, x_name: &str, y_name: &str) -> Result<String> {
    let (nx, ny) = (map.x.count, map.y.count);
    let mut rows: Vec<&Vec<MapPoint>> = vec![&map.rows[0].1; ny];
    for (j, row) in &map.rows {
        rows[*j] = row;
    }
    let ((step_x, hx), (step_y, hy)) = (blocks(&map.x), blocks(&map.y));
    let (xs, ys): (Vec<usize>, Vec<usize>) = (
        (0..nx).step_by(step_x).collect(),
        (0..ny).step_by(step_y).collect(),
    );
    let cell = |i: usize, j: usize| rows[j][i];
    let mut lines = Vec::new();
    for (b, &j) in ys.iter().enumerate() {
        for (a, &i) in xs.iter().enumerate() {
            let p = cell(i, j);
            let (x, y) = (map.x.value(i), map.y.value(j));
            let mut edge = |q: MapPoint, segment: Vec<(f64, f64)>| {
                if p.hopf_side * q.hopf_side < 0 && p.liu_positive && q.liu_positive {
                    lines.push((segment.clone(), HOPF_CURVE));
                }
                if p.fold_side * q.fold_side < 0 {
                    lines.push((segment, FOLD_CURVE));
                }
            };
            if let Some(&i2) = xs.get(a + 1) {
                edge(cell(i2, j), vec![(x + hx, y - hy), (x + hx, y + hy)]);
            }
            if let Some(&j2) = ys.get(b + 1) {
                edge(cell(i, j2), vec![(x - hx, y + hy), (x + hx, y + hy)]);
            }
        }
    }
    let mut legend: Vec<(String, Swatch)> = (0..STABILITY_RAMP.len())
        .map(|k| {
            let label = match k {
                0 => "0 unstable roots (stable)".to_string(),
                k if k == STABILITY_RAMP.len() - 1 => format!("{k} or more unstable roots"),
                k => format!("{k} unstable roots"),
            };
            (label, Swatch::Fill(STABILITY_RAMP[k].to_rgba()))
        })
        .collect();
    legend.push((
        "Hopf curve: Delta_(n-1) = 0 with Liu's other conditions".into(),
        Swatch::Line(HOPF_CURVE),
    ));
    legend.push((
        "fold or branch curve: a_n = 0".into(),
        Swatch::Line(FOLD_CURVE),
    ));
    legend.push((
        "no equilibrium".into(),
        Swatch::Fill(NO_EQUILIBRIUM.to_rgba()),
    ));
    legend.push((
        "on a curve or degenerate (a Routh entry is zero)".into(),
        Swatch::Fill(UNDECIDED.to_rgba()),
    ));
    let colour_of = |i: usize, j: usize| colour(&cell(i, j));
    grid_svg(&Grid {
        title,
        x_name,
        y_name,
        x: &map.x,
        y: &map.y,
        colour: &colour_of,
        lines,
        points: Vec::new(),
        legend,
    })
}
