//! `hopf converge`: flutter pressure and frequency for N = 1..M Galerkin modes (Hurwitz route,
//! cross-checked by eigenvalues), as a table, a CSV and SVG plots (convergence, stability map).

use hopf_jobs::csv::write_rows;
use hopf_panel::convergence::{convergence_study, ConvergenceStudy, StabilityMap};
use hopf_panel::point::BUCKLING_R_T;

use crate::cli::ConvergeArgs;
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::{optional, validate_values};
use crate::plot::{line_plot_svg, Marker, Plot, Series};

/// Runs the study, writes the files, returns the table.
pub fn run(args: &ConvergeArgs) -> Outcome {
    // Each N has its own domain: rows where the criterion finds no Hopf point say so.
    let (p2, r_t) = (args.p2.to_string(), args.rt.to_string());
    validate_values((&p2, &[args.p2]), (&r_t, &[args.rt]))?;
    let study = convergence_study(args.max_modes as usize, args.p2, args.rt)?;
    let points: Vec<(f64, f64)> = study
        .rows
        .iter()
        .filter_map(|r| r.row.hurwitz.map(|h| (r.row.modes as f64, h.p1_cr)))
        .collect();
    let convergence_svg = line_plot_svg(&Plot {
        title: &format!(
            "Flutter pressure against Galerkin modes (p2 = {}, R_T = {})",
            args.p2, args.rt
        ),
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
    .map_err(Failure::NoResult)?;
    let map = stability_map_svg(&study.map, args.p2)?;
    write_all(
        &args.out,
        &[
            ("converge.csv", csv(&study)),
            ("converge.svg", convergence_svg),
            ("stability_map.svg", map),
        ],
    )
    .map_err(Failure::Input)?;
    Ok(format!(
        "{}\nWrote {1}/converge.csv, {1}/converge.svg and {1}/stability_map.svg\n",
        table(&study, args),
        args.out.display()
    ))
}

fn table(study: &ConvergenceStudy, args: &ConvergeArgs) -> String {
    let mut out = format!(
        "Flutter point against the number of Galerkin modes (p2 = {}, R_T = {})\n\
         {:>3}  {:>14}  {:>12}  {:>12}  {:>14}  {:>13}  {:>12}  {:>12}\n",
        args.p2,
        args.rt,
        "N",
        "p1_cr",
        "omega",
        "eigen check",
        "change vs N-1",
        "vs largest N",
        "p1_div",
        "l1"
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
            optional(r.hurwitz.map(|p| p.p1_cr)),
            optional(r.hurwitz.map(|p| p.omega)),
            optional(r.hurwitz.and_then(|p| p.p1_div)),
            optional(r.eigen.map(|p| p.p1_cr)),
            optional(r.eigen.map(|p| p.omega)),
            optional(r.l1),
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
fn stability_map_svg(map: &StabilityMap, p2: f64) -> Result<String, Failure> {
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
    .map_err(Failure::NoResult)
}
