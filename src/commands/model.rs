//! `hopf model FILE`: a user's ODE model. The exact analysis at its equilibrium (default),
//! every Hopf point along a parameter with alpha, l1 and an optional simulation (`--hopf`), or a
//! two-parameter stability map (`--map` twice). The work is `hopf-model`'s; this module reads
//! the flags, words the errors that concern them, and renders.

use std::path::PathBuf;
use std::time::Instant;

use hopf_eval::format_number;
use hopf_jobs::{shard_files, Shard};
use hopf_model::{
    find_hopf_points, map_table, merge_map, Error as ModelError, HopfFindings, HopfQuery,
    HopfReport, MapPlan, MapRecord, MapRequest, Model, ModelAnalysis, PointStatus, StabilityMap,
    MAP_PREFIX,
};

use crate::cli::{ModelArgs, SymbolicFormat};
use crate::failure::{Failure, Outcome};
use crate::files::write_all;
use crate::inputs::{read_model_file, ModelFile};
use crate::map_plot::map_svg;
use crate::progress::progress_bar;
use crate::range::shown;
use crate::schema::model::{
    HopfPointJson, HopfPointsJson, ModelAnalysisJson, RejectedJson, SimulationJson, StateValues,
};
use crate::shard::{job_failure, parse_shard};
use crate::symbolic_report::{json_value, render};

/// Runs the subcommand.
pub fn run(args: &ModelArgs) -> Outcome {
    let file = read_model_file(&args.file)?;
    let (name, model) = (&file.name, &file.model);
    if let Some(parameter) = &args.hopf {
        return hopf(args, name, model, parameter);
    }
    if !args.map.is_empty() {
        return map(args, &file);
    }
    if args.merge {
        return merge(args, &file);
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
        .map_err(|e| failure(name, e))?;
    Ok(report(name, model, &analysis, args.format))
}

/// A model error as this command words it: the options it concerns named as typed, everything
/// else after the file's name, by its kind.
fn failure(name: &str, e: ModelError) -> Failure {
    let message = match &e {
        ModelError::NotAnAssignment { item } => format!("--set {}: {e}", shown(item)),
        ModelError::NotFinite { item, value } => format!(
            "--set {}: the value {} is not a finite number",
            shown(item),
            shown(value)
        ),
        ModelError::NoValue { parameter } => {
            format!("{e}; give it in [values] or with --set {parameter}=VALUE")
        }
        ModelError::UnknownParameter { .. } => e.to_string(),
        ModelError::BadRange { lo, hi } => format!(
            "--from {} --to {}: {e}",
            format_number(*lo),
            format_number(*hi)
        ),
        ModelError::BadAxis { text, .. } => format!("--map {}: {e}", shown(text)),
        ModelError::SameAxes { parameter } => format!("--map names {parameter} twice; {e}"),
        ModelError::TooManyPoints { .. } => format!("--map {e}"),
        _ => return Failure::from_budgeted_error(name, &e),
    };
    Failure::from_kind(e.kind(), message)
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
    let findings = find_hopf_points(model, &query).map_err(|e| failure(name, e))?;
    let found = &findings.points;
    let (lo, hi) = query.range;
    let context = format!(
        "{parameter} in ({}, {}){}",
        format_number(lo),
        format_number(hi),
        others_text(model, &values, &[k])
    );
    let rejected: Vec<String> = findings
        .rejected
        .iter()
        .map(|r| format!("{parameter} = {}: {}", format_number(r.value), r.reason))
        .collect();
    if found.is_empty() {
        let dropped = if rejected.is_empty() {
            String::new()
        } else {
            let more = match rejected.len() {
                0..=3 => String::new(),
                n => format!("; and {} more", n - 3),
            };
            format!(
                " (roots of Delta_(n-1) that are none: {}{more})",
                rejected[..rejected.len().min(3)].join("; ")
            )
        };
        return Err(Failure::NoResult(format!(
            "{name}: no Hopf point of \"{}\" for {context}{dropped}",
            model.name
        )));
    }
    Ok(match args.format {
        SymbolicFormat::Json => hopf_json(model, parameter, &findings),
        _ => hopf_text(model, parameter, &context, found, &rejected),
    })
}

fn hopf_json(model: &Model, parameter: &str, findings: &HopfFindings) -> String {
    let points = findings
        .points
        .iter()
        .map(|HopfReport { point: p, onset }| HopfPointJson {
            parameter: parameter.to_string(),
            value: p.value,
            omega: p.omega,
            alpha: p.alpha,
            transversal: p.transversal,
            l1: p.normal_form.l1,
            kind: p.kind.name(),
            unstable_roots: p.unstable_roots,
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
            undefined: p.undefined().into_iter().collect(),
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
    let rejected = findings
        .rejected
        .iter()
        .map(|r| RejectedJson {
            value: r.value,
            reason: r.reason.to_string(),
        })
        .collect();
    pretty_json(&HopfPointsJson { points, rejected })
}

/// The kind, then where the pair does not cross or the equilibrium is unstable, that.
fn point_kind(p: &hopf_model::ModelHopfPoint) -> String {
    let mut kind = p.kind.name().to_string();
    if !p.transversal {
        kind += ", no crossing";
    }
    if p.unstable_roots > 0 {
        kind += &format!(
            ", of an unstable equilibrium with {} unstable roots",
            p.unstable_roots
        );
    }
    kind
}

fn hopf_text(
    model: &Model,
    parameter: &str,
    context: &str,
    found: &[HopfReport],
    rejected: &[String],
) -> String {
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
            point_kind(p),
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
    for r in rejected {
        out += &format!("  not a Hopf point: {r}\n");
    }
    out += "l1 is Kuznetsov's: A q = i omega q, A^T p = -i omega p, <q, q> = 1, <p, q> = 1, l1 = Re(c1)/omega.\n";
    out
}

fn map(args: &ModelArgs, file: &ModelFile) -> Outcome {
    if args.map.len() != 2 {
        return Err(Failure::input(format!(
            "--map is given {} time(s); a map needs exactly two, --map X=LO:HI:N --map Y=LO:HI:N",
            args.map.len()
        )));
    }
    let (name, model) = (file.name.as_str(), &file.model);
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
    let files = if shard == Shard::WHOLE {
        let title = format!("{}: stability map", model.name);
        let svg = map_svg(&result, &title, x_name, y_name).map_err(Failure::NoResult)?;
        let csv = map_table(&result, x_name, y_name, true);
        [("map.csv".to_string(), csv), ("map.svg".to_string(), svg)]
    } else {
        let record = MapRecord::of(name, &file.text, &request, &plan, shard);
        let table = map_table(&result, x_name, y_name, shard.index == 1);
        shard_files(MAP_PREFIX, shard, table, &record)
    };
    let named: Vec<(&str, String)> = files.iter().map(|(n, t)| (n.as_str(), t.clone())).collect();
    write_all(out, &named).map_err(Failure::input)?;
    let paths: Vec<PathBuf> = files.iter().map(|(n, _)| out.join(n)).collect();
    Ok(map_summary(&result, seconds, &others, &paths))
}

/// What a differing field of a map shard's record is called in messages.
const RECORD_FIELDS: [(&str, &str); 7] = [
    ("hopf", "hopf version"),
    ("model", "model file"),
    ("model_digest", "model file's text"),
    ("x", "first --map"),
    ("y", "second --map"),
    ("set", "--set values"),
    ("max_terms", "--max-terms"),
];

/// `--merge`: the shards in `--out` into `map.csv` and `map.svg`, after checking that they
/// come from one command on this model and hold every row once.
fn merge(args: &ModelArgs, file: &ModelFile) -> Outcome {
    let dir = args.out.as_ref().expect("clap requires --out with --merge");
    let merged = merge_map(dir, &file.name, &file.text, &file.model).map_err(|e| match e {
        ModelError::Jobs(e) => job_failure(&e, "map", &RECORD_FIELDS),
        e => failure(&file.name, e),
    })?;
    let (map, x_name, y_name) = (&merged.map, &merged.x_name, &merged.y_name);
    let title = format!("{}: stability map", file.model.name);
    let svg = map_svg(map, &title, x_name, y_name).map_err(Failure::NoResult)?;
    let csv = map_table(map, x_name, y_name, true);
    write_all(dir, &[("map.csv", csv), ("map.svg", svg)]).map_err(Failure::input)?;
    Ok(format!(
        "merged {} shards ({} x {} points) into {} and {}\n",
        merged.shards,
        map.x.count,
        map.y.count,
        dir.join("map.csv").display(),
        dir.join("map.svg").display()
    ))
}

fn map_summary(map: &StabilityMap, seconds: f64, others: &str, files: &[PathBuf]) -> String {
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
