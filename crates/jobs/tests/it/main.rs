//! Tests of `hopf-jobs`: CSV both ways, shard parsing, and every check of a merge.

mod csv;
mod merge;
