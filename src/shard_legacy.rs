//! The map's shard files until `hopf model --map` moves onto `hopf_jobs::merge` (as `sweep` and
//! `regions` have): the file names, the listing and the checks of its merge. To be removed.

use std::path::{Path, PathBuf};

use hopf_jobs::Shard;
use serde::de::DeserializeOwned;

use crate::failure::Failure;

/// `PREFIX.shard-I-of-N.csv`.
pub fn shard_file(prefix: &str, shard: Shard) -> String {
    format!("{prefix}.shard-{}-of-{}.csv", shard.index, shard.count)
}

/// `PREFIX.shard-I-of-N.json`, the record of what produced the shard.
pub fn sidecar_file(prefix: &str, shard: Shard) -> String {
    format!("{prefix}.shard-{}-of-{}.json", shard.index, shard.count)
}

/// The shards `PREFIX.shard-I-of-N.csv` in `dir`, sorted, once every one of `1..=N` is there
/// and all have the same N.
fn list_shards(dir: &Path, prefix: &str) -> Result<ShardFiles, Failure> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        Failure::input(format!(
            "{}: cannot read the shards' directory: {e}",
            dir.display()
        ))
    })?;
    let start = format!("{prefix}.shard-");
    let mut shards: Vec<(Shard, PathBuf)> = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        let Some(spec) = name
            .strip_prefix(start.as_str())
            .and_then(|s| s.strip_suffix(".csv"))
        else {
            continue;
        };
        if let Some((i, n)) = spec.split_once("-of-") {
            if let (Ok(index), Ok(count)) = (i.parse(), n.parse()) {
                shards.push((Shard { index, count }, entry.path()));
            }
        }
    }
    let count = shards.first().map(|s| s.0.count).ok_or_else(|| {
        Failure::input(format!(
            "{}: no {prefix}.shard-I-of-N.csv files to merge",
            dir.display()
        ))
    })?;
    if shards.iter().any(|s| s.0.count != count) {
        return Err(Failure::input(format!(
            "{}: the shards are of different jobs (their N differ); merge one job at a time",
            dir.display()
        )));
    }
    let missing: Vec<String> = (1..=count)
        .filter(|i| !shards.iter().any(|s| s.0.index == *i))
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(Failure::input(format!(
            "{}: shards {} of {count} are missing",
            dir.display(),
            missing.join(", ")
        )));
    }
    shards.sort_by_key(|s| s.0.index);
    Ok(shards)
}

/// The shards of a job and their CSV files, in shard order.
pub type ShardFiles = Vec<(Shard, PathBuf)>;

/// The shards of `dir` ([`list_shards`]) and, in the same order, each one's record of what
/// produced it (`command` names the writer in messages).
pub fn read_shards<T: DeserializeOwned>(
    dir: &Path,
    prefix: &str,
    command: &str,
) -> Result<(ShardFiles, Vec<T>), Failure> {
    let shards = list_shards(dir, prefix)?;
    let records = shards
        .iter()
        .map(|(shard, _)| read_provenance(dir, prefix, *shard, command))
        .collect::<Result<Vec<T>, _>>()?;
    Ok((shards, records))
}

/// The record of what produced `shard` in `dir` (`command` names the writer in messages).
fn read_provenance<T: DeserializeOwned>(
    dir: &Path,
    prefix: &str,
    shard: Shard,
    command: &str,
) -> Result<T, Failure> {
    let path = dir.join(sidecar_file(prefix, shard));
    let text = std::fs::read_to_string(&path).map_err(|e| {
        Failure::input(format!(
            "{}: cannot read shard {} of {}'s record of what produced it: {e}",
            path.display(),
            shard.index,
            shard.count
        ))
    })?;
    serde_json::from_str(&text).map_err(|e| {
        Failure::input(format!(
            "{}: not a shard record written by {command}: {e}",
            path.display()
        ))
    })
}

/// The text of a shard's CSV, refused if its last line is incomplete (a run cut short).
pub fn read_shard_text(path: &Path, shard: Shard) -> Result<String, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::input(format!("{}: cannot read: {e}", path.display())))?;
    if !text.is_empty() && !text.ends_with('\n') {
        return Err(Failure::input(format!(
            "{}: shard {} of {} is cut short: its last line is incomplete",
            path.display(),
            shard.index,
            shard.count
        )));
    }
    Ok(text)
}

/// The name of the first check that fails, in order: what two shards' records differ in.
pub fn first_difference<const N: usize>(checks: [(&'static str, bool); N]) -> Option<&'static str> {
    checks
        .into_iter()
        .find(|(_, same)| !same)
        .map(|(what, _)| what)
}
