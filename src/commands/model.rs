//! `hopf model FILE`: a user's ODE model. The exact analysis at its equilibrium (default),
//! every Hopf point along a parameter with alpha, l1 and an optional simulation (`--hopf`), or a
//! two-parameter stability map (`--map` twice), or the Hopf and fold curves with their
//! codimension-2 points in a box of two parameters (`--curve` twice). The work is `hopf-model`'s; this module reads
//! the flags, words the errors that concern them, and renders.

use std::path::PathBuf;
use std::time::Instant;

use hopf_eval::format_number;
use hopf_jobs::{shard_files, Shard};
use hopf_model::{
    analyse_numeric_equilibrium, find_hopf_points, hopf_curves, map_table, merge_map, CurveRequest,
    Error as ModelError, HopfQuery, MapPlan, MapRecord, MapRequest, Model, MAP_PREFIX,
};
use hopf_report::model::{
    analysis_report, analysis_smtlib, dropped_roots, hopf_points_json, hopf_points_text, map_files,
    map_summary, merge_summary, numeric_report, rejected_lines, search_context,
};

use crate::cli::{ModelArgs, SymbolicFormat};
use crate::convert::symbolic_format;
use crate::failure::{Failure, Outcome};
use crate::files::{curve_outcome, write_all};
use crate::inputs::{positive_names, read_model_file, ModelFile};
use crate::progress::progress_bar;
use crate::range::shown;
use crate::shard::{job_failure, parse_shard};

/// Runs the subcommand.
pub fn run(args: &ModelArgs) -> Outcome {
    let file = read_model_file(&args.file)?;
    let (name, model) = (&file.name, &file.model);
    if args.format == SymbolicFormat::Smtlib
        && (args.hopf.is_some() || !args.map.is_empty() || args.merge)
    {
        return Err(Failure::input(
            "--format smtlib writes the exact analysis's conditions; use it without --hopf, --map or --merge",
        ));
    }
    if let Some(parameter) = &args.hopf {
        return hopf(args, name, model, parameter);
    }
    if !args.curve.is_empty() {
        return curve(args, &file);
    }
    if !args.map.is_empty() {
        return map(args, &file);
    }
    if args.merge {
        return merge(args, &file);
    }
    if args.out.is_some() {
        return Err(Failure::input(
            "--out names the directory of a map or of curves; use it with --map, --merge or --curve",
        ));
    }
    if !args.set.is_empty() {
        return Err(Failure::input(
            "--set gives values to the numeric commands; use it with --hopf, --map or --curve",
        ));
    }
    if model.exact_equilibrium().is_err() && !args.positive.is_empty() {
        return Err(Failure::input(
            "--positive needs the model's conditions in its parameters, which need the equilibrium in closed form: write the model as TOML with an [equilibrium] table",
        ));
    }
    if model.exact_equilibrium().is_err() {
        let found = analyse_numeric_equilibrium(model, args.max_terms as f64)
            .map_err(|e| failure(name, e))?;
        let pointer = format!(
            "Hopf points along a parameter: hopf model {name} --hopf NAME. Conditions in the parameters \
             alone need the equilibrium in closed form: write the model as TOML with an [equilibrium] table."
        );
        return Ok(numeric_report(
            name,
            model,
            &found,
            &pointer,
            symbolic_format(args.format),
        ));
    }
    let analysis = model
        .analyse(args.max_terms as f64)
        .map_err(|e| failure(name, e))?;
    if !args.positive.is_empty() {
        let variables = analysis.linearisation.cleared.vars().names();
        let positive = positive_names(&args.positive, variables, args.format)?;
        return Ok(analysis_smtlib(name, model, &analysis, &positive));
    }
    Ok(analysis_report(
        name,
        model,
        &analysis,
        symbolic_format(args.format),
    ))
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

fn hopf(args: &ModelArgs, name: &str, model: &Model, parameter: &str) -> Outcome {
    let k = model
        .parameter_index(parameter, "--hopf")
        .map_err(|e| Failure::from_error(name, &e))?;
    // Spelt as the file declares it (XPPAUT's names match in any case).
    let parameter = model.parameters[k].as_str();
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
    let context = search_context(model, parameter, k, query.range, &values);
    if findings.points.is_empty() {
        let dropped = dropped_roots(&rejected_lines(parameter, &findings));
        return Err(Failure::NoResult(format!(
            "{name}: no Hopf point of \"{}\" for {context}{dropped}",
            model.name
        )));
    }
    Ok(match args.format {
        SymbolicFormat::Json => hopf_points_json(model, parameter, &findings),
        _ => hopf_points_text(model, parameter, &context, &findings),
    })
}

fn curve(args: &ModelArgs, file: &ModelFile) -> Outcome {
    if args.curve.len() != 2 {
        return Err(Failure::input(format!(
            "--curve is given {} time(s); the curves need exactly two, --curve X=LO:HI --curve Y=LO:HI",
            args.curve.len()
        )));
    }
    if args.format == SymbolicFormat::Latex {
        return Err(Failure::input(
            "--format latex is not an output of --curve; use text or json",
        ));
    }
    let (name, model) = (file.name.as_str(), &file.model);
    let request = CurveRequest {
        x: &args.curve[0],
        y: &args.curve[1],
        assignments: &args.set,
        max_terms: args.max_terms as f64,
        axis_place: "--curve",
        assignment_place: "--set",
    };
    let diagram = hopf_curves(model, &request).map_err(|e| match &e {
        ModelError::BadBox { text, .. } => Failure::input(format!("--curve {}: {e}", shown(text))),
        ModelError::SameAxes { parameter } => {
            Failure::input(format!("--curve names {parameter} twice; {e}"))
        }
        _ => failure(name, e),
    })?;
    curve_outcome(
        &diagram,
        &model.name,
        args.format == SymbolicFormat::Json,
        args.out.as_deref(),
    )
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
    let (x_name, y_name) = (&plan.x_name, &plan.y_name);
    let files = if shard == Shard::WHOLE {
        map_files(&result, &model.name, x_name, y_name)?.map(|(n, t)| (n.to_string(), t))
    } else {
        let record = MapRecord::of(name, &file.text, &request, &plan, shard);
        let table = map_table(&result, x_name, y_name, shard.index == 1);
        shard_files(MAP_PREFIX, shard, table, &record)
    };
    let named: Vec<(&str, String)> = files.iter().map(|(n, t)| (n.as_str(), t.clone())).collect();
    write_all(out, &named).map_err(Failure::input)?;
    let paths: Vec<PathBuf> = files.iter().map(|(n, _)| out.join(n)).collect();
    Ok(map_summary(model, &plan, &result, seconds, &paths))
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
    let map = &merged.map;
    let files = map_files(map, &file.model.name, &merged.x_name, &merged.y_name)?;
    write_all(dir, &files).map_err(Failure::input)?;
    Ok(merge_summary(merged.shards, map, dir))
}
