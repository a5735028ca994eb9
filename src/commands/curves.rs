//! `hopf curves`: the heated panel's flutter (Hopf) and divergence (fold) curves with their
//! codimension-2 points in the (R_T, p1) plane at one p2, or the (p1, p2) plane at one R_T.
//! The panel is written as a model (`hopf_panel::panel_as_model`) and the work is
//! `hopf_model::hopf_curves_within`'s, as for `hopf model FILE --curve`; this module reads the
//! flags, words the errors that concern them, and renders.

use hopf_model::{CurveRequest, Error as ModelError};

use crate::cli::{CurvesArgs, PointFormat};
use crate::failure::{Failure, Outcome};
use crate::files::curve_outcome;
use crate::panel_curves::panel_diagram;
use crate::range::{parse_values, shown};

/// The plane of the diagram: the two axes as `(option, parameter, text)` and the fixed value.
struct Plane<'a> {
    axes: [(&'static str, &'static str, &'a str); 2],
    fixed: (&'static str, f64),
}

/// Which of `--p2` and `--rt` is the one number.
fn plane(args: &CurvesArgs) -> Result<Plane<'_>, Failure> {
    let is_range = |text: &str| text.contains(':');
    let fixed = |option: &str, text: &str| -> Result<f64, Failure> {
        match parse_values(option, text).map_err(Failure::Input)?[..] {
            [v] => Ok(v),
            _ => Err(Failure::input(format!(
                "{option} {:?}: the fixed parameter is one number",
                shown(text)
            ))),
        }
    };
    if !is_range(&args.p1) {
        return Err(Failure::input(format!(
            "--p1 {:?}: p1 is an axis of both planes; give a range LO:HI, e.g. 0:400",
            shown(&args.p1)
        )));
    }
    let p1 = ("--p1", "p1", args.p1.as_str());
    match (is_range(&args.rt), is_range(&args.p2)) {
        (true, false) => Ok(Plane {
            axes: [("--rt", "R_T", args.rt.as_str()), p1],
            fixed: ("p2", fixed("--p2", &args.p2)?),
        }),
        (false, true) => Ok(Plane {
            axes: [p1, ("--p2", "p2", args.p2.as_str())],
            fixed: ("R_T", fixed("--rt", &args.rt)?),
        }),
        _ => Err(Failure::input(format!(
            "--p2 {:?} --rt {:?}: exactly one of them is a number (the fixed parameter) and the other a range LO:HI",
            shown(&args.p2),
            shown(&args.rt)
        ))),
    }
}

/// `LO:HI` of `option`, finite with `LO < HI`.
fn range(option: &str, text: &str) -> Result<[f64; 2], Failure> {
    let refused = || {
        Failure::input(format!(
            "{option} {:?}: give a range LO:HI of finite numbers with LO < HI, e.g. 0:60",
            shown(text)
        ))
    };
    let (lo, hi) = text.split_once(':').ok_or_else(refused)?;
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    match (number(lo), number(hi)) {
        (Some(lo), Some(hi)) if lo < hi => Ok([lo, hi]),
        _ => Err(refused()),
    }
}

/// 7 and 8 modes: the Bogdanov-Takens points where the stable window closes, exactly
/// (`hopf_panel::window_end`), in the (R_T, p1) plane.
fn window_end(args: &CurvesArgs, plane: &Plane) -> Outcome {
    use hopf_report::window_end::{window_end_json, window_end_text, WindowBox};
    let modes = args.modes;
    if plane.fixed.0 != "p2" {
        return Err(Failure::input(format!(
            "--rt {:?}: at {modes} modes only the window's end in the (R_T, p1) plane is computed; give --rt LO:HI and --p2 one number",
            shown(&args.rt)
        )));
    }
    if args.out.is_some() {
        return Err(Failure::input(format!(
            "--out: at {modes} modes no curve is traced (the window's end is printed on stdout); drop --out"
        )));
    }
    let window = WindowBox {
        modes: modes as usize,
        p2: plane.fixed.1,
        r_t: range("--rt", &args.rt)?,
        p1: range("--p1", &args.p1)?,
    };
    let points = crate::panel_curves::panel_window_end(&window, &args.p2)?;
    Ok(if args.format == PointFormat::Json {
        window_end_json(&points, &window)
    } else {
        window_end_text(
            &points,
            &window,
            &format!("at {modes} modes the f64 tracer of the curves loses the flutter curve (docs/panel-beyond-hopf.md), so none is traced; the points are exact"),
        )
    })
}

/// Runs the subcommand.
pub fn run(args: &CurvesArgs) -> Outcome {
    let plane = plane(args)?;
    if args.modes as usize > hopf_panel::window_end::MAX_TRACED_MODES {
        return window_end(args, &plane);
    }
    let [x, y] = plane.axes.map(|(_, name, text)| format!("{name}={text}"));
    let assignments = [format!("{}={}", plane.fixed.0, plane.fixed.1)];
    let request = CurveRequest {
        x: &x,
        y: &y,
        assignments: &assignments,
        max_terms: args.max_terms as f64,
        axis_place: "the panel's parameters",
        assignment_place: "the panel's parameters",
    };
    let diagram = panel_diagram(args.modes as usize, &request, |e, name| match &e {
        ModelError::BadBox { text, .. } => {
            let (option, _, typed) = plane
                .axes
                .into_iter()
                .find(|(_, axis, t)| *text == format!("{axis}={t}"))
                .unwrap_or(plane.axes[0]);
            Failure::input(format!("{option} {:?}: {e}", shown(typed)))
        }
        _ => Failure::from_budgeted_error(name, &e),
    })?;
    curve_outcome(
        &diagram,
        &format!("heated panel, {} modes", args.modes),
        args.format == PointFormat::Json,
        args.out.as_deref(),
    )
}
