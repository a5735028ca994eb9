//! `hopf lco`: limit cycles of the nonlinear N-mode panel over a range of p1, with the normal
//! form's prediction near onset; `lco.csv` and `lco.svg` with `--out`.

use hopf_eval::format_number;
use hopf_jobs::csv::write_rows;
use hopf_panel::lco::{lco_run, LcoRow, LcoRun};
use hopf_panel::{Error, PointBound, Quantity};

use crate::cli::{LcoArgs, PointFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::{optional, validate_values};
use crate::plot::{line_plot_svg, Marker, Plot, Series};
use crate::progress::progress_bar;
use crate::range::parse_values;
use crate::schema::panel::{LcoJson, LcoPointJson};
use crate::schema::to_json_text;

/// Runs the sweep of p1.
pub fn run(args: &LcoArgs) -> Outcome {
    let p2 = single_value("--p2", &args.p2)?;
    let r_t = single_value("--rt", &args.rt)?;
    validate_values((&args.p2, &[p2]), (&args.rt, &[r_t]))?;
    let p1s = parse_values("--p1", &args.p1).map_err(Failure::Input)?;
    let modes = args.modes as usize;
    let bar = progress_bar(p1s.len() as u64);
    let run = lco_run(modes, p2, r_t, &p1s, args.max_steps, &|| bar.inc(1));
    bar.finish_and_clear();
    let run = run.map_err(|e| match e {
        Error::TooManyValues { count, max } => Failure::input(format!(
            "--p1 {} gives {count} values, more than the {max} hopf lco takes",
            args.p1
        )),
        Error::PointOutOfBounds {
            quantity: Quantity::P1,
            value,
            bound: PointBound::P1NotNegative,
            ..
        } => Failure::input(format!(
            "--p1 {}: the value {} is not allowed: p1 must be finite and not negative",
            args.p1,
            format_number(value)
        )),
        other => Failure::NoResult(other.to_string()),
    })?;
    let undecided = run.undecided();
    if let (true, Some(Err(reason))) = (
        undecided == run.rows.len(),
        run.rows.first().map(|r| &r.motion),
    ) {
        return Err(Failure::NoResult(format!(
            "no p1 value was decided: the integration failed at every one (at p1 = {}: \
             {reason}); --max-steps raises the budget of {} steps per chunk",
            format_number(run.rows[0].p1),
            args.max_steps
        )));
    }
    if undecided > 0 {
        crate::output::write_stderr(&format!(
            "hopf lco: {undecided} of {} p1 values are undecided (their integration failed; \
             their rows say why; --max-steps raises the budget of {} steps per chunk)\n",
            run.rows.len(),
            args.max_steps
        ));
    }
    if let Some(dir) = &args.out {
        let svg = plot(&run, modes, p2, r_t)?;
        write_all(dir, &[("lco.csv", csv(&run.rows)), ("lco.svg", svg)]).map_err(Failure::input)?;
    }
    Ok(match args.format {
        PointFormat::Json => to_json_text(&LcoJson {
            modes,
            p2,
            r_t,
            p1_cr: run.onset.as_ref().map(|o| o.p1_cr),
            points: run.rows.iter().map(point_json).collect(),
        }),
        PointFormat::Text => text(&run, modes, p2, r_t),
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

fn point_json(r: &LcoRow) -> LcoPointJson {
    match &r.motion {
        Ok(p) => LcoPointJson::Settled {
            p1: p.p1,
            kind: p.kind.name(),
            q1_amplitude: p.amplitude,
            normal_form_q1_amplitude: r.predicted,
            peak_deflection: p.peak_deflection,
            period: p.period,
            mean_q1: p.mean_q1,
        },
        Err(reason) => LcoPointJson::Undecided {
            p1: r.p1,
            kind: UNDECIDED,
            reason: reason.to_string(),
        },
    }
}

fn csv(rows: &[LcoRow]) -> String {
    let fields = |r: &LcoRow| match &r.motion {
        Ok(p) => [
            format_number(p.p1),
            p.kind.name().to_string(),
            format_number(p.amplitude),
            optional(r.predicted),
            format_number(p.peak_deflection),
            optional(p.period),
            format_number(p.mean_q1),
            String::new(),
        ],
        Err(reason) => [
            format_number(r.p1),
            UNDECIDED.to_string(),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
            reason.to_string(),
        ],
    };
    write_rows(
        Some(&[
            "p1",
            "kind",
            "q1_amplitude",
            "normal_form_q1_amplitude",
            "peak_w_at_0.75",
            "period",
            "mean_q1",
            "reason",
        ]),
        rows.iter().map(fields),
    )
}

fn text(run: &LcoRun, modes: usize, p2: f64, r_t: f64) -> String {
    let mut out = format!(
        "Motion of the {modes}-mode panel at p2 = {}, R_T = {} ({})\n{:>14}  {:>12}  {:>14}  {:>14}  {:>12}  {:>10}\n",
        format_number(p2),
        format_number(r_t),
        run.onset.as_ref().map_or("no flat flutter point".into(), |o| format!("flat flutter at p1_cr = {:.6}", o.p1_cr)),
        "p1",
        "kind",
        "q1 amplitude",
        "normal form",
        "peak w/h(.75)",
        "period"
    );
    for r in &run.rows {
        out += &match &r.motion {
            Ok(p) => format!(
                "{:>14.6}  {:>12}  {:>14.6e}  {:>14}  {:>12.6e}  {:>10}\n",
                p.p1,
                p.kind.name(),
                p.amplitude,
                r.predicted.map_or("—".into(), |a| format!("{a:.6e}")),
                p.peak_deflection,
                p.period.map_or("—".into(), |t| format!("{t:.6}"))
            ),
            Err(reason) => format!("{:>14.6}  {UNDECIDED:>12}  {reason}\n", r.p1),
        };
    }
    out
}

fn plot(run: &LcoRun, modes: usize, p2: f64, r_t: f64) -> Result<String, Failure> {
    let settled = || {
        run.rows
            .iter()
            .filter_map(|r| r.motion.as_ref().ok().map(|p| (r, p)))
    };
    let simulated = Series {
        name: "simulated q1 amplitude (half the range)".into(),
        points: settled().map(|(_, p)| (p.p1, p.amplitude)).collect(),
    };
    let mut series = vec![simulated];
    let curve: Vec<(f64, f64)> = settled()
        .filter_map(|(r, p)| r.predicted.map(|a| (p.p1, a)))
        .collect();
    if !curve.is_empty() {
        series.push(Series {
            name: "normal form 2|z||q_1| near onset".into(),
            points: curve,
        });
    }
    let marker = run.onset.as_ref().map(|o| Marker {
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
