//! Sessions and what they are made from: scenarios (RON) and, later, saves and operator
//! scripts.

pub mod operator_script;
pub mod scenario;
pub mod scenario_error;
#[allow(clippy::module_inception)]
pub mod session;
pub mod yumi_settings;

pub use operator_script::{AnswerRule, OperatorScript, ScriptAction, ScriptAnswer};
pub use scenario::{EvaluationMode, EvaluationSettings, Scenario, WorldSettings};
pub use scenario_error::ScenarioError;
pub use session::{Session, SessionError, SessionEvent};
pub use yumi_settings::YumiSettings;
