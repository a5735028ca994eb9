//! `hopf lco`: limit cycles of the nonlinear N-mode panel over a range of p1, with the normal
//! form's prediction near onset; `lco.csv` and `lco.svg` with `--out`.

use hopf_eval::format_number;
use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::lco::{lco_sweep, LcoPoint, Onset};
use hopf_panel::{FlutterSolver, Method};
use serde_json::json;

use super::inputs::{optional, validate_values};
use crate::cli::{LcoArgs, PointFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::plot::{line_plot_svg, Marker, Plot, Series};
use crate::progress::progress_bar;
use crate::range::parse_values;

/// The most p1 values one run takes (each is a long integration).
const MAX_P1_VALUES: usize = 10_000;

/// Runs the sweep of p1.
pub fn run(args: &LcoArgs) -> Outcome {
    let p2 = single_value("--p2", &args.p2)?;
    let r_t = single_value("--rt", &args.rt)?;
    validate_values((&args.p2, &[p2]), (&args.rt, &[r_t]))?;
    let p1s = parse_values("--p1", &args.p1).map_err(Failure::Input)?;
    if p1s.len() > MAX_P1_VALUES {
        return Err(Failure::input(format!(
            "--p1 {} gives {} values, more than the {MAX_P1_VALUES} hopf lco takes",
            args.p1,
            p1s.len()
        )));
    }
    if let Some(bad) = p1s.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(Failure::input(format!(
            "--p1 {}: the value {} is not allowed: p1 must be finite and not negative",
            args.p1,
            format_number(*bad)
        )));
    }
    let modes = args.modes as usize;
    let failed = |e: hopf_panel::Error| Failure::NoResult(e.to_string());
    let d = PanelDynamics::of_modes(modes).map_err(failed)?;
    let onset = FlutterSolver::new(Method::Hurwitz, modes)
        .map_err(failed)?
        .solve(p2, r_t)
        .ok()
        .and_then(|f| {
            Some(Onset {
                p1_cr: f.p1_cr,
                form: d.flutter_normal_form(f.p1_cr, p2, r_t).ok()?,
            })
        });
    let bar = progress_bar(p1s.len() as u64);
    let outcomes = lco_sweep(&d, p2, r_t, &p1s, args.max_steps, &|| bar.inc(1)).map_err(failed);
    bar.finish_and_clear();
    let rows: Vec<Row> = p1s
        .iter()
        .zip(outcomes?)
        .map(|(&p1, o)| Row {
            p1,
            motion: o.map_err(|e| e.to_string()),
        })
        .collect();
    let undecided = rows.iter().filter(|r| r.motion.is_err()).count();
    if let (true, Some(Err(reason))) = (undecided == rows.len(), rows.first().map(|r| &r.motion)) {
        return Err(Failure::NoResult(format!(
            "no p1 value was decided: the integration failed at every one (at p1 = {}: \
             {reason}); --max-steps raises the budget of {} steps per chunk",
            format_number(rows[0].p1),
            args.max_steps
        )));
    }
    if undecided > 0 {
        crate::output::write_stderr(&format!(
            "hopf lco: {undecided} of {} p1 values are undecided (their integration failed; \
             their rows say why; --max-steps raises the budget of {} steps per chunk)\n",
            rows.len(),
            args.max_steps
        ));
    }
    let points: Vec<&LcoPoint> = rows.iter().filter_map(|r| r.motion.as_ref().ok()).collect();
    let near = |p: &LcoPoint| {
        onset
            .as_ref()
            .filter(|o| p.p1 > o.p1_cr && p.p1 <= 1.1 * o.p1_cr)
            .and_then(|o| o.predicted(p.p1))
    };
    let csv = csv(&rows, &near);
    if let Some(dir) = &args.out {
        let svg = plot(&points, onset.as_ref(), modes, p2, r_t)?;
        write_all(dir, &[("lco.csv", csv.clone()), ("lco.svg", svg)]).map_err(Failure::input)?;
    }
    Ok(match args.format {
        PointFormat::Json => {
            let rows: Vec<serde_json::Value> = rows
                .iter()
                .map(|r| match &r.motion {
                    Ok(p) => json!({
                        "p1": p.p1, "kind": p.kind.name(), "q1_amplitude": p.amplitude,
                        "normal_form_q1_amplitude": near(p), "peak_w_at_0.75": p.peak_deflection,
                        "period": p.period, "mean_q1": p.mean_q1,
                    }),
                    Err(reason) => json!({"p1": r.p1, "kind": UNDECIDED, "reason": reason}),
                })
                .collect();
            let doc = json!({
                "modes": modes, "p2": p2, "R_T": r_t, "p1_cr": onset.as_ref().map(|o| o.p1_cr), "points": rows,
            });
            serde_json::to_string_pretty(&doc).expect("serialises") + "\n"
        }
        PointFormat::Text => text(&rows, onset.as_ref(), &near, modes, p2, r_t),
    })
}

fn single_value(option: &str, text: &str) -> Result<f64, Failure> {
    let v = parse_values(option, text).map_err(Failure::Input)?;
    match v[..] {
        [x] => Ok(x),
        _ => Err(Failure::input(format!(
            "{option} {text}: hopf lco takes one value here (a range is for --p1)"
        ))),
    }
}

/// The kind of a point whose integration failed.
const UNDECIDED: &str = "undecided";

/// One p1 value and its settled motion, or why its integration failed.
struct Row {
    p1: f64,
    motion: Result<LcoPoint, String>,
}

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

fn csv(rows: &[Row], near: &dyn Fn(&LcoPoint) -> Option<f64>) -> String {
    let mut s = String::from(
        "p1,kind,q1_amplitude,normal_form_q1_amplitude,peak_w_at_0.75,period,mean_q1,reason\n",
    );
    for r in rows {
        s += &match &r.motion {
            Ok(p) => format!(
                "{},{},{},{},{},{},{},\n",
                format_number(p.p1),
                p.kind.name(),
                format_number(p.amplitude),
                optional(near(p)),
                format_number(p.peak_deflection),
                optional(p.period),
                format_number(p.mean_q1)
            ),
            Err(reason) => format!(
                "{},{UNDECIDED},,,,,,{}\n",
                format_number(r.p1),
                csv_field(reason)
            ),
        };
    }
    s
}

fn text(
    rows: &[Row],
    onset: Option<&Onset>,
    near: &dyn Fn(&LcoPoint) -> Option<f64>,
    modes: usize,
    p2: f64,
    r_t: f64,
) -> String {
    let mut out = format!(
        "Motion of the {modes}-mode panel at p2 = {}, R_T = {} ({})\n{:>14}  {:>12}  {:>14}  {:>14}  {:>12}  {:>10}\n",
        format_number(p2),
        format_number(r_t),
        onset.map_or("no flat flutter point".into(), |o| format!("flat flutter at p1_cr = {:.6}", o.p1_cr)),
        "p1",
        "kind",
        "q1 amplitude",
        "normal form",
        "peak w/h(.75)",
        "period"
    );
    for r in rows {
        out += &match &r.motion {
            Ok(p) => format!(
                "{:>14.6}  {:>12}  {:>14.6e}  {:>14}  {:>12.6e}  {:>10}\n",
                p.p1,
                p.kind.name(),
                p.amplitude,
                near(p).map_or("—".into(), |a| format!("{a:.6e}")),
                p.peak_deflection,
                p.period.map_or("—".into(), |t| format!("{t:.6}"))
            ),
            Err(reason) => format!("{:>14.6}  {UNDECIDED:>12}  {reason}\n", r.p1),
        };
    }
    out
}

fn plot(
    points: &[&LcoPoint],
    onset: Option<&Onset>,
    modes: usize,
    p2: f64,
    r_t: f64,
) -> Result<String, Failure> {
    let simulated = Series {
        name: "simulated q1 amplitude (half the range)".into(),
        points: points.iter().map(|p| (p.p1, p.amplitude)).collect(),
    };
    let mut series = vec![simulated];
    if let Some(o) = onset {
        let curve: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.p1 > o.p1_cr && p.p1 <= 1.1 * o.p1_cr)
            .filter_map(|p| o.predicted(p.p1).map(|a| (p.p1, a)))
            .collect();
        if !curve.is_empty() {
            series.push(Series {
                name: "normal form 2|z||q_1| near onset".into(),
                points: curve,
            });
        }
    }
    let marker = onset.map(|o| Marker {
        x: o.p1_cr,
        label: format!("flat flutter p1_cr = {:.3}", o.p1_cr),
    });
    line_plot_svg(&Plot {
        title: &format!(
            "Limit cycles, {modes} modes, p2 = {}, R_T = {}",
            format_number(p2),
            format_number(r_t)
        ),
        x_label: "p1 (dimensionless aerodynamic pressure)",
        y_label: "q1 amplitude",
        integer_x: false,
        series: &series,
        marker: marker.as_ref(),
        shades: &[],
    })
    .map_err(Failure::NoResult)
}
