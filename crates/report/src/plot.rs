//! SVG line plots (plotters, SVG backend: text is SVG text, so no system fonts are needed).

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::{palette, Error, Result};

/// One named line of points.
pub struct Series {
    /// Legend label.
    pub name: String,
    /// The points `(x, y)`.
    pub points: Vec<(f64, f64)>,
}

/// A vertical line to mark on the plot, with its label.
pub struct Marker {
    /// Where.
    pub x: f64,
    /// What it is.
    pub label: String,
}

/// A region to shade (a closed polygon), with its label.
pub struct Shade {
    /// The polygon's corners.
    pub polygon: Vec<(f64, f64)>,
    /// What the region is.
    pub label: String,
}

/// What one plot shows: axes, lines, an optional vertical marker and shaded regions.
pub struct Plot<'a> {
    /// The caption.
    pub title: &'a str,
    /// The x axis's label.
    pub x_label: &'a str,
    /// The y axis's label.
    pub y_label: &'a str,
    /// Whether x takes whole numbers only (ticks at integers, e.g. a number of modes).
    pub integer_x: bool,
    /// The lines.
    pub series: &'a [Series],
    /// A vertical line with its label.
    pub marker: Option<&'a Marker>,
    /// Shaded regions.
    pub shades: &'a [Shade],
}

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
pub enum Swatch {
    /// A line of the colour.
    Line(RGBColor),
    /// A filled square of the colour.
    Fill(RGBAColor),
}

/// Width of the SVG (pixels).
pub const WIDTH: u32 = 1120;
/// Width of its plot panel; the legend panel takes the rest, to its right (pixels).
pub const PLOT_WIDTH: u32 = 820;
/// Height of the SVG (pixels).
pub const HEIGHT: u32 = 540;
/// Characters per legend line before a label wraps.
const LEGEND_CHARS: usize = 34;

/// The smallest and largest x and y of every point, marker and shade, padded by 5 %.
fn bounds(plot: &Plot) -> Option<((f64, f64), (f64, f64))> {
    let all: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(plot.shades.iter().flat_map(|s| s.polygon.iter().copied()))
        .collect();
    if all.is_empty() {
        return None;
    }
    let (mut x0, mut x1) = all
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (y0, y1) = all
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    if let Some(m) = plot.marker {
        x0 = x0.min(m.x);
        x1 = x1.max(m.x);
    }
    let pad = |lo: f64, hi: f64, by: f64| {
        let d = if hi > lo { by * (hi - lo) } else { 1.0 };
        (lo - d, hi + d)
    };
    let x = if plot.integer_x {
        (x0 - 0.5, x1 + 0.5)
    } else {
        pad(x0, x1, 0.05)
    };
    Some((x, pad(y0, y1, 0.05)))
}

/// `text` fit for an SVG's text (plotters escapes XML's special characters): control
/// characters, which XML 1.0 does not allow, and the bidirectional formatting characters,
/// which reorder what a viewer shows, are dropped.
///
/// ```
/// assert_eq!(hopf_report::plot::svg_text("a\u{1}b\u{202e}c\rd"), "abcd");
/// ```
pub fn svg_text(text: &str) -> String {
    text.chars()
        .filter(|c| {
            !(c.is_control()
                || matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}'))
        })
        .collect()
}

/// A label cut into lines of at most [`LEGEND_CHARS`] characters at spaces.
fn legend_lines(label: &str) -> Vec<String> {
    let mut lines = vec![String::new()];
    let label = svg_text(label);
    for word in label.split_whitespace() {
        let line = lines.last_mut().expect("one line");
        if !line.is_empty() && line.len() + 1 + word.len() > LEGEND_CHARS {
            lines.push(word.to_string());
        } else {
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    lines
}

/// A chart on the plot panel, in data coordinates.
pub type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A plotting backend's failure as the error.
pub fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Plot {
        message: e.to_string(),
    }
}

/// The frame every figure shares: a `WIDTH x HEIGHT` SVG on white, the plot panel (caption,
/// margins, axis label areas, the data ranges `x`, `y`) and the legend panel beside it, so that
/// the legend never covers data. `draw` draws on the chart and returns the legend entries.
/// Returns the SVG text (nothing touches the disk here).
pub fn framed_svg(
    title: &str,
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
    draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<Vec<(String, Swatch)>>,
) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&palette::BACKGROUND).map_err(plot_error)?;
        let (plot_area, legend_area) = root.split_horizontally(PLOT_WIDTH);
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(svg_text(title), ("sans-serif", 18))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x, y)
            .map_err(plot_error)?;
        let legend = draw(&mut chart)?;
        draw_legend(&legend_area, &legend).map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// Labelled points (a dot and its name) drawn on `chart`, e.g. the codimension-2 points.
pub fn draw_labelled_points(
    chart: &mut Chart<'_, '_>,
    points: &[((f64, f64), &str)],
) -> Result<()> {
    let style = ("sans-serif", 14).into_font().color(&palette::TEXT);
    for (at, name) in points {
        chart
            .draw_series(std::iter::once(Circle::new(*at, 5, palette::TEXT.filled())))
            .map_err(plot_error)?;
        chart
            .draw_series(std::iter::once(Text::new(
                name.to_string(),
                *at,
                style.clone(),
            )))
            .map_err(plot_error)?;
    }
    Ok(())
}

/// Renders the plot to an SVG string.
pub fn line_plot_svg(plot: &Plot) -> Result<String> {
    let ((x0, x1), (y0, y1)) = bounds(plot).ok_or(Error::NothingToPlot)?;
    framed_svg(plot.title, (x0..x1, y0..y1), |chart| {
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(svg_text(plot.x_label))
            .y_desc(svg_text(plot.y_label));
        let integer_label = |x: &f64| {
            if (x - x.round()).abs() < 1e-9 {
                format!("{}", x.round() as i64)
            } else {
                String::new()
            }
        };
        if plot.integer_x {
            let ticks = ((x1 - x0).round() as usize).clamp(2, 40) + 1;
            mesh.x_labels(ticks).x_label_formatter(&integer_label);
        }
        mesh.draw().map_err(plot_error)?;
        let mut legend: Vec<(String, Swatch)> = Vec::new();
        for region in plot.shades {
            let fill = palette::SHADE;
            chart
                .draw_series(std::iter::once(Polygon::new(
                    region.polygon.clone(),
                    fill.filled(),
                )))
                .map_err(plot_error)?;
            if !region.label.is_empty() {
                legend.push((region.label.clone(), Swatch::Fill(fill)));
            }
        }
        for (k, s) in plot.series.iter().enumerate() {
            let colour = palette::SERIES[k % palette::SERIES.len()];
            chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    colour.stroke_width(2),
                ))
                .map_err(plot_error)?;
            chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(plot_error)?;
            legend.push((s.name.clone(), Swatch::Line(colour)));
        }
        if let Some(m) = plot.marker {
            chart
                .draw_series(LineSeries::new(
                    vec![(m.x, y0), (m.x, y1)],
                    palette::MARKER.stroke_width(3),
                ))
                .map_err(plot_error)?;
            legend.push((m.label.clone(), Swatch::Line(palette::MARKER)));
        }
        Ok(legend)
    })
}

/// The legend entries, top to bottom, in the panel to the right of the plot.
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[(String, Swatch)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = ("sans-serif", 14).into_font().color(&palette::TEXT);
    let mut y = 60;
    for (label, swatch) in entries {
        match *swatch {
            Swatch::Line(c) => {
                area.draw(&PathElement::new(vec![(8, y), (36, y)], c.stroke_width(3)))?
            }
            Swatch::Fill(c) => area.draw(&Rectangle::new([(8, y - 7), (36, y + 7)], c.filled()))?,
        }
        for (k, line) in legend_lines(label).iter().enumerate() {
            area.draw(&Text::new(
                line.clone(),
                (44, y - 8 + 17 * k as i32),
                style.clone(),
            ))?;
        }
        y += 17 * legend_lines(label).len() as i32 + 14;
    }
    Ok(())
}
