//! The front end of sharded jobs: `--shard I/N`, and the job layer's errors in the words of
//! the command line (a record's field named by the option that sets it).

use hopf_jobs::{Error, Shard};

use crate::failure::Failure;

/// `--shard I/N` with 1 <= I <= N; the whole job without one.
pub fn parse_shard(text: Option<&str>) -> Result<Shard, Failure> {
    text.map_or(Ok(Shard::WHOLE), |t| {
        t.parse()
            .map_err(|e| Failure::input(format!("--shard {e}")))
    })
}

/// A merge's error as one line: a record field that differs between shards is named by
/// `options` (`(field, what sets it)`, e.g. `("to", "--to")`), and `job` names what the
/// shards make (`sweep`, `map`).
pub fn job_failure(e: &Error, job: &str, options: &[(&str, &str)]) -> Failure {
    match e {
        Error::Mismatch {
            path,
            index,
            count,
            field,
        } => {
            let what = options
                .iter()
                .find(|(f, _)| f == field)
                .map_or(field.as_str(), |(_, w)| w);
            Failure::input(format!(
                "{}: shard {index} of {count} came from another command than shard 1: its {what} \
                 differs; merge the shards of one {job} only",
                path.display()
            ))
        }
        other => Failure::input(other),
    }
}
