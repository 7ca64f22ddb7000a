//! Sharding: `--shard K/N` (1 ≤ K ≤ N) takes the cases with id mod N = K − 1, a deterministic
//! round-robin 1/N of the sweep (neighbouring cases, often of similar cost, go to different
//! shards). The shards of one N are disjoint and together hold every case exactly once.
//!
//! File names in the output directory: `sweep.csv`, `sweep.json`, `.journal.jsonl` without a
//! shard; `sweep-shard-K-of-N.csv`, `sweep-shard-K-of-N.json`, `.journal-shard-K-of-N.jsonl`
//! with one.

use std::fmt;
use std::str::FromStr;

/// Shard K of N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Shard {
    /// K, in 1..=N.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// Whether case `id` belongs to this shard.
    pub fn contains(&self, id: usize) -> bool {
        id % self.count == self.index - 1
    }

    /// Parses the `K-of-N` of a file name such as `sweep-shard-2-of-3.csv`.
    pub fn from_file_name(name: &str) -> Option<Shard> {
        let inner = name.strip_prefix("sweep-shard-")?.strip_suffix(".csv")?;
        let (k, n) = inner.split_once("-of-")?;
        format!("{k}/{n}").parse().ok()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("`{s}` is not a shard: expected K/N with 1 ≤ K ≤ N, e.g. 2/8");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// The stem of the output files: `sweep` or `sweep-shard-K-of-N`.
fn stem(shard: Option<Shard>) -> String {
    match shard {
        None => "sweep".into(),
        Some(s) => format!("sweep-shard-{}-of-{}", s.index, s.count),
    }
}

/// The CSV of a (shard of a) sweep.
pub fn csv_name(shard: Option<Shard>) -> String {
    format!("{}.csv", stem(shard))
}

/// The manifest (sweep identity, case counts) written beside the CSV.
pub fn manifest_name(shard: Option<Shard>) -> String {
    format!("{}.json", stem(shard))
}

/// The journal of finished cases.
pub fn journal_name(shard: Option<Shard>) -> String {
    match shard {
        None => ".journal.jsonl".into(),
        Some(s) => format!(".journal-shard-{}-of-{}.jsonl", s.index, s.count),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shards_of_n_partition_the_cases() {
        let n = 3;
        let shards: Vec<Shard> = (1..=n)
            .map(|k| format!("{k}/{n}").parse().unwrap())
            .collect();
        for id in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.contains(id)).count(), 1, "{id}");
        }
        assert!(shards[0].contains(0) && shards[1].contains(4) && shards[2].contains(8));
    }

    #[test]
    fn shard_syntax_is_checked_and_names_round_trip() {
        for bad in ["0/3", "4/3", "3", "a/b", "1/0", "-1/2"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        let s: Shard = " 2 / 8".parse().unwrap();
        assert_eq!(csv_name(Some(s)), "sweep-shard-2-of-8.csv");
        assert_eq!(Shard::from_file_name(&csv_name(Some(s))), Some(s));
        assert_eq!(Shard::from_file_name("sweep.csv"), None);
        assert_eq!(journal_name(None), ".journal.jsonl");
    }
}
