//! `hopf converge`: flutter pressure and frequency for N = 1..M Galerkin modes (Hurwitz route,
//! cross-checked by eigenvalues), as a table, a CSV and SVG plots (convergence, stability map).

use hopf_panel::convergence::{convergence, flutter_boundary, ConvergenceRow};
use hopf_panel::criterion_r_t_bound;

use crate::cli::ConvergeArgs;
use crate::commands::inputs::{optional, validate_values};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::plot::{line_plot_svg, Marker, Plot, Series};

/// Mode counts of the stability map.
const MAP_MODES: [usize; 3] = [2, 4, 6];
/// Points of the stability map in R_T.
const MAP_POINTS: usize = 61;

/// Runs the study, writes the files, returns the table.
pub fn run(args: &ConvergeArgs) -> Outcome {
    // Each N has its own domain: rows where the criterion finds no Hopf point say so.
    let (p2, r_t) = (args.p2.to_string(), args.rt.to_string());
    validate_values((&p2, &[args.p2]), (&r_t, &[args.rt]))?;
    let m = args.max_modes as usize;
    let quiet = |_: usize| {};
    let rows = convergence(m, args.p2, args.rt, &quiet).map_err(Failure::input)?;
    if rows.iter().all(|r| r.hurwitz.is_none()) {
        return Err(Failure::NoResult(format!(
            "no flutter point for any N from 1 to {m} at p2 = {}, R_T = {}",
            args.p2, args.rt
        )));
    }
    let reference = rows.last().and_then(|r| r.hurwitz).map(|p| p.p1_cr);
    let table = table(&rows, reference, args);
    let csv = csv(&rows);
    let points: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.hurwitz.map(|h| (r.modes as f64, h.p1_cr)))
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
    let map = stability_map(args.p2)?;
    write_all(
        &args.out,
        &[
            ("converge.csv", csv),
            ("converge.svg", convergence_svg),
            ("stability_map.svg", map),
        ],
    )
    .map_err(Failure::Input)?;
    Ok(format!(
        "{table}\nWrote {0}/converge.csv, {0}/converge.svg and {0}/stability_map.svg\n",
        args.out.display()
    ))
}

fn table(rows: &[ConvergenceRow], reference: Option<f64>, args: &ConvergeArgs) -> String {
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
    let mut previous: Option<f64> = None;
    for r in rows {
        let Some(h) = r.hurwitz else {
            out += &format!("{:>3}  {:>14}\n", r.modes, "no flutter");
            previous = None;
            continue;
        };
        let change = previous.map_or("—".into(), |p| format!("{:+.3e}", h.p1_cr / p - 1.0));
        let error = reference.map_or("—".into(), |p| {
            format!("{:+.3} %", 100.0 * (h.p1_cr / p - 1.0))
        });
        let check = r.cross_check().map_or("—".into(), |c| format!("{c:.1e}"));
        let p1_div = h.p1_div.map_or("—".into(), |p| format!("{p:.6}"));
        let l1 = r.l1.map_or("—".into(), |l| format!("{l:.5e}"));
        out += &format!(
            "{:>3}  {:>14.6}  {:>12.6}  {:>12}  {:>14}  {:>13}  {:>12}  {:>12}\n",
            r.modes, h.p1_cr, h.omega, check, change, error, p1_div, l1
        );
        previous = Some(h.p1_cr);
    }
    if let (Some(two), Some(best)) = (
        rows.iter().find(|r| r.modes == 2).and_then(|r| r.hurwitz),
        reference,
    ) {
        out += &format!(
            "Two modes underestimate the flutter pressure by {:.2} % against N = {}.\n",
            100.0 * (1.0 - two.p1_cr / best),
            rows.len()
        );
    }
    out
}

fn csv(rows: &[ConvergenceRow]) -> String {
    let mut out = String::from("modes,p1_cr,omega,p1_div,p1_cr_eigen,omega_eigen,l1\n");
    for r in rows {
        out += &format!(
            "{},{},{},{},{},{},{}\n",
            r.modes,
            optional(r.hurwitz.map(|p| p.p1_cr)),
            optional(r.hurwitz.map(|p| p.omega)),
            optional(r.hurwitz.and_then(|p| p.p1_div)),
            optional(r.eigen.map(|p| p.p1_cr)),
            optional(r.eigen.map(|p| p.omega)),
            optional(r.l1)
        );
    }
    out
}

/// p1_cr(R_T) for N = 2, 4, 6 with the buckling line R_T = pi^2.
fn stability_map(p2: f64) -> Result<String, Failure> {
    let limit = criterion_r_t_bound(2).expect("the 2-mode bound");
    let r_t: Vec<f64> = (0..MAP_POINTS)
        .map(|k| 0.98 * limit * k as f64 / (MAP_POINTS - 1) as f64)
        .collect();
    let mut series = Vec::new();
    for modes in MAP_MODES {
        let boundary = flutter_boundary(modes, p2, &r_t).map_err(Failure::input)?;
        let points = r_t
            .iter()
            .zip(boundary)
            .filter_map(|(&r, p)| p.map(|p| (r, p)))
            .collect();
        series.push(Series {
            name: format!("N = {modes}"),
            points,
        });
    }
    let pi2 = std::f64::consts::PI.powi(2);
    line_plot_svg(&Plot {
        title: &format!("Flutter boundary p1_cr(R_T), p2 = {p2}: stable below each line"),
        x_label: "R_T (thermal load, dimensionless)",
        y_label: "p1_cr (dimensionless)",
        integer_x: false,
        series: &series,
        marker: Some(&Marker {
            x: pi2,
            label: "R_T = pi^2: buckled flat panel to the right at low p1".into(),
        }),
        shades: &[],
    })
    .map_err(Failure::NoResult)
}
