//! Sessions and what they are made from and kept in: scenarios (RON), the session the
//! callers step, the operator's vocabulary and scripts, the views a front end draws
//! (requests, episodes, interest), and the save format (`save/`).
//!
//! May import: `math`, `space`, `goal`, `procedure`, `world`, `teacher`, `learner`,
//! `eval` and the leaves (`range`, `warning`, `input_file`). Never `run` or a front end:
//! a session is what is stepped, not who steps it.

pub mod answer_baseline;
pub mod answer_effect;
pub mod answer_preview;
pub mod episode_view;
pub mod evaluation_settings;
pub mod interest_view;
pub mod operator_action;
pub mod operator_script;
pub mod request_view;
pub mod save;
pub mod scenario;
pub mod scenario_changes;
pub mod scenario_error;
pub mod script_answer_error;
#[allow(clippy::module_inception)]
pub mod session;
pub mod session_error;
pub mod session_event;
mod session_teachers;
pub mod suggestion_preview;
pub mod unknown_evaluation_mode_error;
pub mod yumi_settings;

pub use evaluation_settings::{EvaluationMode, EvaluationSettings};
pub use operator_action::{AnswerRule, OperatorAction, ScriptAnswer, TimedAction};
pub use operator_script::OperatorScript;
pub use request_view::{RegionView, RequestView};
pub use save::{
    EncodedSave, LoadOptions, OutputMarks, Restored, SaveCheckError, SaveError, SaveHeader,
    SaveRecord, SaveSummary, SaveWorld, SaveWorlds, SaveWriter, SourceChange, WriteError, inspect,
    inspect_with, load, load_with, read_header, read_unchecked, save, save_bytes,
};
pub use scenario::{Scenario, WorldSettings};
pub use scenario_changes::ScenarioChanges;
pub use scenario_error::ScenarioError;
pub use script_answer_error::ScriptAnswerError;
pub use session::{Session, SessionStep};
pub use session_error::SessionError;
pub use session_event::{DeclinedBy, EpisodeReport, SaveReport, SessionEvent};
pub use session_teachers::demo_sets;
pub use yumi_settings::YumiSettings;
