//! `hopf model FILE`: a user's ODE model. The exact analysis at its equilibrium (default),
//! every Hopf point along a parameter with alpha, l1 and an optional simulation (`--hopf`), or a
//! two-parameter stability map (`--map` twice). The work is `hopf-model`'s; this module reads
//! the flags, words the errors that concern them, and renders.

use std::time::Instant;

use hopf_eval::{format_number, MapAxis};
use hopf_jobs::Shard;
use hopf_model::{
    find_hopf_points, parse_axis, Error as ModelError, HopfQuery, HopfReport, MapPlan, MapPoint,
    MapRequest, Model, ModelAnalysis, PointStatus, StabilityMap,
};

use super::inputs::read_model_file;
use super::symbolic_report::{json_value, render};
use crate::cli::{ModelArgs, SymbolicFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::map_plot::map_svg;
use crate::progress::progress_bar;
use crate::range::shown;
use crate::schema::model::{
    HopfPointJson, HopfPointsJson, ModelAnalysisJson, SimulationJson, StateValues,
};
use crate::shard::parse_shard;
use crate::shard_legacy::{
    first_difference, read_shard_text, read_shards, shard_file, sidecar_file,
};

/// Runs the subcommand.
pub fn run(args: &ModelArgs) -> Outcome {
    let (name, model) = read_model_file(&args.file)?;
    if let Some(parameter) = &args.hopf {
        return hopf(args, &name, &model, parameter);
    }
    if !args.map.is_empty() {
        return map(args, &name, &model);
    }
    if args.merge {
        return merge(args, &name, &model);
    }
    if args.out.is_some() {
        return Err(Failure::input(
            "--out names the directory of a map; use it with --map or --merge",
        ));
    }
    if !args.set.is_empty() {
        return Err(Failure::input(
            "--set gives values to the numeric commands; use it with --hopf or --map",
        ));
    }
    let analysis = model
        .analyse(args.max_terms as f64)
        .map_err(|e| failure(&name, e))?;
    Ok(report(&name, &model, &analysis, args.format))
}

/// A model error as this command words it: the options it concerns named as typed, everything
/// else after the file's name, by its kind.
fn failure(name: &str, e: ModelError) -> Failure {
    match &e {
        ModelError::NotAnAssignment { item } => {
            Failure::input(format!("--set {}: {e}", shown(item)))
        }
        ModelError::NotFinite { item, value } => Failure::input(format!(
            "--set {}: the value {} is not a finite number",
            shown(item),
            shown(value)
        )),
        ModelError::NoValue { parameter } => Failure::input(format!(
            "{e}; give it in [values] or with --set {parameter}=VALUE"
        )),
        ModelError::UnknownParameter { .. } => Failure::input(e),
        ModelError::BadRange { lo, hi } => Failure::input(format!(
            "--from {} --to {}: {e}",
            format_number(*lo),
            format_number(*hi)
        )),
        ModelError::BadAxis { text, .. } => Failure::input(format!("--map {}: {e}", shown(text))),
        ModelError::SameAxes { parameter } => {
            Failure::input(format!("--map names {parameter} twice; {e}"))
        }
        ModelError::TooManyPoints { .. } => Failure::input(format!("--map {e}")),
        _ => Failure::from_budgeted_error(name, &e),
    }
}

/// The sentence on the cleared denominator `D`.
fn cleared_note(analysis: &ModelAnalysis) -> String {
    match analysis.linearisation.cleared_denominator() {
        None => {
            "The Jacobian has no denominator: the quantities below are those of J itself.".into()
        }
        Some(d) => format!(
            "Denominators cleared: the quantities below are those of D*J with D = {d}, polynomials; \
             a_k(D*J) = D^k a_k(J) and Delta_k(D*J) = D^(k(k+1)/2) Delta_k(J), so where D > 0 they \
             have the signs of J's and the same zeros."
        ),
    }
}

fn report(name: &str, model: &Model, analysis: &ModelAnalysis, format: SymbolicFormat) -> String {
    let variables = analysis.linearisation.cleared.vars().names().to_vec();
    let title = format!(
        "Exact analysis of the model \"{}\" ({name}) at its equilibrium",
        model.name
    );
    let assumed: Vec<String> = analysis
        .assumptions(model)
        .iter()
        .map(ToString::to_string)
        .collect();
    match format {
        SymbolicFormat::Json => {
            let doc = ModelAnalysisJson {
                hurwitz: json_value(&analysis.hurwitz, &variables),
                model: model.name.clone(),
                states: model.states.clone(),
                parameters: model.parameters.clone(),
                jacobian: analysis.linearisation.jacobian_sympy(),
                denominator: analysis.linearisation.denominator.to_sympy(),
                assumptions: assumed,
            };
            pretty_json(&doc)
        }
        SymbolicFormat::Text => {
            let mut out = format!("{title}\nStates: {}\n", model.states.join(", "));
            if let Ok(e) = model.exact_equilibrium() {
                let items: Vec<String> = model
                    .states
                    .iter()
                    .zip(e)
                    .map(|(s, v)| format!("{s} = {v}"))
                    .collect();
                out += &format!("Equilibrium: {}\n", items.join(", "));
            }
            out += "\nJacobian J at the equilibrium (row i: d f_i / d x_j):\n";
            for row in &analysis.linearisation.jacobian {
                let entries: Vec<String> = row.iter().map(ToString::to_string).collect();
                out += &format!("  [ {} ]\n", entries.join(" | "));
            }
            out += &format!("\n{}\n", cleared_note(analysis));
            if !assumed.is_empty() {
                out += &format!("Assumed: {}.\n", assumed.join("; "));
            }
            out += "\n";
            out + &render(
                &analysis.hurwitz,
                &variables,
                "Characteristic polynomial and Hurwitz minors",
                format,
            )
        }
        SymbolicFormat::Latex => {
            let rows: Vec<String> = analysis
                .linearisation
                .jacobian
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|e| match e.as_polynomial() {
                            Some(p) => p.to_latex(),
                            None => format!(
                                "\\frac{{{}}}{{{}}}",
                                e.numerator().to_latex(),
                                e.denominator().to_latex()
                            ),
                        })
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            let mut out = format!(
                "% {title}\n\\[ J = \\begin{{pmatrix}} {} \\end{{pmatrix}} \\]\n% {}\n",
                rows.join(" \\\\ "),
                cleared_note(analysis)
            );
            if !assumed.is_empty() {
                out += &format!("% Assumed: {}.\n", assumed.join("; "));
            }
            out + &render(&analysis.hurwitz, &variables, &title, format)
        }
    }
}

/// `doc` as pretty JSON with a final newline.
fn pretty_json(doc: &impl serde::Serialize) -> String {
    let mut s = serde_json::to_string_pretty(doc).expect("plain values serialise");
    s.push('\n');
    s
}

fn others_text(model: &Model, values: &[f64], except: &[usize]) -> String {
    let items: Vec<String> = model
        .parameters
        .iter()
        .zip(values)
        .enumerate()
        .filter(|(k, _)| !except.contains(k))
        .map(|(_, (p, v))| format!("{p} = {}", format_number(*v)))
        .collect();
    if items.is_empty() {
        String::new()
    } else {
        format!(", with {}", items.join(", "))
    }
}

fn hopf(args: &ModelArgs, name: &str, model: &Model, parameter: &str) -> Outcome {
    let k = model
        .parameter_index(parameter, "--hopf")
        .map_err(|e| Failure::from_error(name, &e))?;
    let values = model
        .parameter_values(&args.set, "--set", &[k])
        .map_err(|e| failure(name, e))?;
    let mut query = HopfQuery::new(k, values.clone());
    query.range = (
        args.from.unwrap_or(query.range.0),
        args.to.unwrap_or(query.range.1),
    );
    query.simulate = args.simulate;
    query.max_terms = args.max_terms as f64;
    let found = find_hopf_points(model, &query).map_err(|e| failure(name, e))?;
    let (lo, hi) = query.range;
    let context = format!(
        "{parameter} in ({}, {}){}",
        format_number(lo),
        format_number(hi),
        others_text(model, &values, &[k])
    );
    if found.is_empty() {
        return Err(Failure::NoResult(format!(
            "{name}: no Hopf point of \"{}\" for {context}",
            model.name
        )));
    }
    Ok(match args.format {
        SymbolicFormat::Json => hopf_json(model, parameter, &found),
        _ => hopf_text(model, parameter, &context, &found),
    })
}

fn hopf_json(model: &Model, parameter: &str, found: &[HopfReport]) -> String {
    let points = found
        .iter()
        .map(|HopfReport { point: p, onset }| HopfPointJson {
            parameter: parameter.to_string(),
            value: p.value,
            omega: p.omega,
            alpha: p.alpha,
            l1: p.normal_form.l1,
            kind: p.kind.name(),
            equilibrium: StateValues(
                model
                    .states
                    .iter()
                    .cloned()
                    .zip(p.equilibrium.iter().copied())
                    .collect(),
            ),
            c1: [p.normal_form.c1.re, p.normal_form.c1.im],
            eigenvalue: [p.eigenvalue.re, p.eigenvalue.im],
            simulation: onset.as_ref().map(|c| match c {
                Ok(c) => SimulationJson::Done {
                    value: c.value,
                    state: model.states[c.state].clone(),
                    predicted_amplitude: c.predicted,
                    simulated_amplitude: c.simulated,
                    settled: c.settled,
                },
                Err(e) => SimulationJson::Failed {
                    error: e.to_string(),
                },
            }),
        })
        .collect();
    pretty_json(&HopfPointsJson { points })
}

fn hopf_text(model: &Model, parameter: &str, context: &str, found: &[HopfReport]) -> String {
    let mut out = format!(
        "Hopf points of \"{}\" along {context} (Liu's criterion on Delta_(n-1), checked against the eigenvalues):\n",
        model.name
    );
    for HopfReport { point: p, onset } in found {
        let equilibrium: Vec<String> = model
            .states
            .iter()
            .zip(&p.equilibrium)
            .map(|(s, v)| format!("{s} = {}", format_number(*v)))
            .collect();
        out += &format!(
            "  {parameter} = {}: omega = {}, alpha = d Re(lambda)/d {parameter} = {}, l1 = {} ({})\n    equilibrium {}; nearest eigenvalue {} {:+}i\n",
            format_number(p.value),
            format_number(p.omega),
            format_number(p.alpha),
            format_number(p.normal_form.l1),
            p.kind.name(),
            equilibrium.join(", "),
            format_number(p.eigenvalue.re),
            p.eigenvalue.im,
        );
        match onset {
            Some(Ok(c)) => {
                out += &format!(
                    "    simulated at {parameter} = {}: amplitude of {} {} (normal form {}, {:.2}% apart){}\n",
                    format_number(c.value),
                    model.states[c.state],
                    format_number(c.simulated),
                    format_number(c.predicted),
                    100.0 * (c.simulated - c.predicted).abs() / c.predicted,
                    if c.settled { "" } else { "; not settled" }
                );
            }
            Some(Err(e)) => out += &format!("    simulation failed: {e}\n"),
            None => {}
        }
    }
    out += "l1 is Kuznetsov's: A q = i omega q, A^T p = -i omega p, <q, q> = 1, <p, q> = 1, l1 = Re(c1)/omega.\n";
    out
}

fn map(args: &ModelArgs, name: &str, model: &Model) -> Outcome {
    if args.map.len() != 2 {
        return Err(Failure::input(format!(
            "--map is given {} time(s); a map needs exactly two, --map X=LO:HI:N --map Y=LO:HI:N",
            args.map.len()
        )));
    }
    let request = MapRequest {
        x: &args.map[0],
        y: &args.map[1],
        assignments: &args.set,
        max_terms: args.max_terms as f64,
        axis_place: "--map",
        assignment_place: "--set",
    };
    let plan = MapPlan::new(model, &request).map_err(|e| failure(name, e))?;
    let shard = parse_shard(args.shard.as_deref())?;
    let rows = plan.rows(shard);
    let started = Instant::now();
    let bar = progress_bar(rows.len() as u64);
    let result = plan.run(&rows, &|| bar.inc(1));
    bar.finish_and_clear();
    let result = result.map_err(|e| failure(name, e))?;
    let seconds = started.elapsed().as_secs_f64();
    let out = args.out.as_ref().expect("clap requires --out with --map");
    let others = others_text(model, &plan.values, &[plan.x.parameter, plan.y.parameter]);
    let (x_name, y_name) = (&plan.x_name, &plan.y_name);
    if shard == Shard::WHOLE {
        let title = format!("{}: stability map", model.name);
        let svg = map_svg(&result, &title, x_name, y_name).map_err(Failure::NoResult)?;
        let csv = map_csv(&result, x_name, y_name, true);
        write_all(out, &[("map.csv", csv), ("map.svg", svg)]).map_err(Failure::input)?;
        return Ok(map_summary(
            &result,
            seconds,
            &others,
            &[out.join("map.csv"), out.join("map.svg")],
        ));
    }
    let provenance = MapProvenance {
        hopf: env!("CARGO_PKG_VERSION").to_string(),
        model: name.to_string(),
        x: args.map[0].clone(),
        y: args.map[1].clone(),
        set: args.set.clone(),
        shard: format!("{}/{}", shard.index, shard.count),
    };
    let (csv_name, side_name) = (shard_file(PREFIX, shard), sidecar_file(PREFIX, shard));
    let csv = map_csv(&result, x_name, y_name, shard.index == 1);
    let sidecar = pretty_json(&provenance);
    write_all(
        out,
        &[(csv_name.as_str(), csv), (side_name.as_str(), sidecar)],
    )
    .map_err(Failure::input)?;
    Ok(map_summary(
        &result,
        seconds,
        &others,
        &[out.join(csv_name), out.join(side_name)],
    ))
}

/// The shard files' prefix: `map.shard-I-of-N.csv`.
const PREFIX: &str = "map";

/// What produced a map shard, in `map.shard-I-of-N.json`: a merge takes only shards of one
/// command.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
#[serde(deny_unknown_fields)]
struct MapProvenance {
    hopf: String,
    model: String,
    x: String,
    y: String,
    set: Vec<String>,
    shard: String,
}

impl MapProvenance {
    /// The first field in which two shards' records differ, ignoring the shard itself.
    fn difference(&self, other: &MapProvenance) -> Option<&'static str> {
        first_difference([
            ("hopf version", self.hopf == other.hopf),
            ("model file", self.model == other.model),
            ("first --map", self.x == other.x),
            ("second --map", self.y == other.y),
            ("--set values", self.set == other.set),
        ])
    }
}

/// `--merge`: the shards in `--out` into `map.csv` and `map.svg`, after checking that they
/// come from one command on this model and hold every row once.
fn merge(args: &ModelArgs, name: &str, model: &Model) -> Outcome {
    let dir = args.out.as_ref().expect("clap requires --out with --merge");
    let (shards, records) = read_shards::<MapProvenance>(dir, PREFIX, "hopf model --map")?;
    let count = shards.len();
    let first = &records[0];
    if first.model != name {
        return Err(Failure::input(format!(
            "{}: the shards are a map of {}, not of {name}",
            dir.display(),
            first.model
        )));
    }
    let axis = |text: &str| parse_axis(model, text, "--map").map_err(|e| failure(name, e));
    let (x_name, x) = axis(&first.x)?;
    let (y_name, y) = axis(&first.y)?;
    let mut rows: Vec<Option<Vec<MapPoint>>> = vec![None; y.count];
    for ((shard, path), record) in shards.iter().zip(&records) {
        if let Some(what) = first.difference(record) {
            return Err(Failure::input(format!(
                "{}: shard {} of {count} came from another command than shard 1: its {what} differs; merge the shards of one map only",
                path.display(),
                shard.index
            )));
        }
        let text = read_shard_text(path, *shard)?;
        let mut lines = text.lines();
        if shard.index == 1 {
            lines.next();
        }
        let mut current: Option<(usize, Vec<MapPoint>)> = None;
        for (k, line) in lines.enumerate() {
            let bad = |why: &str| {
                Failure::input(format!(
                    "{}: line {}: {why}",
                    path.display(),
                    k + 1 + usize::from(shard.index == 1)
                ))
            };
            let (i, j, point) = parse_map_line(line, &x, &y)
                .ok_or_else(|| bad("not a map row written by hopf model --map"))?;
            if !shard.takes(j) {
                return Err(bad(&format!(
                    "row {} does not belong in shard {} of {count}",
                    j + 1,
                    shard.index
                )));
            }
            let (row_j, row) = current.get_or_insert_with(|| (j, Vec::with_capacity(x.count)));
            if *row_j != j || row.len() != i {
                return Err(bad("the rows are out of order or incomplete"));
            }
            row.push(point);
            if row.len() == x.count {
                let (j, row) = current.take().expect("a row");
                if rows[j].replace(row).is_some() {
                    return Err(bad(&format!("row {} occurs twice in the shards", j + 1)));
                }
            }
        }
        if current.is_some() {
            return Err(Failure::input(format!(
                "{}: shard {} of {count} ends inside a row",
                path.display(),
                shard.index
            )));
        }
    }
    if let Some(j) = rows.iter().position(Option::is_none) {
        return Err(Failure::input(format!(
            "{}: the shards lack row {} of {}; re-run the shard that takes it",
            dir.display(),
            j + 1,
            y.count
        )));
    }
    let result = StabilityMap {
        rows: rows
            .into_iter()
            .enumerate()
            .map(|(j, r)| (j, r.expect("checked")))
            .collect(),
        x,
        y,
    };
    let title = format!("{}: stability map", model.name);
    let svg = map_svg(&result, &title, &x_name, &y_name).map_err(Failure::NoResult)?;
    let csv = map_csv(&result, &x_name, &y_name, true);
    write_all(dir, &[("map.csv", csv), ("map.svg", svg)]).map_err(Failure::input)?;
    Ok(format!(
        "merged {count} shards ({} x {} points) into {} and {}\n",
        result.x.count,
        result.y.count,
        dir.join("map.csv").display(),
        dir.join("map.svg").display()
    ))
}

/// One CSV row back into its grid indices and point.
fn parse_map_line(line: &str, x: &MapAxis, y: &MapAxis) -> Option<(usize, usize, MapPoint)> {
    let f: Vec<&str> = line.split(',').collect();
    let [xs, ys, count, status, hopf_side, fold_side, liu] = f[..] else {
        return None;
    };
    let index = |axis: &MapAxis, text: &str| -> Option<usize> {
        let v: f64 = text.parse().ok()?;
        let k = ((v - axis.lo) / (axis.hi - axis.lo) * (axis.count - 1) as f64).round();
        (k >= 0.0 && (k as usize) < axis.count && format_number(axis.value(k as usize)) == text)
            .then_some(k as usize)
    };
    let side = |t: &str| t.parse::<i8>().ok().filter(|s| (-1..=1).contains(s));
    let point = MapPoint {
        unstable_roots: if count.is_empty() {
            None
        } else {
            Some(count.parse().ok()?)
        },
        status: PointStatus::from_name(status)?,
        hopf_side: side(hopf_side)?,
        fold_side: side(fold_side)?,
        liu_positive: match liu {
            "1" => true,
            "0" => false,
            _ => return None,
        },
    };
    Some((index(x, xs)?, index(y, ys)?, point))
}

fn map_csv(map: &StabilityMap, x_name: &str, y_name: &str, header: bool) -> String {
    let mut rows = map.rows.clone();
    rows.sort_by_key(|(j, _)| *j);
    let mut s = if header {
        format!("{x_name},{y_name},unstable_roots,status,hopf_side,fold_side,hopf_conditions\n")
    } else {
        String::new()
    };
    for (j, row) in &rows {
        let yv = format_number(map.y.value(*j));
        for (i, p) in row.iter().enumerate() {
            let count = p.unstable_roots.map_or(String::new(), |k| k.to_string());
            s += &format!(
                "{},{yv},{count},{},{},{},{}\n",
                format_number(map.x.value(i)),
                p.status.name(),
                p.hopf_side,
                p.fold_side,
                u8::from(p.liu_positive)
            );
        }
    }
    s
}

fn map_summary(
    map: &StabilityMap,
    seconds: f64,
    others: &str,
    files: &[std::path::PathBuf],
) -> String {
    let mut counts: Vec<(String, usize)> = Vec::new();
    for p in map.rows.iter().flat_map(|(_, r)| r) {
        let key = match (p.status, p.unstable_roots) {
            (PointStatus::Stable | PointStatus::Unstable, Some(k)) => format!("{k} unstable roots"),
            (s, _) => s.name().to_string(),
        };
        match counts.iter_mut().find(|(k, _)| *k == key) {
            Some((_, n)) => *n += 1,
            None => counts.push((key, 1)),
        }
    }
    counts.sort();
    let list: Vec<String> = counts.iter().map(|(k, n)| format!("{k}: {n}")).collect();
    format!(
        "Stability map of {} x {} points ({} rows computed){others} in {seconds:.2} s (compiled coefficients and minors, Routh's signs, no eigenvalues)\n  {}\nWrote {}\n",
        map.x.count,
        map.y.count,
        map.rows.len(),
        list.join(", "),
        files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(" and ")
    )
}
