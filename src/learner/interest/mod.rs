//! The interest model: where progress is being made, per space and strategy.
//!
//! May import: what the learner may; used only by the learner and the views of it.

pub mod interest_model;
pub mod record_log;
pub mod region;
pub mod region_tree;

pub use interest_model::{Choice, ChoiceMode, InterestModel};
pub use record_log::{LoggedPoints, RecordLog};
pub use region_tree::{InterestPoint, Region, RegionTree, TreeFault};
