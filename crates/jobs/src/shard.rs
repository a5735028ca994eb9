//! `Shard`: one of N interleaved parts of a job, for job arrays, and the names of its files.

use std::fmt;
use std::str::FromStr;

use crate::Error;

/// One of `count` interleaved parts of a job (the steps of a sweep, the rows of a map): shard
/// `index` (1-based) of `count` takes items `index - 1`, `index - 1 + count`, ...
///
/// ```
/// use hopf_jobs::Shard;
/// let shard: Shard = "2/3".parse()?;
/// assert_eq!(shard.items(7).collect::<Vec<_>>(), [1, 4]);
/// assert_eq!(shard.csv_name("map"), "map.shard-2-of-3.csv");
/// assert!("0/3".parse::<Shard>().is_err());
/// # Ok::<(), hopf_jobs::Error>(())
/// ```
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

    /// The items of a job of `total` items that this shard computes, in order.
    pub fn items(self, total: usize) -> impl Iterator<Item = usize> {
        (self.index - 1..total).step_by(self.count)
    }

    /// How many of a job's `total` items this shard computes.
    pub fn share(self, total: usize) -> usize {
        self.items(total).count()
    }

    /// `PREFIX.shard-I-of-N.csv`, the shard's table.
    pub fn csv_name(self, prefix: &str) -> String {
        format!("{prefix}.shard-{}-of-{}.csv", self.index, self.count)
    }

    /// `PREFIX.shard-I-of-N.json`, the record of what produced the shard.
    pub fn record_name(self, prefix: &str) -> String {
        format!("{prefix}.shard-{}-of-{}.json", self.index, self.count)
    }

    /// `(I, N)` from a file name `PREFIX.shard-I-of-N.csv`, unchecked; `None` for another name.
    pub(crate) fn named_in(file: &str, prefix: &str) -> Option<(usize, usize)> {
        let spec = file
            .strip_prefix(prefix)?
            .strip_prefix(".shard-")?
            .strip_suffix(".csv")?;
        let (i, n) = spec.split_once("-of-")?;
        Some((i.parse().ok()?, n.parse().ok()?))
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = Error;

    /// `I/N` with whole numbers `1 <= I <= N`.
    fn from_str(text: &str) -> Result<Shard, Error> {
        let bad = || Error::NotAShard {
            text: text.to_string(),
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}
