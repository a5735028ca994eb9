//! The reports of the panel's limit cycles over a range of p1: a table in words, the JSON
//! document, `lco.csv` and `lco.svg`.

use hopf_eval::{format_number, format_optional};
use hopf_jobs::csv::write_rows;
use hopf_panel::lco::{LcoRow, LcoRun};

use crate::plot::{line_plot_svg, Marker, Plot, Series};
use crate::schema::panel::{LcoJson, LcoPointJson};
use crate::{to_json_text, Result};

/// The kind of a point whose integration failed.
const UNDECIDED: &str = "undecided";

/// The run of the `modes`-mode panel at `p2`, `r_t` as the JSON document.
pub fn json(run: &LcoRun, modes: usize, p2: f64, r_t: f64) -> String {
    to_json_text(&LcoJson {
        modes,
        p2,
        r_t,
        p1_cr: run.onset.as_ref().map(|o| o.p1_cr),
        points: run.rows.iter().map(point_json).collect(),
    })
}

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

/// The rows as `lco.csv`.
pub fn csv(rows: &[LcoRow]) -> String {
    let fields = |r: &LcoRow| match &r.motion {
        Ok(p) => [
            format_number(p.p1),
            p.kind.name().to_string(),
            format_number(p.amplitude),
            format_optional(r.predicted),
            format_number(p.peak_deflection),
            format_optional(p.period),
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

/// The run as a table in words.
pub fn text(run: &LcoRun, modes: usize, p2: f64, r_t: f64) -> String {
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

/// The amplitudes against p1 (simulated, and the normal form's near onset) as `lco.svg`.
pub fn svg(run: &LcoRun, modes: usize, p2: f64, r_t: f64) -> Result<String> {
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
}
