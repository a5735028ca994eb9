//! `hopf.Model`: what `hopf model FILE` and `hopf codegen --model FILE` do, one method per
//! mode of the command (the analysis, `--hopf`, `--map`, `--merge`, codegen), each the library
//! call the command makes and the command's renderer.

use std::path::PathBuf;
use std::sync::Arc;

use hopf_derive::HurwitzAnalysis;
use hopf_eval::compile::codegen::{generate, Language};
use hopf_eval::format_number;
use hopf_jobs::{shard_files, Shard};
use hopf_model::{
    analyse_numeric_equilibrium, find_hopf_points, map_table, merge_map, model_formulas, Formulas,
    HopfQuery, MapPlan, MapRecord, MapRequest, Model, ModelAnalysis, ModelFormat, PointStatus,
    StabilityMap, MAP_PREFIX,
};
use hopf_poly::shown;
use hopf_report::model::{
    analysis_report, dropped_roots, formulas_header, hopf_points_json, map_files, numeric_report,
    rejected_lines, search_context,
};
use hopf_report::SymbolicFormat;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::boundary::{guarded, input_error, no_result, of_kind};
use crate::hurwitz::analysis_dict;
use crate::long_call::run_long;
use crate::rendering::Report;

/// A model as read: the name it is shown by, its text, its format's name and the checked
/// model.
struct ModelFile {
    name: String,
    text: String,
    format: &'static str,
    model: Model,
}

/// What pickle calls to rebuild a model: `NativeModel.read` and its text, name and format.
type Reduced<'py> = (Bound<'py, PyAny>, (String, String, &'static str));

/// The names of the model formats, as `format=` takes them.
const TOML: &str = "toml";
const XPP: &str = "xpp";

/// A model's exact analysis, for `hopf model FILE`'s report.
struct ModelReport {
    file: Arc<ModelFile>,
    analysis: ModelAnalysis,
}

impl Report for ModelReport {
    fn hurwitz(&self) -> &HurwitzAnalysis {
        &self.analysis.hurwitz
    }

    fn variables(&self) -> Vec<String> {
        self.analysis.linearisation.cleared.vars().names().to_vec()
    }

    fn text(&self) -> String {
        let file = &self.file;
        analysis_report(
            &file.name,
            &file.model,
            &self.analysis,
            SymbolicFormat::Text,
        )
    }
}

/// A model's name, states, parameters and `[values]`.
type Description = (String, Vec<String>, Vec<String>, Vec<(String, f64)>);

/// A checked model (read by `hopf_model::Model::read`).
#[pyclass(module = "hopf._native", frozen)]
pub struct NativeModel {
    file: Arc<ModelFile>,
}

/// A model error as `hopf model` words it (`failure` in `src/commands/model.rs`), with the
/// Python argument where the CLI names its option; else `name: error` by its kind, a passed
/// term budget saying how to try anyway.
fn failure(name: &str, e: &hopf_model::Error) -> PyErr {
    use hopf_model::Error as E;
    let message = match e {
        E::NotAnAssignment { item } => format!("values {}: {e}", shown(item)),
        E::NotFinite { item, value } => format!(
            "values {}: the value {} is not a finite number",
            shown(item),
            shown(value)
        ),
        E::NoValue { parameter } => {
            format!("{e}; give it in [values] or with values={{\"{parameter}\": VALUE}}")
        }
        E::UnknownParameter { .. } => e.to_string(),
        E::BadRange { lo, hi } => format!(
            "range = ({}, {}): {e}",
            format_number(*lo),
            format_number(*hi)
        ),
        E::BadAxis { text, .. } => format!("map {}: {e}", shown(text)),
        E::SameAxes { parameter } => format!("map names {parameter} twice; {e}"),
        E::TooManyPoints { .. } => format!("map {e}"),
        E::Derive(d @ hopf_derive::Error::TooLarge { .. }) => {
            return crate::hurwitz::budgeted(name, d)
        }
        _ => format!("{name}: {e}"),
    };
    of_kind(e.kind(), message)
}

/// `(i, n)` as the library's shard, checked by its parser.
fn shard_of(index: usize, count: usize) -> PyResult<Shard> {
    format!("{index}/{count}")
        .parse()
        .map_err(|e| input_error(format!("shard {e}")))
}

/// The CSV word's code in [`PointStatus::ALL`].
fn status_code(status: PointStatus) -> u8 {
    PointStatus::ALL
        .iter()
        .position(|s| *s == status)
        .expect("every status is listed") as u8
}

/// A map as plain data: the axes `(name, lo, hi, count)`, and per computed row its index, the
/// unstable-root counts (-1: undecided) and the status codes.
fn map_dict<'py>(
    py: Python<'py>,
    map: &StabilityMap,
    x_name: &str,
    y_name: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("x", (x_name, map.x.lo, map.x.hi, map.x.count))?;
    d.set_item("y", (y_name, map.y.lo, map.y.hi, map.y.count))?;
    let rows: Vec<(usize, Vec<i16>, Vec<u8>)> = map
        .rows
        .iter()
        .map(|(j, points)| {
            let counts = points
                .iter()
                .map(|p| p.unstable_roots.map_or(-1, i16::from))
                .collect();
            let codes = points.iter().map(|p| status_code(p.status)).collect();
            (*j, counts, codes)
        })
        .collect();
    d.set_item("rows", rows)?;
    let names: Vec<&str> = PointStatus::ALL.iter().map(|s| s.name()).collect();
    d.set_item("status_names", names)?;
    Ok(d)
}

/// The language named `name`, as the CLI's `--lang`.
fn language(name: &str) -> PyResult<Language> {
    Ok(match name {
        "rust" => Language::Rust,
        "c" => Language::C,
        "python" => Language::Python,
        "julia" => Language::Julia,
        "latex" => Language::Latex,
        other => {
            return Err(input_error(format!(
                "lang = {other:?} is not allowed: use \"rust\", \"c\", \"python\", \"julia\" or \"latex\""
            )))
        }
    })
}

/// The formulas named `name`, as the CLI's `--what` for a model.
fn formulas(name: &str) -> PyResult<Formulas> {
    Ok(match name {
        "charpoly" => Formulas::Charpoly,
        "hurwitz" => Formulas::Hurwitz,
        "all" => Formulas::All,
        other => {
            return Err(input_error(format!(
            "what = {other:?} is not allowed: for a model use \"charpoly\", \"hurwitz\" or \"all\""
        )))
        }
    })
}

#[pymethods]
impl NativeModel {
    /// Reads the model in `text`, shown as `name` in messages; `format` "toml" or "xpp", or
    /// `None` for the CLI's choice by the name (`.ode` is XPPAUT, anything else TOML).
    #[staticmethod]
    #[pyo3(signature = (text, name, format=None))]
    fn read(
        py: Python<'_>,
        text: String,
        name: String,
        format: Option<&str>,
    ) -> PyResult<NativeModel> {
        let format = match format {
            None => ModelFormat::of_path(std::path::Path::new(&name)),
            Some(TOML) => ModelFormat::Toml,
            Some(XPP) => ModelFormat::Xpp,
            Some(other) => {
                return Err(input_error(format!(
                    "format = {other:?} is not allowed: use \"toml\" or \"xpp\""
                )))
            }
        };
        let file = run_long(py, 0, None, move |_| {
            guarded(|| {
                let model = Model::read(&text, format).map_err(|e| failure(&name, &e))?;
                let format = match format {
                    ModelFormat::Toml => TOML,
                    ModelFormat::Xpp => XPP,
                };
                Ok(ModelFile {
                    name,
                    text,
                    format,
                    model,
                })
            })
        })?;
        Ok(NativeModel {
            file: Arc::new(file),
        })
    }

    /// Pickling (`multiprocessing`, Dask): the model is read again from its text, name and
    /// format.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        let read = py.get_type::<NativeModel>().getattr("read")?;
        let f = &self.file;
        Ok((read, (f.text.clone(), f.name.clone(), f.format)))
    }

    /// The model's name, states, parameters and `[values]`.
    fn describe(&self) -> Description {
        let m = &self.file.model;
        (
            m.name.clone(),
            m.states.clone(),
            m.parameters.clone(),
            m.values.clone(),
        )
    }

    /// The exact analysis at the equilibrium (`hopf model FILE`); for a numeric equilibrium only
    /// the report's text.
    fn analysis<'py>(&self, py: Python<'py>, max_terms: f64) -> PyResult<Bound<'py, PyDict>> {
        let file = Arc::clone(&self.file);
        let analysis = run_long(py, 0, None, move |_| {
            guarded(|| {
                let (name, model) = (&file.name, &file.model);
                if model.exact_equilibrium().is_err() {
                    let found = analyse_numeric_equilibrium(model, max_terms)
                        .map_err(|e| failure(name, &e))?;
                    let pointer = "Hopf points along a parameter: Model.hopf_points(NAME).";
                    let text = numeric_report(name, model, &found, pointer, SymbolicFormat::Text);
                    return Ok(Err(text));
                }
                let analysis = model.analyse(max_terms).map_err(|e| failure(name, &e))?;
                Ok(Ok(ModelReport { file, analysis }))
            })
        })?;
        match analysis {
            Ok(report) => analysis_dict(py, report),
            Err(text) => {
                let d = PyDict::new(py);
                d.set_item("text", text)?;
                Ok(d)
            }
        }
    }

    /// Every Hopf point along `parameter` (`hopf model FILE --hopf NAME`) as the JSON document.
    #[pyo3(signature = (parameter, assignments, range, simulate, max_terms))]
    fn hopf_points(
        &self,
        py: Python<'_>,
        parameter: String,
        assignments: Vec<String>,
        range: Option<(f64, f64)>,
        simulate: bool,
        max_terms: f64,
    ) -> PyResult<String> {
        let file = self.file.clone();
        run_long(py, 0, None, move |_| {
            guarded(|| {
                let (name, model) = (&file.name, &file.model);
                let fail = |e: hopf_model::Error| failure(name, &e);
                let k = model
                    .parameter_index(&parameter, "hopf_points")
                    .map_err(|e| of_kind(e.kind(), format!("{name}: {e}")))?;
                let parameter = model.parameters[k].as_str();
                let values = model
                    .parameter_values(&assignments, "values", &[k])
                    .map_err(fail)?;
                let mut query = HopfQuery::new(k, values.clone());
                query.range = range.unwrap_or(query.range);
                query.simulate = simulate;
                query.max_terms = max_terms;
                let findings = find_hopf_points(model, &query).map_err(fail)?;
                if findings.points.is_empty() {
                    let context = search_context(model, parameter, k, query.range, &values);
                    let dropped = dropped_roots(&rejected_lines(parameter, &findings));
                    return Err(no_result(format!(
                        "{name}: no Hopf point of \"{}\" for {context}{dropped}",
                        model.name
                    )));
                }
                Ok(hopf_points_json(model, parameter, &findings))
            })
        })
    }

    /// A two-parameter map (`hopf model FILE --map X --map Y [--shard I/N]`): the map's data
    /// and the files the CLI writes for it (a shard's table and record, or `map.csv` and
    /// `map.svg`).
    #[pyo3(signature = (x, y, assignments, max_terms, shard, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn map<'py>(
        &self,
        py: Python<'py>,
        x: String,
        y: String,
        assignments: Vec<String>,
        max_terms: f64,
        shard: (usize, usize),
        progress: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let shard = shard_of(shard.0, shard.1)?;
        let request = MapRequest {
            x: &x,
            y: &y,
            assignments: &assignments,
            max_terms,
            axis_place: "map",
            assignment_place: "values",
        };
        let (name, model) = (&self.file.name, &self.file.model);
        let plan = Arc::new(MapPlan::new(model, &request).map_err(|e| failure(name, &e))?);
        let record = MapRecord::of(name, &self.file.text, &request, &plan, shard);
        let rows = plan.rows(shard);
        let worker_plan = plan.clone();
        let (file, total) = (self.file.clone(), rows.len() as u64);
        let map = run_long(py, total, progress.as_ref(), move |hook| {
            guarded(|| {
                let step = || hook.step();
                worker_plan
                    .run(&rows, &step)
                    .map_err(|e| failure(&file.name, &e))
            })
        })?;
        let (x_name, y_name) = (&plan.x_name, &plan.y_name);
        let files: Vec<(String, String)> = if shard == Shard::WHOLE {
            map_files(&map, &model.name, x_name, y_name)
                .map_err(|e| of_kind(e.kind(), &e))?
                .map(|(n, t)| (n.to_string(), t))
                .to_vec()
        } else {
            let table = map_table(&map, x_name, y_name, shard.index == 1);
            shard_files(MAP_PREFIX, shard, table, &record).to_vec()
        };
        let d = map_dict(py, &map, x_name, y_name)?;
        d.set_item("files", files)?;
        Ok(d)
    }

    /// The model's formulas as code (`hopf codegen --model FILE --lang L --what W`).
    fn codegen(&self, py: Python<'_>, lang: &str, what: &str) -> PyResult<String> {
        let (language, which) = (language(lang)?, formulas(what)?);
        let command = format!(
            "hopf codegen --lang {lang} --model {} --what {what}",
            self.file.name
        );
        let file = self.file.clone();
        run_long(py, 0, None, move |_| {
            guarded(|| {
                let formulas =
                    model_formulas(&file.model, which).map_err(|e| failure(&file.name, &e))?;
                let about = formulas_header(&command, &file.model.name, &formulas);
                Ok(generate(
                    &formulas.tape,
                    &formulas.outputs,
                    language,
                    &about,
                ))
            })
        })
    }
}

/// `hopf model FILE --merge --out DIR`: the shards in `dir` of maps of `model`, checked and
/// merged by `hopf_model::merge_map`; the merged map's data and `map.csv`, `map.svg`.
#[pyfunction]
pub fn merge_map_files<'py>(
    py: Python<'py>,
    model: &NativeModel,
    dir: PathBuf,
) -> PyResult<Bound<'py, PyDict>> {
    let file = model.file.clone();
    let merged = run_long(py, 0, None, move |_| {
        guarded(|| {
            merge_map(&dir, &file.name, &file.text, &file.model)
                .map_err(|e| of_kind(e.kind(), format!("{}: {e}", file.name)))
        })
    })?;
    let (map, x, y) = (&merged.map, &merged.x_name, &merged.y_name);
    let files = map_files(map, &model.file.model.name, x, y).map_err(|e| of_kind(e.kind(), &e))?;
    let d = map_dict(py, map, x, y)?;
    d.set_item("files", files.to_vec())?;
    d.set_item("shards", merged.shards)?;
    Ok(d)
}
