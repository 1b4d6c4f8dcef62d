//! Sessions and what they are made from and kept in: scenarios (RON), the session the
//! callers step, saves (a RON header and a postcard body, written atomically under a
//! lock) and operator scripts.

pub mod answer_preview;
pub mod atomic_write;
pub mod checksum;
pub mod driver;
pub mod encoded_save;
pub mod episode_view;
mod field_check;
mod history_check;
mod interest_check;
pub mod interest_view;
pub mod journal;
pub mod legacy_save;
mod memory_check;
pub mod operator_action;
pub mod operator_script;
pub mod output_marks;
pub mod postcard_body;
pub mod request_view;
pub mod run_provenance;
pub mod save;
pub mod save_check;
pub mod save_check_error;
pub mod save_error;
pub mod save_file;
pub mod save_frame;
pub mod save_header;
pub mod save_record;
pub mod save_world;
pub mod save_worlds;
pub mod save_writer;
pub mod scenario;
pub mod scenario_changes;
pub mod scenario_error;
pub mod script_answer_error;
#[allow(clippy::module_inception)]
pub mod session;
pub mod session_event;
pub mod write_error;
pub mod yumi_settings;

pub use driver::{ActionError, Driver, DriverSettings, Progress};
pub use encoded_save::EncodedSave;
pub use operator_action::{AnswerRule, OperatorAction, ScriptAnswer, TimedAction};
pub use operator_script::OperatorScript;
pub use output_marks::OutputMarks;
pub use request_view::{RegionView, RequestView};
pub use run_provenance::{BranchOrigin, RunProvenance};
pub use save::{
    Restored, SaveSummary, inspect, inspect_with, load, read_header, read_unchecked, save,
    save_bytes,
};
pub use save_check_error::SaveCheckError;
pub use save_error::SaveError;
pub use save_header::SaveHeader;
pub use save_record::SaveRecord;
pub use save_world::SaveWorld;
pub use save_worlds::SaveWorlds;
pub use save_writer::SaveWriter;
pub use scenario::{EvaluationMode, EvaluationSettings, Scenario, WorldSettings};
pub use scenario_changes::ScenarioChanges;
pub use scenario_error::ScenarioError;
pub use script_answer_error::ScriptAnswerError;
pub use session::{Session, SessionError, SessionStep};
pub use session_event::{DeclinedBy, EpisodeReport, SaveReport, SessionEvent};
pub use write_error::WriteError;
pub use yumi_settings::YumiSettings;
