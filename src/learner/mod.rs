//! The learner: episodic memory, the inverse model, procedures, strategies and the interest
//! model that chooses what to practise next.

pub mod outcome_index;
