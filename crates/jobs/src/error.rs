//! The error type of `hopf-jobs`: what a shard, a shard file or a merge can get wrong. Messages
//! name files, shards and record fields, never a command-line option.

use std::path::PathBuf;

use hopf_poly::ErrorKind;

/// What can go wrong with a job's shards.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A shard written as text is not `I/N` with `1 <= I <= N`.
    #[error("{text} is not allowed: it must be I/N with whole numbers 1 <= I <= N, e.g. 3/8")]
    NotAShard {
        /// The text as given.
        text: String,
    },
    /// A file or directory could not be read.
    #[error("{}: cannot read {what}: {message}", path.display())]
    Unreadable {
        /// The file or directory.
        path: PathBuf,
        /// What it was to be (`the shards' directory`, `shard 2 of 4's record`).
        what: String,
        /// The system's reason.
        message: String,
    },
    /// No shard files of the job are in the directory.
    #[error("{}: no {prefix}.shard-I-of-N.csv files to merge", dir.display())]
    NoShards {
        /// The directory.
        dir: PathBuf,
        /// The job's file prefix.
        prefix: String,
    },
    /// A shard file's name is not that of a shard (`I` or `N` zero, `I > N`).
    #[error("{}: not a shard file: shard {index} of {count} does not exist (shards are 1 to N)", path.display())]
    BadShardName {
        /// The file.
        path: PathBuf,
        /// `I` as named.
        index: usize,
        /// `N` as named.
        count: usize,
    },
    /// The shard files name different `N`.
    #[error("{}: the shards are of different jobs (their N differ); merge one job at a time", dir.display())]
    MixedCounts {
        /// The directory.
        dir: PathBuf,
    },
    /// Some shards of `1..=N` are missing.
    #[error("{}: shards {} of {count} are missing", dir.display(), list(missing))]
    MissingShards {
        /// The directory.
        dir: PathBuf,
        /// The missing indices.
        missing: Vec<usize>,
        /// `N`.
        count: usize,
    },
    /// A shard's record of what produced it is not one of this job's.
    #[error("{}: not a shard record written by {writer}: {message}", path.display())]
    NotARecord {
        /// The record file.
        path: PathBuf,
        /// Who writes such records (`hopf sweep`).
        writer: String,
        /// Why it could not be read.
        message: String,
    },
    /// Two shards were produced by different commands.
    #[error("{}: shard {index} of {count} came from another command than shard 1: its {field} differs", path.display())]
    Mismatch {
        /// The shard's CSV file.
        path: PathBuf,
        /// The shard.
        index: usize,
        /// `N`.
        count: usize,
        /// The first field of the record that differs (its name in the record).
        field: String,
    },
    /// A shard's last line is incomplete: the run that wrote it was cut short.
    #[error("{}: shard {index} of {count} is cut short: its last line is incomplete", path.display())]
    CutShort {
        /// The shard's CSV file.
        path: PathBuf,
        /// The shard.
        index: usize,
        /// `N`.
        count: usize,
    },
    /// A CSV row could not be read, or does not belong where it stands.
    #[error("{file}: line {line}: {message}")]
    BadRow {
        /// The file (or table) it is in.
        file: String,
        /// Its 1-based line.
        line: u64,
        /// What is wrong with it.
        message: String,
    },
    /// The worker threads could not be started.
    #[error("cannot start {threads} worker threads: {message}")]
    Workers {
        /// Threads asked for.
        threads: usize,
        /// The system's reason.
        message: String,
    },
    /// A shard holds fewer or more rows than its share of the job.
    #[error("{}: shard {index} of {count} holds {found} rows where its share of the job has {expected}: {}", path.display(), if found < expected { "the rest is missing; re-run the shard" } else { "it holds rows of another job" })]
    WrongLength {
        /// The shard's CSV file.
        path: PathBuf,
        /// The shard.
        index: usize,
        /// `N`.
        count: usize,
        /// Rows found.
        found: usize,
        /// Rows expected.
        expected: usize,
    },
}

fn list(items: &[usize]) -> String {
    items
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

impl Error {
    /// Every error of a job's files is bad input: the files are the user's.
    pub fn kind(&self) -> ErrorKind {
        ErrorKind::Input
    }
}

/// Result alias of `hopf-jobs`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
