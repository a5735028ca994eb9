//! `hopf lco`: limit cycles of the nonlinear N-mode panel over a range of p1, with the normal
//! form's prediction near onset; `lco.csv` and `lco.svg` with `--out`.

use hopf_eval::format_number;
use hopf_panel::lco::lco_run;
use hopf_panel::{Error, Quantity};
use hopf_report::lco;

use crate::cli::{LcoArgs, PointFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::validate_values;
use crate::progress::progress_bar;
use crate::range::parse_values;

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
            bound,
            ..
        } => Failure::input(format!(
            "--p1 {}: the value {}{bound}",
            args.p1,
            format_number(value)
        )),
        other => Failure::from(other),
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
        let svg = lco::svg(&run, modes, p2, r_t)?;
        let files = [("lco.csv", lco::csv(&run.rows)), ("lco.svg", svg)];
        write_all(dir, &files).map_err(Failure::input)?;
    }
    Ok(match args.format {
        PointFormat::Json => lco::json(&run, modes, p2, r_t),
        PointFormat::Text => lco::text(&run, modes, p2, r_t),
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
