//! The reports of the panel's flutter: one point (text, JSON) with its buckled branch, a grid
//! of points (CSV), and the flutter speed of a configured physical panel (text, JSON).

use std::path::Path;

use hopf_eval::{format_number, format_optional};
use hopf_jobs::csv::write_rows;
use hopf_panel::buckled::{BuckledBranch, BuckledLoss};
use hopf_panel::config::{Analysis, ResolvedPanel};
use hopf_panel::grid::GridPoint;
use hopf_panel::point::{FlatFlutter, PointAnalysis, PointOutcome};
use hopf_panel::si_flutter::PanelFlutter;
use hopf_panel::Method;

use crate::schema::panel::{BuckledJson, FlutterPointJson, PanelFlutterJson};
use crate::to_json_text;

/// The flutter points of a grid as CSV, one row per `(p2, R_T)`, with the status of each.
pub fn grid_csv(grid: &[GridPoint]) -> String {
    let rows = grid.iter().map(|g| {
        let (a, b) = (format_number(g.p2), format_number(g.r_t));
        match &g.flutter {
            Ok(p) => [
                a,
                b,
                format_number(p.p1_cr),
                format_number(p.omega),
                format_optional(p.p1_div),
                if p.p1_div.is_some() {
                    "window"
                } else {
                    "flutter"
                }
                .to_string(),
            ],
            Err(_) => [
                a,
                b,
                String::new(),
                String::new(),
                String::new(),
                "no-flutter".to_string(),
            ],
        }
    });
    write_rows(
        Some(&["p2", "R_T", "p1_cr", "omega", "p1_div", "status"]),
        rows,
    )
}

/// The flutter speed `f` of the configured `panel` by method `m` as the JSON document.
pub fn panel_json(f: &PanelFlutter, panel: &ResolvedPanel, m: Method) -> String {
    to_json_text(&PanelFlutterJson {
        speed: f.speed,
        q_cr: f.dynamic_pressure,
        p1_cr: f.p1_cr,
        p2_cr: f.p2_cr,
        r_t: f.r_t,
        omega: f.omega,
        frequency_hz: f.frequency_hz,
        bending_stiffness: f.bending_stiffness,
        mach: f.mach,
        regime: if f.divergence.is_some() {
            "window"
        } else {
            "flutter"
        },
        divergence_speed: f.divergence.map(|d| d.speed),
        mach_div: f.divergence.map(|d| d.mach),
        analysis: analysis_name(f.analysis),
        piston_theory: f.theory.name(),
        modes: panel.modes,
        method: m.name(),
    })
}

fn analysis_name(a: Analysis) -> &'static str {
    match a {
        Analysis::Unmatched => "unmatched",
        Analysis::Matched => "matched",
    }
}

/// The flutter speed `f` of the `panel` configured in `path` by method `m`, in words.
pub fn panel_text(f: &PanelFlutter, panel: &ResolvedPanel, m: Method, path: &Path) -> String {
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

/// The buckled branch in words (nothing for none).
fn buckled_text(branch: Option<&BuckledBranch>) -> String {
    let Some(b) = branch else {
        return String::new();
    };
    let q = &b.points[0].q;
    let mut out = format!(
        "  Buckled equilibrium (R_T > pi^2): at p1 = 0, q1 = {:.10} (mode 1 alone; q1^2 = (R_T - pi^2)/(3 pi^2)), {}\n",
        q[0],
        if b.stable_at_zero() { "stable" } else { "unstable" }
    );
    out += &match &b.loss {
        None => format!(
            "    continued in p1 without losing stability up to p1 = {:.6}\n",
            b.points.last().map_or(0.0, |p| p.p1)
        ),
        Some(BuckledLoss::Hopf { p1, omega, l1, kind }) => format!(
            "    loses stability by a Hopf bifurcation of the buckled panel at p1 = {p1:.6}: omega = {omega:.6}, l1 = {l1:.6e} ({})\n",
            kind.name()
        ),
        Some(BuckledLoss::Fold { p1 }) => format!(
            "    ends at a fold (a real eigenvalue through zero; the branch turns back) at p1 = {p1:.6}\n"
        ),
        Some(BuckledLoss::MergesWithFlat { p1 }) => format!(
            "    merges with the flat state at p1 = {p1:.6} (det K = 0 there)\n"
        ),
    };
    out
}

/// The analysis of one point of the `modes`-mode panel by method `m` as the JSON document.
pub fn point_json(modes: u32, m: Method, p2: f64, r_t: f64, analysis: &PointAnalysis) -> String {
    let outcome = &analysis.outcome;
    let flat = match outcome {
        PointOutcome::Flutter(f) => Some(f),
        _ => None,
    };
    to_json_text(&FlutterPointJson {
        modes,
        p2,
        r_t,
        p1_cr: flat.map(|f| f.point.p1_cr),
        omega: flat.map(|f| f.point.omega),
        p1_div: flat.and_then(|f| f.point.p1_div),
        l1: flat.map(|f| f.l1),
        kind: flat.map(|f| f.kind.name()),
        no_flutter: match outcome {
            PointOutcome::BuckledOnly { no_flutter } => Some(no_flutter.to_string()),
            _ => None,
        },
        buckled: analysis.buckled.as_ref().map(BuckledJson::of),
        method: m.name(),
    })
}

/// The analysis of one point in words: its flutter point with `l1`, or why there is none, and
/// the buckled branch.
pub fn point_text(modes: u32, m: Method, p2: f64, r_t: f64, analysis: &PointAnalysis) -> String {
    let buckled = analysis.buckled.as_ref();
    match &analysis.outcome {
        PointOutcome::Flutter(f) => flutter_text(modes, m, p2, r_t, f) + &buckled_text(buckled),
        PointOutcome::BuckledOnly { no_flutter } => format!(
            "The flat {modes}-mode panel at p2 = {p2}, R_T = {r_t} (method: {}):\n  {no_flutter}\n{}",
            m.name(),
            buckled_text(buckled)
        ),
    }
}

/// The flat flutter point in words.
fn flutter_text(modes: u32, m: Method, p2: f64, r_t: f64, f: &FlatFlutter) -> String {
    let mut out = format!(
        "Flutter point of the {modes}-mode panel at p2 = {p2}, R_T = {r_t} (method: {})\n  \
         p1_cr = {:.10}   (dimensionless aerodynamic pressure)\n  \
         omega = {:.10}   (dimensionless frequency, per tau = t/T)\n",
        m.name(),
        f.point.p1_cr,
        f.point.omega
    );
    if let Some(p1_div) = f.point.p1_div {
        out += &format!(
            "  p1_div = {p1_div:.10}   (det A = 0: below it the flat panel diverges, i.e. is buckled)\n  \
             The flat panel is stable only in the window p1_div < p1 < p1_cr.\n"
        );
    }
    out + &format!(
        "  l1 = {:.10e}   (first Lyapunov coefficient, Kuznetsov's normalisation: {})\n",
        f.l1,
        f.kind.name()
    )
}
