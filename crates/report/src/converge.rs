//! The reports of the convergence study in the number of Galerkin modes: the table in words,
//! `converge.csv`, `converge.svg` (p1_cr against N) and `stability_map.svg` (p1_cr(R_T) per N).

use std::path::Path;

use hopf_jobs::csv::write_rows;
use hopf_panel::convergence::{ConvergenceStudy, StabilityMap};
use hopf_panel::point::BUCKLING_R_T;

use crate::plot::{line_plot_svg, Marker, Plot, Series};
use crate::Result;
use hopf_eval::format_optional;

/// The study's files, `converge.csv`, `converge.svg` and `stability_map.svg`, at `p2`, `r_t`.
pub fn files(study: &ConvergenceStudy, p2: f64, r_t: f64) -> Result<[(&'static str, String); 3]> {
    Ok([
        ("converge.csv", csv(study)),
        ("converge.svg", convergence_svg(study, p2, r_t)?),
        ("stability_map.svg", stability_map_svg(&study.map, p2)?),
    ])
}

/// p1_cr against the number of modes.
fn convergence_svg(study: &ConvergenceStudy, p2: f64, r_t: f64) -> Result<String> {
    let points: Vec<(f64, f64)> = study
        .rows
        .iter()
        .filter_map(|r| r.row.hurwitz.map(|h| (r.row.modes as f64, h.p1_cr)))
        .collect();
    line_plot_svg(&Plot {
        title: &format!("Flutter pressure against Galerkin modes (p2 = {p2}, R_T = {r_t})"),
        x_label: "modes N",
        y_label: "p1_cr (dimensionless)",
        integer_x: true,
        series: &[Series {
            name: "p1_cr, Hurwitz route".into(),
            points,
        }],
        marker: None,
        shades: &[],
    })
}

/// The study at `p2`, `r_t` as a table in words, and the [`files`] written in `dir`.
pub fn summary(study: &ConvergenceStudy, p2: f64, r_t: f64, dir: &Path) -> String {
    format!(
        "{}\nWrote {1}/converge.csv, {1}/converge.svg and {1}/stability_map.svg\n",
        table(study, p2, r_t),
        dir.display()
    )
}

/// The study at `p2`, `r_t` as a table in words.
fn table(study: &ConvergenceStudy, p2: f64, r_t: f64) -> String {
    let mut out = format!(
        "Flutter point against the number of Galerkin modes (p2 = {p2}, R_T = {r_t})\n\
         {:>3}  {:>14}  {:>12}  {:>12}  {:>14}  {:>13}  {:>12}  {:>12}\n",
        "N", "p1_cr", "omega", "eigen check", "change vs N-1", "vs largest N", "p1_div", "l1"
    );
    for s in &study.rows {
        let r = &s.row;
        let Some(h) = r.hurwitz else {
            out += &format!("{:>3}  {:>14}\n", r.modes, "no flutter");
            continue;
        };
        let change = s.change.map_or("—".into(), |c| format!("{c:+.3e}"));
        let error = s
            .against_largest
            .map_or("—".into(), |e| format!("{:+.3} %", 100.0 * e));
        let check = r.cross_check().map_or("—".into(), |c| format!("{c:.1e}"));
        let p1_div = h.p1_div.map_or("—".into(), |p| format!("{p:.6}"));
        let l1 = r.l1.map_or("—".into(), |l| format!("{l:.5e}"));
        out += &format!(
            "{:>3}  {:>14.6}  {:>12.6}  {:>12}  {:>14}  {:>13}  {:>12}  {:>12}\n",
            r.modes, h.p1_cr, h.omega, check, change, error, p1_div, l1
        );
    }
    if let Some(shortfall) = study.two_mode_shortfall {
        out += &format!(
            "Two modes underestimate the flutter pressure by {:.2} % against N = {}.\n",
            100.0 * shortfall,
            study.rows.len()
        );
    }
    out
}

fn csv(study: &ConvergenceStudy) -> String {
    let rows = study.rows.iter().map(|s| {
        let r = &s.row;
        [
            r.modes.to_string(),
            format_optional(r.hurwitz.map(|p| p.p1_cr)),
            format_optional(r.hurwitz.map(|p| p.omega)),
            format_optional(r.hurwitz.and_then(|p| p.p1_div)),
            format_optional(r.eigen.map(|p| p.p1_cr)),
            format_optional(r.eigen.map(|p| p.omega)),
            format_optional(r.l1),
        ]
    });
    write_rows(
        Some(&[
            "modes",
            "p1_cr",
            "omega",
            "p1_div",
            "p1_cr_eigen",
            "omega_eigen",
            "l1",
        ]),
        rows,
    )
}

/// p1_cr(R_T) for each mode count of the map, with the buckling line R_T = pi^2.
fn stability_map_svg(map: &StabilityMap, p2: f64) -> Result<String> {
    let series: Vec<Series> = map
        .curves
        .iter()
        .map(|(modes, boundary)| Series {
            name: format!("N = {modes}"),
            points: map
                .r_t
                .iter()
                .zip(boundary)
                .filter_map(|(&r, p)| p.map(|p| (r, p)))
                .collect(),
        })
        .collect();
    line_plot_svg(&Plot {
        title: &format!("Flutter boundary p1_cr(R_T), p2 = {p2}: stable below each line"),
        x_label: "R_T (thermal load, dimensionless)",
        y_label: "p1_cr (dimensionless)",
        integer_x: false,
        series: &series,
        marker: Some(&Marker {
            x: BUCKLING_R_T,
            label: "R_T = pi^2: buckled flat panel to the right at low p1".into(),
        }),
        shades: &[],
    })
}
