//! A stability map as a sharded job on `hopf-jobs`: its table (`map.csv`, or a shard's with the
//! header in shard 1 only), the record of what produced a shard (the model file's name and a
//! digest of its text, every option), and the merge of the shards back into the whole map.

use std::path::Path;

use hopf_eval::{format_number, MapAxis};
use hopf_jobs::{text_digest, Provenance, Shard, Table};

use crate::error::{Error, Result};
use crate::map::{MapPoint, PointStatus, StabilityMap};
use crate::map_plan::{MapPlan, MapRequest};
use crate::model::Model;

/// The shard files' prefix: `map.shard-I-of-N.csv` and `.json`.
pub const MAP_PREFIX: &str = "map";

/// The columns of a map's table after its two parameters' names.
const COLUMNS: [&str; 5] = [
    "unstable_roots",
    "status",
    "hopf_side",
    "fold_side",
    "hopf_conditions",
];

/// The header of a map's table over the parameters `x_name` and `y_name`.
fn header(x_name: &str, y_name: &str) -> Vec<String> {
    [x_name, y_name]
        .into_iter()
        .chain(COLUMNS)
        .map(str::to_string)
        .collect()
}

/// The CSV table of `map` (rows in order of y) over the parameters `x_name` and `y_name`, with
/// the header if `with_header`.
pub fn map_table(map: &StabilityMap, x_name: &str, y_name: &str, with_header: bool) -> String {
    let mut rows: Vec<&(usize, Vec<MapPoint>)> = map.rows.iter().collect();
    rows.sort_by_key(|(j, _)| *j);
    let lines = rows.into_iter().flat_map(|(j, points)| {
        let y = format_number(map.y.value(*j));
        points.iter().enumerate().map(move |(i, p)| {
            [
                format_number(map.x.value(i)),
                y.clone(),
                p.unstable_roots.map_or(String::new(), |k| k.to_string()),
                p.status.name().to_string(),
                p.hopf_side.to_string(),
                p.fold_side.to_string(),
                u8::from(p.liu_positive).to_string(),
            ]
        })
    });
    let names = header(x_name, y_name);
    hopf_jobs::csv::write_rows(with_header.then_some(&names[..]), lines)
}

/// One axis of a map as a shard records it.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct AxisRecord {
    /// The parameter's name.
    pub name: String,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values.
    pub count: usize,
}

impl AxisRecord {
    fn of(name: &str, axis: &MapAxis) -> AxisRecord {
        AxisRecord {
            name: name.to_string(),
            lo: axis.lo,
            hi: axis.hi,
            count: axis.count,
        }
    }

    /// The axis over the parameter at index `parameter`.
    fn axis(&self, parameter: usize) -> MapAxis {
        MapAxis {
            parameter,
            lo: self.lo,
            hi: self.hi,
            count: self.count,
        }
    }
}

/// What produced a map's shard (`map.shard-I-of-N.json`): shards merge only when every field
/// but `shard` agrees.
#[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct MapRecord {
    /// The version of hopf that wrote it.
    pub hopf: String,
    /// The model file, as named by the caller.
    pub model: String,
    /// A digest of the model file's text (see [`hopf_jobs::text_digest`]).
    pub model_digest: String,
    /// The x axis.
    pub x: AxisRecord,
    /// The y axis.
    pub y: AxisRecord,
    /// The `name=value` assignments, as given.
    pub set: Vec<String>,
    /// The term budget of the exact analysis.
    pub max_terms: f64,
    /// `I/N`.
    pub shard: String,
}

impl MapRecord {
    /// The record of `shard` of the map `plan`, asked for by `request`, of the model file
    /// `model` (its name for the caller) with text `text`.
    pub fn of(
        model: &str,
        text: &str,
        request: &MapRequest,
        plan: &MapPlan,
        shard: Shard,
    ) -> MapRecord {
        MapRecord {
            hopf: env!("CARGO_PKG_VERSION").to_string(),
            model: model.to_string(),
            model_digest: text_digest(text),
            x: AxisRecord::of(&plan.x_name, &plan.x),
            y: AxisRecord::of(&plan.y_name, &plan.y),
            set: request.assignments.to_vec(),
            max_terms: request.max_terms,
            shard: shard.to_string(),
        }
    }
}

impl Provenance for MapRecord {
    const WRITER: &'static str = "a hopf model map";

    fn items(&self) -> usize {
        self.y.count
    }

    fn rows_per_item(&self) -> usize {
        self.x.count
    }
}

/// A merged map: the whole map, its parameters' names and how many shards it came from.
#[derive(Clone, Debug)]
pub struct MergedMap {
    /// The map.
    pub map: StabilityMap,
    /// The x parameter's name.
    pub x_name: String,
    /// The y parameter's name.
    pub y_name: String,
    /// How many shards were merged.
    pub shards: usize,
}

/// The shards in `dir` merged into the whole map of `model`, read from the file named `name`
/// with text `text`: every shard of one command on this file (its name and text), each point
/// where the job puts it (its coordinates as written there).
pub fn merge_map(dir: &Path, name: &str, text: &str, model: &Model) -> Result<MergedMap> {
    let layout = Table {
        prefix: MAP_PREFIX,
        header: &|r: &MapRecord| header(&r.x.name, &r.y.name),
        width: 2 + COLUMNS.len(),
    };
    let merged = hopf_jobs::merge(dir, &layout, |row, slot, record| {
        let (i, j) = (slot % record.x.count, slot / record.x.count);
        let (x, y) = (
            format_number(record.x.axis(0).value(i)),
            format_number(record.y.axis(0).value(j)),
        );
        let f = &row.fields;
        if f[0] != x || f[1] != y {
            return Err(format!(
                "the point ({}, {}) stands where the map has {} = {x}, {} = {y}",
                f[0], f[1], record.x.name, record.y.name
            ));
        }
        read_point(&f[2..]).ok_or_else(|| "not a row of a map".to_string())
    })?;
    let record = merged.provenance;
    if record.model != name || record.model_digest != text_digest(text) {
        return Err(Error::OtherModel {
            dir: dir.to_path_buf(),
            shards_of: record.model,
            given: name.to_string(),
        });
    }
    let x = record
        .x
        .axis(model.parameter_index(&record.x.name, "a shard's record")?);
    let y = record
        .y
        .axis(model.parameter_index(&record.y.name, "a shard's record")?);
    let rows = merged
        .rows
        .chunks(x.count)
        .enumerate()
        .map(|(j, points)| (j, points.to_vec()))
        .collect();
    Ok(MergedMap {
        map: StabilityMap { x, y, rows },
        x_name: record.x.name,
        y_name: record.y.name,
        shards: merged.shards,
    })
}

/// A point from its table fields after the coordinates.
fn read_point(f: &[String]) -> Option<MapPoint> {
    let [count, status, hopf_side, fold_side, liu] = f else {
        return None;
    };
    let side = |t: &str| t.parse::<i8>().ok().filter(|s| (-1..=1).contains(s));
    Some(MapPoint {
        unstable_roots: if count.is_empty() {
            None
        } else {
            Some(count.parse().ok()?)
        },
        status: PointStatus::from_name(status)?,
        hopf_side: side(hopf_side)?,
        fold_side: side(fold_side)?,
        liu_positive: match liu.as_str() {
            "1" => true,
            "0" => false,
            _ => return None,
        },
    })
}
