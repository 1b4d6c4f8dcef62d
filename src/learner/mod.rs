//! The learner: episodic memory, the inverse model, procedures, strategies and the interest
//! model that chooses what to practise next.

pub mod episode;
pub mod inverse;
pub mod memory;
pub mod outcome_index;
pub mod procedure;
pub mod strategy;

pub use episode::{Episode, Goal};
pub use memory::Memory;
pub use procedure::{Procedure, ProcedureStep};
pub use strategy::Strategy;
