//! `hopf-jobs`: a job split into interleaved shards, for job arrays and clusters. It knows no
//! domain: the panel's sweeps and charts and the models' maps are its clients.

#![deny(missing_docs)]

mod shard;

pub use shard::Shard;
