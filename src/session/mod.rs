//! Sessions and what they are made from and kept in: scenarios (RON), the session the
//! callers step, saves (RON, written atomically) and operator scripts.

pub mod atomic_write;
pub mod operator_script;
pub mod save;
pub mod save_error;
pub mod scenario;
pub mod scenario_error;
#[allow(clippy::module_inception)]
pub mod session;
pub mod yumi_settings;

pub use operator_script::{AnswerRule, OperatorScript, ScriptAction, ScriptAnswer};
pub use save::{Restored, SaveSummary, inspect, load, save};
pub use save_error::SaveError;
pub use scenario::{EvaluationMode, EvaluationSettings, Scenario, WorldSettings};
pub use scenario_error::ScenarioError;
pub use session::{Session, SessionError, SessionEvent};
pub use yumi_settings::YumiSettings;
