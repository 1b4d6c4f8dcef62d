//! A `--shard` that is not K/N.

use thiserror::Error;

/// The text given for a shard.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("`{0}` is not a shard: write K/N with 1 <= K <= N, e.g. 2/4")]
pub struct ShardError(pub String);
