//! The interest points recorded since a save last took them: what an appending save
//! writes of the interest model (issue 20). A region tree is a pure function of the points
//! added to it in order, so a save holds the trees whole once (its base) and then only the
//! points recorded since, which a load adds again in the same order; rewriting every tree
//! at every autosave cost a million-episode run hundreds of gigabytes.
//!
//! The log is bookkeeping for saves, not part of what the model is: two models with the
//! same trees are equal whatever their logs, and a clone starts a log of its own (a new
//! `lineage`), so a save writer that followed one model never appends the points of
//! another.

use std::sync::atomic::{AtomicU64, Ordering};

use crate::math::Real;

/// Points kept before the log gives up and says it lost them: a session nobody saves with
/// an appending writer must not grow without bound (about 40 MB of points at this cap); a
/// writer then writes its next save whole.
pub const MAX_LOGGED: usize = 1 << 20;

/// Sources of a fresh lineage number, unique in the process.
static LINEAGES: AtomicU64 = AtomicU64::new(1);

/// The points recorded since the log was last trimmed, one after another.
#[derive(Debug)]
pub struct RecordLog {
    /// Which model's log this is: new for every model made, read or cloned.
    lineage: u64,
    /// Sequence number of the first point kept (points before it were taken or lost).
    start: u64,
    /// The tree of each point kept.
    trees: Vec<u32>,
    /// The progress of each point kept.
    progress: Vec<Real>,
    /// The coordinates of the points kept, one after another (each its tree's dimensions).
    units: Vec<Real>,
    /// The number of coordinates of each point kept.
    dims: Vec<u32>,
}

/// The points of a log from a sequence number on, as a save writes them.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LoggedPoints {
    /// The tree of each point.
    pub trees: Vec<u32>,
    /// The progress of each point.
    pub progress: Vec<Real>,
    /// The coordinates of every point, one after another.
    pub units: Vec<Real>,
}

impl LoggedPoints {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.trees.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.trees.is_empty()
    }
}

impl Default for RecordLog {
    fn default() -> Self {
        Self {
            lineage: LINEAGES.fetch_add(1, Ordering::Relaxed),
            start: 0,
            trees: Vec::new(),
            progress: Vec::new(),
            units: Vec::new(),
            dims: Vec::new(),
        }
    }
}

impl Clone for RecordLog {
    /// A log of its own: the clone's points are not the original's.
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl PartialEq for RecordLog {
    /// Logs do not take part in the model's equality (see the module's note).
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl RecordLog {
    /// Which model's log this is.
    pub fn lineage(&self) -> u64 {
        self.lineage
    }

    /// The sequence number the next point will have: points recorded since the log began.
    pub fn end(&self) -> u64 {
        self.start + self.trees.len() as u64
    }

    /// Logs a point of tree `tree`.
    pub fn push(&mut self, tree: usize, unit: &[Real], progress: Real) {
        if self.trees.len() >= MAX_LOGGED {
            self.forget_before(self.end());
        }
        self.trees.push(tree as u32);
        self.progress.push(progress);
        self.units.extend_from_slice(unit);
        self.dims.push(unit.len() as u32);
    }

    /// The points from sequence number `from` on, if the log still holds them all.
    pub fn since(&self, from: u64) -> Option<LoggedPoints> {
        if from < self.start || from > self.end() {
            return None;
        }
        let skip = (from - self.start) as usize;
        let unit_skip = self.units_of(skip);
        Some(LoggedPoints {
            trees: self.trees[skip..].to_vec(),
            progress: self.progress[skip..].to_vec(),
            units: self.units[unit_skip..].to_vec(),
        })
    }

    /// Drops the points before sequence number `until` (a save holds them now).
    pub fn forget_before(&mut self, until: u64) {
        let until = until.clamp(self.start, self.end());
        let drop = (until - self.start) as usize;
        let unit_drop = self.units_of(drop);
        self.trees.drain(..drop);
        self.progress.drain(..drop);
        self.dims.drain(..drop);
        self.units.drain(..unit_drop);
        self.start = until;
    }

    /// The coordinates held by the first `points` points kept.
    fn units_of(&self, points: usize) -> usize {
        self.dims[..points].iter().map(|&d| d as usize).sum()
    }
}
