//! A model's Hopf and fold curves in a box of two parameters ([`hopf_model::CurveDiagram`]):
//! `curve.csv` (every point of every Hopf segment: branch, X, Y, omega, l1, kind),
//! `points.json` (the codimension-2 points with their exact descriptions), `curve.svg` (the
//! Hopf curve coloured by kind, the fold curve, the points labelled), and the summary on
//! stdout as text or JSON.

use hopf_eval::{format_number, HopfKind};
use hopf_model::{CurveDiagram, SpecialPoint};
use plotters::prelude::*;
use serde::Serialize;

use crate::palette::{FOLD_CURVE, HOPF_CURVE, SERIES, TEXT, UNDECIDED};
use crate::plot::{draw_labelled_points, framed_svg, plot_error, svg_text, Swatch};
use crate::{to_json_text, Result};

/// The exact description of a point in `points.json`.
#[derive(Serialize)]
pub struct ExactJson {
    /// The square-free polynomial in X whose root is the point's X.
    pub polynomial: String,
    /// The isolating interval `[lo, hi]`, exact rationals.
    pub interval: [String; 2],
}

/// One codimension-2 point of `points.json`.
#[derive(Serialize)]
pub struct PointJson {
    /// `BT`, `ZH`, `HH` or `GH`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// The first parameter.
    #[serde(rename = "X")]
    pub x: f64,
    /// The second parameter.
    #[serde(rename = "Y")]
    pub y: f64,
    /// The frequency of the pair on the axis (ZH, GH).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// The two frequencies (HH).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omegas: Option<Vec<f64>>,
    /// The second Lyapunov coefficient (GH).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l2: Option<f64>,
    /// The exact description (`null` for GH, found numerically along the curve).
    pub exact: Option<ExactJson>,
}

/// The names of the two parameters.
#[derive(Serialize)]
pub struct AxesJson {
    /// The first parameter's name.
    #[serde(rename = "X")]
    pub x: String,
    /// The second's.
    #[serde(rename = "Y")]
    pub y: String,
}

/// `points.json`.
#[derive(Serialize)]
pub struct PointsJson {
    /// The parameters of the box.
    pub parameters: AxesJson,
    /// The codimension-2 points.
    pub points: Vec<PointJson>,
    /// Degenerate features of the curves in the box, in words.
    pub notes: Vec<String>,
}

fn point_json(p: &SpecialPoint) -> PointJson {
    let (omega, omegas) = match p.omegas.len() {
        0 => (None, None),
        1 => (Some(p.omegas[0]), None),
        _ => (None, Some(p.omegas.clone())),
    };
    PointJson {
        kind: p.kind.name(),
        x: p.x,
        y: p.y,
        omega,
        omegas,
        l2: p.l2,
        exact: p.exact.as_ref().map(|e| ExactJson {
            polynomial: e.polynomial.clone(),
            interval: [e.interval.0.clone(), e.interval.1.clone()],
        }),
    }
}

/// `points.json` of `d`.
pub fn points_json(d: &CurveDiagram) -> String {
    to_json_text(&PointsJson {
        parameters: AxesJson {
            x: d.x.name.clone(),
            y: d.y.name.clone(),
        },
        points: d.points.iter().map(point_json).collect(),
        notes: d.notes.clone(),
    })
}

/// `curve.csv` of `d`: one row per point of each Hopf segment (`branch` numbers the segments
/// from 1), the header naming the two parameters.
pub fn curve_csv(d: &CurveDiagram) -> String {
    let header = ["branch", &d.x.name, &d.y.name, "omega", "l1", "kind"];
    let rows = d.hopf.iter().enumerate().flat_map(|(k, s)| {
        s.points.iter().map(move |p| {
            [
                (k + 1).to_string(),
                format_number(p.x),
                format_number(p.y),
                format_number(p.omega),
                hopf_eval::format_optional(Some(p.l1).filter(|l| l.is_finite())),
                p.kind.name().to_string(),
            ]
        })
    });
    hopf_jobs::csv::write_rows(Some(&header), rows)
}

/// The colour of a Hopf segment's piece of kind `kind`.
fn kind_colour(kind: HopfKind) -> RGBColor {
    match kind {
        HopfKind::Supercritical => HOPF_CURVE,
        HopfKind::Subcritical => SERIES[1],
        HopfKind::Degenerate => UNDECIDED,
    }
}

/// `curve.svg` of `d`, titled after `model_name`.
pub fn curve_svg(d: &CurveDiagram, model_name: &str) -> Result<String> {
    let title = format!("{model_name}: Hopf and fold curves");
    let ranges = (d.x.lo..d.x.hi, d.y.lo..d.y.hi);
    framed_svg(&title, ranges, |chart| {
        chart
            .configure_mesh()
            .x_desc(svg_text(&d.x.name))
            .y_desc(svg_text(&d.y.name))
            .draw()
            .map_err(plot_error)?;
        for branch in &d.fold {
            chart
                .draw_series(LineSeries::new(
                    branch.iter().map(|p| (p[0], p[1])),
                    FOLD_CURVE.stroke_width(2),
                ))
                .map_err(plot_error)?;
        }
        for s in &d.hopf {
            let width = if s.unstable_roots == 0 { 3 } else { 1 };
            for run in s.points.chunk_by(|a, b| a.kind == b.kind) {
                let colour = kind_colour(run[0].kind);
                chart
                    .draw_series(LineSeries::new(
                        run.iter().map(|p| (p.x, p.y)),
                        colour.stroke_width(width),
                    ))
                    .map_err(plot_error)?;
            }
        }
        let points: Vec<((f64, f64), &str)> = d
            .points
            .iter()
            .map(|p| ((p.x, p.y), p.kind.name()))
            .collect();
        draw_labelled_points(chart, &points)?;
        Ok(vec![
            (
                "Hopf curve, supercritical (l1 < 0); thick where the other roots are stable".into(),
                Swatch::Line(HOPF_CURVE),
            ),
            (
                "Hopf curve, subcritical (l1 > 0)".into(),
                Swatch::Line(SERIES[1]),
            ),
            (
                "Hopf curve, l1 = 0 to rounding".into(),
                Swatch::Line(UNDECIDED),
            ),
            ("fold curve: a_n = 0".into(), Swatch::Line(FOLD_CURVE)),
            (
                "BT, ZH, HH, GH: codimension-2 points".into(),
                Swatch::Line(TEXT),
            ),
        ])
    })
}

/// The three files of a diagram, `curve.csv`, `points.json` and `curve.svg`.
pub fn curve_files(d: &CurveDiagram, model_name: &str) -> Result<[(&'static str, String); 3]> {
    Ok([
        ("curve.csv", curve_csv(d)),
        ("points.json", points_json(d)),
        ("curve.svg", curve_svg(d, model_name)?),
    ])
}

/// The summary of a diagram in words: the box, the polynomials, the segments and the points.
pub fn curve_text(d: &CurveDiagram, model_name: &str) -> String {
    let mut out = format!(
        "{model_name}: Hopf curve Delta_(n-1) = 0 and fold curve a_n = 0 for {} in [{}, {}], {} in [{}, {}]\n",
        d.x.name,
        format_number(d.x.lo),
        format_number(d.x.hi),
        d.y.name,
        format_number(d.y.lo),
        format_number(d.y.hi)
    );
    out += &format!("  Delta_(n-1) = {}\n", d.hopf_polynomial);
    out += &format!("  a_n = {}\n", d.fold_polynomial);
    out += &format!(
        "{} Hopf segment(s), {} fold branch(es)\n",
        d.hopf.len(),
        d.fold.len()
    );
    for (k, s) in d.hopf.iter().enumerate() {
        let (first, last) = (&s.points[0], &s.points[s.points.len() - 1]);
        let mut kinds: Vec<&str> = s.points.iter().map(|p| p.kind.name()).collect();
        kinds.dedup();
        out += &format!(
            "  {}: from ({}, {}) to ({}, {}), {} point(s), omega {} .. {}, {}; {}\n",
            k + 1,
            format_number(first.x),
            format_number(first.y),
            format_number(last.x),
            format_number(last.y),
            s.points.len(),
            format_number(first.omega),
            format_number(last.omega),
            kinds.join(" then "),
            match s.unstable_roots {
                0 => "the other roots stable (Liu's conditions hold)".to_string(),
                k => format!("{k} other root(s) unstable"),
            }
        );
    }
    out += &format!("{} codimension-2 point(s)\n", d.points.len());
    for p in &d.points {
        let omegas: Vec<String> = p.omegas.iter().map(|w| format_number(*w)).collect();
        out += &format!(
            "  {} at ({}, {})",
            p.kind.name(),
            format_number(p.x),
            format_number(p.y)
        );
        if !omegas.is_empty() {
            out += &format!(", omega {}", omegas.join(" and "));
        }
        if let Some(l2) = p.l2 {
            out += &format!(", l2 = {}", format_number(l2));
        }
        if let Some(e) = &p.exact {
            out += &format!(
                "; {} is the root of {} in [{}, {}]",
                d.x.name, e.polynomial, e.interval.0, e.interval.1
            );
        }
        out += "\n";
    }
    for note in &d.notes {
        out += &format!("note: {note}\n");
    }
    out
}
