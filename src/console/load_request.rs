//! A save the operator asked to load, and whether a world changed since it is accepted.

use std::path::PathBuf;

/// `:load PATH [--accept-changed]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadRequest {
    /// The save.
    pub path: PathBuf,
    /// Carry on with the world's files as they are now when they changed since the save
    /// (`sgim resume --accept-changed`); otherwise such a save is refused, naming the file.
    pub accept_changed: bool,
}

impl LoadRequest {
    /// A load that refuses a changed world.
    pub fn of(path: impl Into<PathBuf>) -> Self {
        Self {
            path: path.into(),
            accept_changed: false,
        }
    }
}
