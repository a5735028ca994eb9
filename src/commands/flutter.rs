//! `hopf flutter`: the flutter point at given `p2`, `R_T`, a CSV map over ranges, or the
//! flutter speed of a physical panel from a TOML configuration.

use std::path::Path;

use hopf_eval::format_number;
use hopf_eval::HopfKind;
use hopf_panel::buckled::{buckled_branch, BuckledBranch, BuckledLoss};
use hopf_panel::config::{Analysis, ResolvedPanel};
use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::grid::sweep;
use hopf_panel::si_flutter::{PanelFlutter, PanelSolver};
use hopf_panel::{criterion_r_t_limit, FlutterPoint, FlutterSolver, Method};
use serde_json::json;

use crate::cli::{FlutterArgs, MethodArg, PointFormat};
use crate::commands::inputs::{echo, optional, validate_values};
use crate::commands::panel_config::LoadedConfig;
use crate::failure::{Failure, Outcome};
use crate::progress::progress_bar;
use crate::range::{parse_values, MAX_POINTS};

/// The CLI's method name as the solver's.
pub fn method(m: MethodArg) -> Method {
    match m {
        MethodArg::ClosedForm => Method::ClosedForm,
        MethodArg::Hurwitz => Method::Hurwitz,
        MethodArg::Eigen => Method::Eigen,
        MethodArg::EigenBrent => Method::EigenBrent,
        MethodArg::Bialternate => Method::Bialternate,
    }
}

/// Checks every value before any work: p2 > 0, R_T finite and, for two modes, below the
/// bound where the criterion stops applying.
fn validate(modes: usize, p2: (&str, &[f64]), r_t: (&str, &[f64])) -> Result<(), Failure> {
    validate_values(p2, r_t)?;
    if let Some(bound) = criterion_r_t_limit(modes) {
        if let Some(k) = r_t.1.iter().position(|&x| x >= bound) {
            return Err(Failure::input(format!(
                "{} is not allowed with 2 modes: R_T must be below 17 pi^2/5 (1 - 1e-9) = {bound:.10}, where \
                 a3 = p2 (17 pi^4 - 5 pi^2 R_T) turns non-positive and the criterion does not apply to the 2-mode flat panel",
                echo("--rt", r_t.0, r_t.1, k)
            )));
        }
    }
    Ok(())
}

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
    validate(args.modes as usize, (p2_text, &p2), (r_t_text, &r_t))?;
    if p2.len().saturating_mul(r_t.len()) > MAX_POINTS {
        return Err(Failure::input(format!(
            "--p2 and --rt give {} x {} = {} points, more than the {MAX_POINTS} allowed: use fewer points per range",
            p2.len(),
            r_t.len(),
            p2.len() as u128 * r_t.len() as u128
        )));
    }
    let m = method(args.method);
    let mut solver = FlutterSolver::new(m, args.modes as usize).map_err(Failure::input)?;
    if p2.len() == 1 && r_t.len() == 1 {
        let point = match solver.solve(p2[0], r_t[0]) {
            Ok(point) => point,
            Err(e) if r_t[0] > std::f64::consts::PI.powi(2) => {
                return buckled_only(args, m, p2[0], r_t[0], &e.to_string())
            }
            Err(e) => return Err(Failure::NoResult(e.to_string())),
        };
        let beyond = Beyond::at(args.modes as usize, p2[0], r_t[0], &point)?;
        return Ok(single(args, m, p2[0], r_t[0], point, &beyond));
    }
    let grid: Vec<(f64, f64)> = p2
        .iter()
        .flat_map(|&a| r_t.iter().map(move |&b| (a, b)))
        .collect();
    let bar = progress_bar(grid.len() as u64);
    let results = sweep(&solver, &grid, &|| bar.inc(1));
    bar.finish_and_clear();
    if results.iter().all(Result::is_err) {
        return Err(Failure::NoResult(format!(
            "no flutter point at any of the {} (p2, R_T) points",
            grid.len()
        )));
    }
    let mut csv = String::from("p2,R_T,p1_cr,omega,p1_div,status\n");
    for ((a, b), r) in grid.iter().zip(results) {
        csv += &match r {
            Ok(p) => format!(
                "{},{},{},{},{},{}\n",
                format_number(*a),
                format_number(*b),
                format_number(p.p1_cr),
                format_number(p.omega),
                optional(p.p1_div),
                if p.p1_div.is_some() {
                    "window"
                } else {
                    "flutter"
                }
            ),
            Err(_) => format!(
                "{},{},,,,no-flutter\n",
                format_number(*a),
                format_number(*b)
            ),
        };
    }
    Ok(csv)
}

/// The analysis `--matched` asks for.
pub fn analysis(matched: bool) -> Analysis {
    if matched {
        Analysis::Matched
    } else {
        Analysis::Unmatched
    }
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

fn panel_json(f: &PanelFlutter, panel: &ResolvedPanel, m: Method) -> String {
    let doc = json!({
        "U_cr": f.speed, "q_cr": f.dynamic_pressure, "p1_cr": f.p1_cr, "p2_cr": f.p2_cr,
        "R_T": f.r_t, "omega": f.omega, "frequency_hz": f.frequency_hz, "D": f.bending_stiffness,
        "mach": f.mach, "regime": if f.divergence.is_some() { "window" } else { "flutter" },
        "U_div": f.divergence.map(|d| d.speed), "mach_div": f.divergence.map(|d| d.mach),
        "analysis": analysis_name(f.analysis), "piston_theory": f.theory.name(),
        "modes": panel.modes, "method": m.name(),
    });
    format!(
        "{}\n",
        serde_json::to_string_pretty(&doc).expect("JSON values serialise")
    )
}

fn analysis_name(a: Analysis) -> &'static str {
    match a {
        Analysis::Unmatched => "unmatched",
        Analysis::Matched => "matched",
    }
}

fn panel_text(f: &PanelFlutter, panel: &ResolvedPanel, m: Method, path: &Path) -> String {
    let how = match f.analysis {
        Analysis::Unmatched => format!("unmatched: Mach {} fixed, flow speed varied", f.mach),
        Analysis::Matched => "matched: U = M a_inf, Mach number varied".to_string(),
    };
    let mut out = format!(
        "Flutter of the panel in {} ({} modes, {} piston theory, {how}; method {})\n",
        path.display(),
        panel.modes,
        f.theory.name(),
        m.name()
    );
    let rows = [
        ("U_cr", format!("{:.4} m/s", f.speed), "flutter speed"),
        ("mach", format!("{:.6}", f.mach), "Mach number at flutter"),
        (
            "q_cr",
            format!("{:.1} Pa", f.dynamic_pressure),
            "dynamic pressure rho_inf U^2 / 2",
        ),
        (
            "p1_cr",
            format!("{:.6}", f.p1_cr),
            "dimensionless aerodynamic pressure",
        ),
        (
            "p2_cr",
            format!("{:.6}", f.p2_cr),
            "dimensionless aerodynamic damping at U_cr",
        ),
        ("R_T", format!("{:.6}", f.r_t), "dimensionless thermal load"),
        (
            "omega",
            format!("{:.6}", f.omega),
            "dimensionless flutter frequency (per tau = t/T)",
        ),
        (
            "frequency",
            format!("{:.4} Hz", f.frequency_hz),
            "flutter frequency",
        ),
        (
            "D",
            format!("{:.4} N m", f.bending_stiffness),
            "bending stiffness E h^3 / (12 (1 - nu^2))",
        ),
    ];
    for (name, value, what) in rows {
        out += &format!("  {name:<10} = {value:<18} {what}\n");
    }
    if let Some(d) = f.divergence {
        out += &format!(
            "  The flat panel is buckled (statically unstable) below U_div = {:.4} m/s (Mach {:.6}, p1 = {:.6}):\n  \
             R_T > pi^2, so it is stable only in the window U_div < U < U_cr.\n",
            d.speed, d.mach, d.p1
        );
    }
    out
}

/// What a single flutter point says beyond the linear criterion: `l1` there, and the
/// buckled branch for `R_T > pi^2`.
struct Beyond {
    l1: f64,
    kind: HopfKind,
    buckled: Option<BuckledBranch>,
}

impl Beyond {
    fn at(modes: usize, p2: f64, r_t: f64, point: &FlutterPoint) -> Result<Beyond, Failure> {
        let failed = |e: hopf_panel::Error| Failure::NoResult(e.to_string());
        let d = PanelDynamics::of_modes(modes).map_err(failed)?;
        let f = d
            .flutter_normal_form(point.p1_cr, p2, r_t)
            .map_err(failed)?;
        let buckled = buckled_branch(&d, p2, r_t, 2.0 * point.p1_cr).map_err(failed)?;
        Ok(Beyond {
            l1: f.normal_form.l1,
            kind: HopfKind::of(&f.normal_form, f.alpha_prime),
            buckled,
        })
    }

    fn kind(&self) -> &'static str {
        self.kind.name()
    }

    fn buckled_json(&self) -> serde_json::Value {
        buckled_json(self.buckled.as_ref())
    }

    fn buckled_text(&self) -> String {
        buckled_text(self.buckled.as_ref())
    }
}

/// How far in p1 the buckled branch is followed when the flat panel has no flutter point to
/// scale it by (the branch ends near p1 = 110 for every N, at a fold or on the flat state).
const BUCKLED_P1_MAX: f64 = 1000.0;

/// `R_T > pi^2` without a flat flutter point: why, and the buckled branch (exit 0).
fn buckled_only(args: &FlutterArgs, m: Method, p2: f64, r_t: f64, reason: &str) -> Outcome {
    let failed = |e: hopf_panel::Error| Failure::NoResult(e.to_string());
    let d = PanelDynamics::of_modes(args.modes as usize).map_err(failed)?;
    let branch = buckled_branch(&d, p2, r_t, BUCKLED_P1_MAX).map_err(failed)?;
    Ok(match args.format {
        PointFormat::Json => {
            let doc = json!({
                "modes": args.modes, "p2": p2, "R_T": r_t,
                "p1_cr": null, "omega": null, "p1_div": null, "l1": null, "kind": null,
                "no_flutter": reason, "buckled": buckled_json(branch.as_ref()),
                "method": m.name(),
            });
            format!(
                "{}\n",
                serde_json::to_string_pretty(&doc).expect("JSON values serialise")
            )
        }
        PointFormat::Text => format!(
            "The flat {}-mode panel at p2 = {p2}, R_T = {r_t} (method: {}):\n  {reason}\n{}",
            args.modes,
            m.name(),
            buckled_text(branch.as_ref())
        ),
    })
}

/// The buckled branch in JSON (`null` for none).
fn buckled_json(branch: Option<&BuckledBranch>) -> serde_json::Value {
    let Some(b) = branch else {
        return serde_json::Value::Null;
    };
    let loss = match &b.loss {
        None => serde_json::Value::Null,
        Some(BuckledLoss::Hopf { p1, omega, l1 }) => {
            json!({"kind": "hopf", "p1": p1, "omega": omega, "l1": l1})
        }
        Some(BuckledLoss::Fold { p1 }) => json!({"kind": "fold", "p1": p1}),
        Some(BuckledLoss::MergesWithFlat { p1 }) => {
            json!({"kind": "merges_with_flat", "p1": p1})
        }
    };
    json!({
        "q_at_p1_0": b.points[0].q,
        "stable_at_p1_0": b.points[0].abscissa < 0.0,
        "continued_to_p1": b.points.last().map(|p| p.p1),
        "loss": loss,
    })
}

/// The buckled branch in words (nothing for none).
fn buckled_text(branch: Option<&BuckledBranch>) -> String {
    let Some(b) = branch else {
        return String::new();
    };
    let q = &b.points[0].q;
    let mut out = format!(
        "  Buckled equilibrium (R_T > pi^2): at p1 = 0, q1 = {:.10} (mode 1 alone; q1^2 = (R_T - pi^2)/(3 pi^2)), {}
",
        q[0],
        if b.points[0].abscissa < 0.0 { "stable" } else { "unstable" }
    );
    out += &match &b.loss {
        None => format!(
            "    continued in p1 without losing stability up to p1 = {:.6}
",
            b.points.last().map_or(0.0, |p| p.p1)
        ),
        Some(BuckledLoss::Hopf { p1, omega, l1 }) => format!(
            "    loses stability by a Hopf bifurcation of the buckled panel at p1 = {p1:.6}: omega = {omega:.6}, l1 = {l1:.6e} ({})
",
            if *l1 < 0.0 { "supercritical" } else { "subcritical" }
        ),
        Some(BuckledLoss::Fold { p1 }) => format!(
            "    ends at a fold (a real eigenvalue through zero; the branch turns back) at p1 = {p1:.6}
"
        ),
        Some(BuckledLoss::MergesWithFlat { p1 }) => format!(
            "    merges with the flat state at p1 = {p1:.6} (det K = 0 there)
"
        ),
    };
    out
}

fn single(
    args: &FlutterArgs,
    m: Method,
    p2: f64,
    r_t: f64,
    point: FlutterPoint,
    beyond: &Beyond,
) -> String {
    match args.format {
        PointFormat::Json => {
            let doc = json!({
                "modes": args.modes, "p2": p2, "R_T": r_t,
                "p1_cr": point.p1_cr, "omega": point.omega, "p1_div": point.p1_div,
                "l1": beyond.l1, "kind": beyond.kind(), "buckled": beyond.buckled_json(),
                "method": m.name(),
            });
            format!(
                "{}\n",
                serde_json::to_string_pretty(&doc).expect("JSON values serialise")
            )
        }
        PointFormat::Text => {
            let mut out = format!(
                "Flutter point of the {}-mode panel at p2 = {p2}, R_T = {r_t} (method: {})\n  \
                 p1_cr = {:.10}   (dimensionless aerodynamic pressure)\n  \
                 omega = {:.10}   (dimensionless frequency, per tau = t/T)\n",
                args.modes,
                m.name(),
                point.p1_cr,
                point.omega
            );
            if let Some(p1_div) = point.p1_div {
                out += &format!(
                    "  p1_div = {p1_div:.10}   (det A = 0: below it the flat panel diverges, i.e. is buckled)\n  \
                     The flat panel is stable only in the window p1_div < p1 < p1_cr.\n"
                );
            }
            out += &format!(
                "  l1 = {:.10e}   (first Lyapunov coefficient, Kuznetsov's normalisation: {})\n",
                beyond.l1,
                beyond.kind()
            );
            out + &beyond.buckled_text()
        }
    }
}
