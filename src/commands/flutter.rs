//! `hopf flutter`: the flutter point at given `p2`, `R_T`, a CSV map over ranges, or the
//! flutter speed of a physical panel from a TOML configuration.

use std::path::Path;

use hopf_panel::grid::flutter_grid;
use hopf_panel::point::analyse_point;
use hopf_panel::si_flutter::PanelSolver;
use hopf_report::flutter::{grid_csv, panel_json, panel_text, point_json, point_text};

use crate::cli::{FlutterArgs, PointFormat};
use crate::convert::{analysis, method};
use crate::failure::{Failure, Outcome};
use crate::inputs::validate_for_modes;
use crate::panel_config::LoadedConfig;
use crate::progress::progress_bar;
use crate::range::{parse_values, MAX_POINTS};

/// Solves at one point, sweeps a grid, or solves a configured panel.
pub fn run(args: &FlutterArgs) -> Outcome {
    if let Some(path) = &args.config {
        return run_config(args, path);
    }
    if args.matched {
        return Err(Failure::input(
            "--matched needs --config FILE: the matched analysis solves for the Mach number of a physical panel",
        ));
    }
    let (Some(p2), Some(r_t)) = (&args.p2, &args.rt) else {
        return Err(Failure::input("give --p2 and --rt, or --config FILE"));
    };
    let (p2_text, r_t_text) = (p2, r_t);
    let p2 = parse_values("--p2", p2_text).map_err(Failure::Input)?;
    let r_t = parse_values("--rt", r_t_text).map_err(Failure::Input)?;
    let modes = args.modes as usize;
    // One point gets the buckled branch even where the flat criterion does not apply.
    let one_point = p2.len() == 1 && r_t.len() == 1;
    validate_for_modes(
        (!one_point).then_some(modes),
        (p2_text, &p2),
        (r_t_text, &r_t),
    )?;
    if p2.len().saturating_mul(r_t.len()) > MAX_POINTS {
        return Err(Failure::input(format!(
            "--p2 and --rt give {} x {} = {} points, more than the {MAX_POINTS} allowed: use fewer points per range",
            p2.len(),
            r_t.len(),
            p2.len() as u128 * r_t.len() as u128
        )));
    }
    let m = method(args.method);
    if let ([p2], [r_t]) = (&p2[..], &r_t[..]) {
        let point = analyse_point(m, modes, *p2, *r_t)?;
        return Ok(match args.format {
            PointFormat::Json => point_json(args.modes, m, *p2, *r_t, &point),
            PointFormat::Text => point_text(args.modes, m, *p2, *r_t, &point),
        });
    }
    let bar = progress_bar((p2.len() * r_t.len()) as u64);
    let grid = flutter_grid(m, modes, &p2, &r_t, &|| bar.inc(1));
    bar.finish_and_clear();
    let grid = grid?;
    if grid.iter().all(|g| g.flutter.is_err()) {
        return Err(Failure::NoResult(format!(
            "no flutter point at any of the {} (p2, R_T) points",
            grid.len()
        )));
    }
    Ok(grid_csv(&grid))
}

/// `flutter --config`: the flutter speed of the configured panel.
fn run_config(args: &FlutterArgs, path: &Path) -> Outcome {
    let loaded = LoadedConfig::load(path)?;
    let config = loaded.table.config().map_err(|e| loaded.failure(e))?;
    let analysis = analysis(args.matched);
    let panel = config.resolve(analysis).map_err(|e| loaded.failure(e))?;
    let m = method(args.method);
    let mut solver = PanelSolver::new(m, panel.modes).map_err(|e| loaded.failure(e))?;
    let f = solver
        .solve(&panel, analysis)
        .map_err(|e| loaded.failure(e))?;
    Ok(match args.format {
        PointFormat::Json => panel_json(&f, &panel, m),
        PointFormat::Text => panel_text(&f, &panel, m, &loaded.path),
    })
}
