//! `Shard`: one of N interleaved parts of a job, for job arrays.

/// One of `count` interleaved parts of a job (the steps of a sweep, the rows of a map): shard `index` (1-based) of `count` takes items `index - 1`,
/// `index - 1 + count`, ...
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// 1-based.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// The whole job.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Whether this shard computes item `step` (0-based).
    pub fn takes(self, step: usize) -> bool {
        step % self.count == self.index - 1
    }
}
