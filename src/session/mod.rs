//! Sessions and what they are made from: scenarios (RON) and, later, saves and operator
//! scripts.

pub mod scenario;
pub mod scenario_error;
pub mod yumi_settings;

pub use scenario::{Scenario, WorldSettings};
pub use scenario_error::ScenarioError;
pub use yumi_settings::YumiSettings;
