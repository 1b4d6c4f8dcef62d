//! The learner: episodic memory, the inverse model, procedures, strategies and the interest
//! model that chooses what to practise next.
//!
//! May import: `teacher` (what a teacher gives is part of a strategy), `world`, `procedure`,
//! `goal`, `space` and the leaves. Never `eval`, `session` or above.

pub mod algorithm;
pub mod answer_error;
pub mod episode;
pub mod exploration;
pub mod filed_request;
pub mod inbox;
pub mod inbox_event;
pub mod interest;
pub mod inverse;
pub mod inverse_rule;
#[allow(clippy::module_inception)]
pub mod learner;
pub mod learner_record;
pub mod learner_settings;
pub mod memory;
pub mod operator_request;
pub mod operator_settings;
pub mod outcome_index;
pub mod regression;
pub mod strategy;
pub mod unknown_algorithm_error;

pub use crate::goal::Goal;
pub use crate::procedure::{Procedure, ProcedureStep};
pub use algorithm::Algorithm;
pub use answer_error::AnswerError;
pub use episode::{Episode, EpisodeGoal};
pub use filed_request::FiledRequest;
pub use inbox::Inbox;
pub use inbox_event::{Departure, InboxEvent};
pub use inverse_rule::InverseRule;
pub use learner::{Learner, LearnerState, LearnerStep};
pub use learner_record::{LearnerRecord, MemoryRecord};
pub use learner_settings::{DEFAULT_MIMICRY_NOISE, LEGACY_MIMICRY_NOISE, LearnerSettings};
pub use memory::Memory;
pub use operator_request::{OperatorAnswer, OperatorRequest};
pub use operator_settings::{OperatorMode, OperatorSettings};
pub use strategy::Strategy;
pub use unknown_algorithm_error::UnknownAlgorithmError;
