//! `hopf model FILE`: a user's ODE model. The exact analysis at its equilibrium (default),
//! every Hopf point along a parameter with alpha, l1 and an optional simulation (`--hopf`), or a
//! two-parameter stability map (`--map` twice).

use std::path::Path;
use std::time::Instant;

use hopf_derive::model::{Model, ModelAnalysis};
use hopf_eval::format_number;
use hopf_eval::model::{
    onset_check, stability_map, HopfKind, HopfSearch, MapAxis, MapEvaluator, ModelHopfPoint,
    ModelHopfSolver, OnsetCheck, PointStatus, StabilityMap,
};
use serde_json::{json, Value};

use crate::cli::{ModelArgs, SymbolicFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::{check_names, read_input_file};
use crate::map_plot::map_svg;
use crate::progress::progress_bar;
use crate::range::shown;
use crate::shard::{
    first_difference, parse_shard, read_shard_text, read_shards, shard_file, sidecar_file,
};
use crate::symbolic_report::{json_value, render};
use hopf_eval::model::MapPoint;
use hopf_jobs::Shard;

/// The most grid points a map takes (10^7: a CSV of about 300 MB).
const MAX_MAP_POINTS: usize = 10_000_000;

/// Runs the subcommand.
pub fn run(args: &ModelArgs) -> Outcome {
    let (name, model) = load(&args.file)?;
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
    let analysis = exact(&name, &model, args.max_terms)?;
    Ok(report(&name, &model, &analysis, args.format))
}

/// Reads a TOML model or, for a `.ode` file, an XPPAUT one.
pub fn load(path: &Path) -> Result<(String, Model), Failure> {
    let name = path.display().to_string();
    let text = read_input_file(path, "model file")?;
    let xpp = path.extension().is_some_and(|e| e == "ode");
    let model = if xpp {
        Model::from_xpp(&text)
    } else {
        Model::from_toml(&text)
    }
    .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    check_names(&name, model.vars().names())?;
    Ok((name, model))
}

fn exact(name: &str, model: &Model, max_terms: u64) -> Result<ModelAnalysis, Failure> {
    model.analyse(max_terms as f64).map_err(|e| match e {
        hopf_derive::Error::TooLarge { .. } => {
            Failure::input(format!("{name}: {e}; raise --max-terms to try it anyway"))
        }
        other => Failure::input(format!("{name}: {other}")),
    })
}

/// The sign assumptions under which `D J`'s coefficients have the signs of `J`'s.
fn assumptions(model: &Model, analysis: &ModelAnalysis) -> Vec<String> {
    let mut out: Vec<String> = analysis
        .linearisation
        .denominator_factors
        .iter()
        .map(|d| format!("{d} > 0"))
        .collect();
    out.extend(
        model
            .roots
            .iter()
            .map(|r| format!("{} > 0 with {}^2 = {}", r.name, r.name, r.square)),
    );
    out
}

fn cleared_note(analysis: &ModelAnalysis) -> String {
    let d = &analysis.linearisation.denominator;
    if d.is_constant() {
        "The Jacobian has no denominator: the quantities below are those of J itself.".into()
    } else {
        format!(
            "Denominators cleared: the quantities below are those of D*J with D = {d}, polynomials; \
             a_k(D*J) = D^k a_k(J) and Delta_k(D*J) = D^(k(k+1)/2) Delta_k(J), so where D > 0 they \
             have the signs of J's and the same zeros."
        )
    }
}

fn report(name: &str, model: &Model, analysis: &ModelAnalysis, format: SymbolicFormat) -> String {
    let variables = analysis.linearisation.cleared.vars().names().to_vec();
    let title = format!(
        "Exact analysis of the model \"{}\" ({name}) at its equilibrium",
        model.name
    );
    let jacobian: Vec<Vec<String>> = analysis
        .linearisation
        .jacobian
        .iter()
        .map(|row| row.iter().map(|e| e.to_string()).collect())
        .collect();
    let assumed = assumptions(model, analysis);
    match format {
        SymbolicFormat::Json => {
            let mut doc = json_value(&analysis.hurwitz, &variables);
            let extra = json!({
                "model": model.name,
                "states": model.states,
                "parameters": model.parameters,
                "jacobian": analysis.linearisation.jacobian.iter().map(|row| row.iter().map(|e| {
                    match e.as_polynomial() {
                        Some(p) => p.to_sympy(),
                        None => format!("({})/({})", e.numerator().to_sympy(), e.denominator().to_sympy()),
                    }
                }).collect::<Vec<_>>()).collect::<Vec<_>>(),
                "denominator": analysis.linearisation.denominator.to_sympy(),
                "assumptions": assumed,
            });
            if let (Value::Object(d), Value::Object(e)) = (&mut doc, extra) {
                for (k, v) in e {
                    d.insert(k, v);
                }
            }
            let mut s = serde_json::to_string_pretty(&doc).expect("strings serialise");
            s.push('\n');
            s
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
            for row in &jacobian {
                out += &format!("  [ {} ]\n", row.join(" | "));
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

/// Every parameter's value from `[values]` and `--set` (which wins); `except` may lack one.
fn parameter_values(model: &Model, set: &[String], except: &[usize]) -> Result<Vec<f64>, Failure> {
    let mut values: Vec<Option<f64>> = model
        .parameters
        .iter()
        .map(|p| model.values.iter().find(|(n, _)| n == p).map(|(_, v)| *v))
        .collect();
    for item in set {
        let (name, text) = item
            .split_once('=')
            .ok_or_else(|| Failure::input(format!("--set {}: expected NAME=VALUE", shown(item))))?;
        let k = model
            .parameter_index(name.trim(), "--set")
            .map_err(Failure::input)?;
        let v: f64 = text
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| {
                Failure::input(format!(
                    "--set {}: the value {} is not a finite number",
                    shown(item),
                    shown(text)
                ))
            })?;
        values[k] = Some(v);
    }
    values
        .iter()
        .enumerate()
        .map(|(k, v)| match v {
            Some(v) => Ok(*v),
            None if except.contains(&k) => Ok(f64::NAN),
            None => Err(Failure::input(format!(
                "the parameter `{}` has no value; give it in [values] or with --set {}=VALUE",
                model.parameters[k], model.parameters[k]
            ))),
        })
        .collect()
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

fn solver_for(name: &str, model: &Model, max_terms: u64) -> Result<ModelHopfSolver, Failure> {
    let analysis = match model.exact_equilibrium() {
        Ok(_) => Some(exact(name, model, max_terms)?),
        Err(_) => None,
    };
    ModelHopfSolver::new(model, analysis.as_ref())
        .map_err(|e| Failure::input(format!("{name}: {e}")))
}

fn hopf(args: &ModelArgs, name: &str, model: &Model, parameter: &str) -> Outcome {
    let k = model
        .parameter_index(parameter, "--hopf")
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let values = parameter_values(model, &args.set, &[k])?;
    let (lo, hi) = (args.from.unwrap_or(-1e9), args.to.unwrap_or(1e9));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(Failure::input(format!(
            "--from {} --to {}: the range must be finite with from < to",
            format_number(lo),
            format_number(hi)
        )));
    }
    let mut solver = solver_for(name, model, args.max_terms)?;
    let search = HopfSearch {
        parameter: k,
        values: values.clone(),
        lo,
        hi,
    };
    let points = solver
        .hopf_points(&search)
        .map_err(|e| Failure::NoResult(format!("{name}: {e}")))?;
    let context = format!(
        "{parameter} in ({}, {}){}",
        format_number(lo),
        format_number(hi),
        others_text(model, &values, &[k])
    );
    if points.is_empty() {
        return Err(Failure::NoResult(format!(
            "{name}: no Hopf point of \"{}\" for {context}",
            model.name
        )));
    }
    let checks: Vec<Option<Result<OnsetCheck, String>>> = points
        .iter()
        .map(|p| {
            (args.simulate && p.kind == HopfKind::Supercritical).then(|| {
                let offset = 0.005 * p.value.abs().max(1.0) * p.alpha.signum();
                onset_check(solver.compiled(), p, k, offset, 25.0).map_err(|e| e.to_string())
            })
        })
        .collect();
    Ok(match args.format {
        SymbolicFormat::Json => hopf_json(model, parameter, &points, &checks),
        _ => hopf_text(model, parameter, &context, &points, &checks),
    })
}

fn hopf_json(
    model: &Model,
    parameter: &str,
    points: &[ModelHopfPoint],
    checks: &[Option<Result<OnsetCheck, String>>],
) -> String {
    let list: Vec<Value> = points
        .iter()
        .zip(checks)
        .map(|(p, c)| {
            let equilibrium: serde_json::Map<String, Value> = model
                .states
                .iter()
                .zip(&p.equilibrium)
                .map(|(s, v)| (s.clone(), json!(v)))
                .collect();
            let mut v = json!({
                "parameter": parameter,
                "value": p.value,
                "omega": p.omega,
                "alpha": p.alpha,
                "l1": p.normal_form.l1,
                "kind": p.kind.name(),
                "equilibrium": equilibrium,
                "c1": [p.normal_form.c1.re, p.normal_form.c1.im],
                "eigenvalue": [p.eigenvalue.re, p.eigenvalue.im],
            });
            if let Some(c) = c {
                v["simulation"] = match c {
                    Ok(c) => json!({
                        "value": c.value,
                        "state": model.states[c.state],
                        "predicted_amplitude": c.predicted,
                        "simulated_amplitude": c.simulated,
                        "settled": c.settled,
                    }),
                    Err(e) => json!({ "error": e }),
                };
            }
            v
        })
        .collect();
    let mut s = serde_json::to_string_pretty(&json!({ "points": list })).expect("serialises");
    s.push('\n');
    s
}

fn hopf_text(
    model: &Model,
    parameter: &str,
    context: &str,
    points: &[ModelHopfPoint],
    checks: &[Option<Result<OnsetCheck, String>>],
) -> String {
    let mut out = format!(
        "Hopf points of \"{}\" along {context} (Liu's criterion on Delta_(n-1), checked against the eigenvalues):\n",
        model.name
    );
    for (p, c) in points.iter().zip(checks) {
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
        match c {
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

/// `NAME=LO:HI:N` of `--map`.
fn map_axis(model: &Model, text: &str) -> Result<(String, MapAxis), Failure> {
    let bad = |why: &str| Failure::input(format!("--map {}: {why}", shown(text)));
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=LO:HI:N"))?;
    let parameter = model
        .parameter_index(name.trim(), "--map")
        .map_err(Failure::input)?;
    let parts: Vec<&str> = range.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(bad("expected NAME=LO:HI:N"));
    };
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(lo), Some(hi)) = (number(lo), number(hi)) else {
        return Err(bad("LO and HI must be finite numbers"));
    };
    let count: usize = n
        .trim()
        .parse()
        .ok()
        .filter(|c| (2..=100_000).contains(c))
        .ok_or_else(|| bad("N must be an integer from 2 to 100000"))?;
    if lo >= hi {
        return Err(bad("LO must be below HI"));
    }
    Ok((
        name.trim().to_string(),
        MapAxis {
            parameter,
            lo,
            hi,
            count,
        },
    ))
}

fn map(args: &ModelArgs, name: &str, model: &Model) -> Outcome {
    if args.map.len() != 2 {
        return Err(Failure::input(format!(
            "--map is given {} time(s); a map needs exactly two, --map X=LO:HI:N --map Y=LO:HI:N",
            args.map.len()
        )));
    }
    let (x_name, x) = map_axis(model, &args.map[0])?;
    let (y_name, y) = map_axis(model, &args.map[1])?;
    if x.parameter == y.parameter {
        return Err(Failure::input(format!(
            "--map names {x_name} twice; the two axes need two different parameters"
        )));
    }
    if x.count * y.count > MAX_MAP_POINTS {
        return Err(Failure::input(format!(
            "--map {} x {} is {} points, more than the {MAX_MAP_POINTS} a map takes",
            x.count,
            y.count,
            x.count * y.count
        )));
    }
    model
        .exact_equilibrium()
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let values = parameter_values(model, &args.set, &[x.parameter, y.parameter])?;
    let analysis = exact(name, model, args.max_terms)?;
    let evaluator = MapEvaluator::for_model(model, &analysis)
        .map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let shard = parse_shard(args.shard.as_deref())?;
    let rows: Vec<usize> = (0..y.count).filter(|&j| shard.takes(j)).collect();
    let started = Instant::now();
    let bar = progress_bar(rows.len() as u64);
    let result = stability_map(&evaluator, &values, &x, &y, &rows, &|| bar.inc(1));
    bar.finish_and_clear();
    let result = result.map_err(|e| Failure::input(format!("{name}: {e}")))?;
    let seconds = started.elapsed().as_secs_f64();
    let out = args.out.as_ref().expect("clap requires --out with --map");
    let others = others_text(model, &values, &[x.parameter, y.parameter]);
    if shard == Shard::WHOLE {
        let title = format!("{}: stability map", model.name);
        let svg = map_svg(&result, &title, &x_name, &y_name).map_err(Failure::NoResult)?;
        let csv = map_csv(&result, &x_name, &y_name, true);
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
    let csv = map_csv(&result, &x_name, &y_name, shard.index == 1);
    let sidecar = serde_json::to_string_pretty(&provenance).expect("plain values serialise") + "\n";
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
    let (x_name, x) = map_axis(model, &first.x)?;
    let (y_name, y) = map_axis(model, &first.y)?;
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
