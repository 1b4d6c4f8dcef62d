//! `--shard K/N`: the K-th of N slices of an experiment's runs, for a scheduler that runs
//! the slices on different machines.

use std::fmt;
use std::str::FromStr;

use crate::experiment::shard_error::ShardError;

/// The K-th (from 1) of N slices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which slice, from 1.
    pub index: usize,
    /// How many slices.
    pub count: usize,
}

impl Shard {
    /// Whether the run at `position` in the plan belongs to this slice. Runs are dealt
    /// round-robin, so that each slice gets its share of every algorithm (the plan lists
    /// an algorithm's seeds together, and algorithms differ in cost).
    pub fn holds(self, position: usize) -> bool {
        position % self.count == self.index - 1
    }

    /// The name of the slice's record file.
    pub fn record_name(self) -> String {
        format!("experiment-shard-{}-of-{}.json", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    fn from_str(text: &str) -> Result<Self, ShardError> {
        let bad = || ShardError(text.to_string());
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_refuse_what_is_not_one() {
        assert_eq!("2/4".parse(), Ok(Shard { index: 2, count: 4 }));
        for bad in ["0/4", "5/4", "1/0", "2", "a/b", "1/2/3", ""] {
            let error = bad.parse::<Shard>().unwrap_err();
            assert!(
                error.to_string().contains("is not a shard"),
                "{bad}: {error}"
            );
        }
    }

    #[test]
    fn the_slices_of_n_cover_every_position_exactly_once() {
        for count in 1..6 {
            for position in 0..40 {
                let holders = (1..=count)
                    .filter(|&index| Shard { index, count }.holds(position))
                    .count();
                assert_eq!(holders, 1, "position {position} of {count} shards");
            }
        }
    }
}
