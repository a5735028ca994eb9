//! `hopf-jobs`: a job split into interleaved shards, for job arrays and clusters: the shards
//! ([`Shard`]), their files (a table and a record of what produced it, [`shard_files`]), one
//! [`merge`] generic over the job's record and row types, and CSV text both ways ([`csv`]), and the worker pool of the process ([`start_workers`]). It
//! knows no domain: the panel's sweeps and charts and the models' maps are its clients.

#![deny(missing_docs)]

pub mod csv;
mod error;
mod merge;
mod shard;
mod workers;

pub use error::{Error, Result};
pub use merge::{merge, shard_files, text_digest, Merged, Provenance, Table};
pub use shard::Shard;
pub use workers::{max_workers, start_workers, Workers};
