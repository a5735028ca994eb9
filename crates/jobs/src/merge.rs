//! A sharded job on disk: each shard's table and its record of what produced it, written side by
//! side, and one merge, generic over the job's record and row types, that checks the shards
//! belong together and reassembles the rows in O(rows).

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::csv::{read_rows, Row};
use crate::{Error, Result, Shard};

/// What produced a shard: the job's options, saved as JSON beside each shard's table. Two shards
/// merge only when their records agree in every field but `shard`.
pub trait Provenance: Serialize + DeserializeOwned {
    /// Who writes such records, for messages (e.g. `hopf sweep`).
    const WRITER: &'static str;

    /// The items of the whole job, which the shards share out (a sweep's steps, a map's rows).
    fn items(&self) -> usize;

    /// The table rows of one item (1 for a sweep; the points of a grid row for a map).
    fn rows_per_item(&self) -> usize {
        1
    }
}

/// A digest of a job's input text (64-bit FNV-1a, hexadecimal), for its shards' records: a
/// merge then refuses shards made from another text.
///
/// ```
/// assert_eq!(hopf_jobs::text_digest(""), "fnv1a64:cbf29ce484222325");
/// assert_ne!(hopf_jobs::text_digest("a"), hopf_jobs::text_digest("b"));
/// ```
pub fn text_digest(text: &str) -> String {
    let hash = text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("fnv1a64:{hash:016x}")
}

/// The files of one finished shard, `(name, contents)`: its table `PREFIX.shard-I-of-N.csv`
/// and its record `PREFIX.shard-I-of-N.json`.
pub fn shard_files<P: Provenance>(
    prefix: &str,
    shard: Shard,
    table: String,
    record: &P,
) -> [(String, String); 2] {
    let json = serde_json::to_string_pretty(record).expect("a record of plain values serialises");
    [
        (shard.csv_name(prefix), table),
        (shard.record_name(prefix), json + "\n"),
    ]
}

/// A merged job: the record that every shard shares, the number of shards, and every row of
/// the whole job in order.
#[derive(Clone, Debug)]
pub struct Merged<P, R> {
    /// Shard 1's record (every other shard's agrees with it).
    pub provenance: P,
    /// How many shards were merged.
    pub shards: usize,
    /// The rows, in the order of the whole job.
    pub rows: Vec<R>,
}

/// The table layout a merge expects of the shards.
pub struct Table<'a, P> {
    /// The job's file prefix (`sweep`, `map`).
    pub prefix: &'a str,
    /// The header of shard 1's table (the other shards have none, so that their tables
    /// concatenate), from the record.
    pub header: &'a dyn Fn(&P) -> Vec<String>,
    /// Fields per row.
    pub width: usize,
}

/// Merges the shards of the job `table.prefix` in `dir`. Checks, in order: the shard files
/// are `1..=N` of one `N`, each named once; every record reads and agrees with shard 1's in
/// every field but `shard`, and names its own shard; no table is cut short; each holds exactly
/// its share of rows; `read(row, slot, record)` accepts each row at its place `slot` in the
/// whole job (it checks what the row says of its place, e.g. a step or coordinates).
///
/// ```
/// use hopf_jobs::{merge, shard_files, Provenance, Shard, Table};
/// #[derive(serde::Serialize, serde::Deserialize)]
/// struct Count { steps: usize, shard: String }
/// impl Provenance for Count {
///     const WRITER: &'static str = "a counter";
///     fn items(&self) -> usize { self.steps }
/// }
/// let dir = tempfile::tempdir().unwrap();
/// for shard in [Shard { index: 1, count: 2 }, Shard { index: 2, count: 2 }] {
///     let header = if shard.index == 1 { "step\n" } else { "" };
///     let rows: String = shard.items(5).map(|s| format!("{}\n", s + 1)).collect();
///     let record = Count { steps: 5, shard: shard.to_string() };
///     for (name, text) in shard_files("count", shard, format!("{header}{rows}"), &record) {
///         std::fs::write(dir.path().join(name), text).unwrap();
///     }
/// }
/// let table = Table { prefix: "count", header: &|_: &Count| vec!["step".into()], width: 1 };
/// let merged = merge(dir.path(), &table, |row, slot, _| {
///     let step: usize = row.fields[0].parse().map_err(|_| "not a step".to_string())?;
///     if step == slot + 1 { Ok(step) } else { Err(format!("step {step} out of place")) }
/// })?;
/// assert_eq!(merged.rows, [1, 2, 3, 4, 5]);
/// # Ok::<(), hopf_jobs::Error>(())
/// ```
pub fn merge<P, R>(
    dir: &Path,
    table: &Table<'_, P>,
    read: impl Fn(&Row, usize, &P) -> std::result::Result<R, String>,
) -> Result<Merged<P, R>>
where
    P: Provenance,
{
    let shards = list_shards(dir, table.prefix)?;
    let records = shards
        .iter()
        .map(|(shard, _)| read_record::<P>(dir, table.prefix, *shard))
        .collect::<Result<Vec<P>>>()?;
    let first = &records[0];
    let reference = serde_json::to_value(first).expect("a record serialises");
    for ((shard, path), record) in shards.iter().zip(&records) {
        check_agrees(&reference, record, *shard, path)?;
    }
    let per_item = first.rows_per_item();
    let mut rows = Vec::with_capacity(first.items() * per_item);
    for (shard, path) in &shards {
        let text = read_table(path, *shard)?;
        let header = (shard.index == 1).then(|| (table.header)(first));
        let source = path.display().to_string();
        let found = read_rows(&text, &source, header.as_deref(), table.width)?;
        let expected = shard.share(first.items()) * per_item;
        if found.len() != expected {
            return Err(Error::WrongLength {
                path: path.clone(),
                index: shard.index,
                count: shard.count,
                found: found.len(),
                expected,
            });
        }
        let slots = shard
            .items(first.items())
            .flat_map(|item| (0..per_item).map(move |k| item * per_item + k));
        for (row, slot) in found.iter().zip(slots) {
            let value = read(row, slot, first).map_err(|message| Error::BadRow {
                file: source.clone(),
                line: row.line,
                message,
            })?;
            rows.push((slot, value));
        }
    }
    // Each slot came from exactly one shard: the shards are 1..=N of one N.
    rows.sort_unstable_by_key(|(slot, _)| *slot);
    Ok(Merged {
        shards: shards.len(),
        rows: rows.into_iter().map(|(_, r)| r).collect(),
        provenance: records.into_iter().next().expect("at least one shard"),
    })
}

/// The shard tables `PREFIX.shard-I-of-N.csv` in `dir`, in shard order, once every one of
/// `1..=N` is there exactly once and no other `N` or index is.
fn list_shards(dir: &Path, prefix: &str) -> Result<Vec<(Shard, PathBuf)>> {
    let entries = std::fs::read_dir(dir).map_err(|e| Error::Unreadable {
        path: dir.to_path_buf(),
        what: "the shards' directory".to_string(),
        message: e.to_string(),
    })?;
    let mut shards: Vec<(Shard, PathBuf)> = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        let Some((index, count)) = Shard::named_in(&name, prefix) else {
            continue;
        };
        if index == 0 || index > count {
            return Err(Error::BadShardName {
                path: entry.path(),
                index,
                count,
            });
        }
        shards.push((Shard { index, count }, entry.path()));
    }
    let count = shards
        .first()
        .map(|s| s.0.count)
        .ok_or_else(|| Error::NoShards {
            dir: dir.to_path_buf(),
            prefix: prefix.to_string(),
        })?;
    if shards.iter().any(|s| s.0.count != count) {
        return Err(Error::MixedCounts {
            dir: dir.to_path_buf(),
        });
    }
    shards.sort_by_key(|s| s.0.index);
    if let Some(w) = shards.windows(2).find(|w| w[0].0 == w[1].0) {
        // Two names for one shard (`1-of-3` and `01-of-3`).
        return Err(Error::BadShardName {
            path: w[1].1.clone(),
            index: w[1].0.index,
            count,
        });
    }
    let missing: Vec<usize> = (1..=count)
        .filter(|i| !shards.iter().any(|s| s.0.index == *i))
        .collect();
    if !missing.is_empty() {
        return Err(Error::MissingShards {
            dir: dir.to_path_buf(),
            missing,
            count,
        });
    }
    Ok(shards)
}

/// The record of what produced `shard` in `dir`.
fn read_record<P: Provenance>(dir: &Path, prefix: &str, shard: Shard) -> Result<P> {
    let path = dir.join(shard.record_name(prefix));
    let text = std::fs::read_to_string(&path).map_err(|e| Error::Unreadable {
        path: path.clone(),
        what: format!(
            "shard {} of {}'s record of what produced it",
            shard.index, shard.count
        ),
        message: e.to_string(),
    })?;
    serde_json::from_str(&text).map_err(|e| Error::NotARecord {
        path,
        writer: P::WRITER.to_string(),
        message: e.to_string(),
    })
}

/// Whether `record` agrees with shard 1's (`reference`) in every field but `shard`, and names
/// its own shard there.
fn check_agrees<P: Provenance>(
    reference: &serde_json::Value,
    record: &P,
    shard: Shard,
    path: &Path,
) -> Result<()> {
    let value = serde_json::to_value(record).expect("a record serialises");
    let mismatch = |field: &str| Error::Mismatch {
        path: path.to_path_buf(),
        index: shard.index,
        count: shard.count,
        field: field.to_string(),
    };
    let (Some(reference), Some(fields)) = (reference.as_object(), value.as_object()) else {
        return Ok(());
    };
    if let Some(own) = fields.get("shard") {
        if own.as_str() != Some(shard.to_string().as_str()) {
            return Err(mismatch("shard"));
        }
    }
    match reference
        .iter()
        .filter(|(key, _)| *key != "shard")
        .find(|(key, v)| fields.get(*key) != Some(v))
    {
        Some((key, _)) => Err(mismatch(key)),
        None => Ok(()),
    }
}

/// The text of a shard's table, refused if its last line is incomplete (a run cut short).
fn read_table(path: &Path, shard: Shard) -> Result<String> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Unreadable {
        path: path.to_path_buf(),
        what: format!("shard {} of {}", shard.index, shard.count),
        message: e.to_string(),
    })?;
    if !text.is_empty() && !text.ends_with('\n') {
        return Err(Error::CutShort {
            path: path.to_path_buf(),
            index: shard.index,
            count: shard.count,
        });
    }
    Ok(text)
}
