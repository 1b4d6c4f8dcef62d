//! Scenarios: a RON file naming the world and its settings. Defaults live in code; a file
//! patches them, and anything it gets wrong is refused with the file, line and column.

use std::path::Path;

use ron::extensions::Extensions;
use serde::{Deserialize, Serialize};

use crate::learner::{Algorithm, LearnerSettings, OperatorSettings};
use crate::session::evaluation_settings::EvaluationSettings;
use crate::session::scenario_error::ScenarioError;
use crate::session::yumi_settings::{SettingsProblem, YumiSettings};
use crate::teacher::procedural_teacher_id::PROCEDURAL_TEACHER_COUNT;
use crate::world::planar_arm::{PlanarArm, PlanarArmSettings};
use crate::world::{AnyWorld, YumiWorld};

/// The embedded default scenario: the YuMi arm and the table, SGIM-PB.
pub const DEFAULT_SCENARIO_RON: &str = include_str!("../../scenarios/yumi_sgim_pb.ron");
/// The name the embedded default is reported under.
pub const DEFAULT_SCENARIO_SOURCE: &str = "embedded:scenarios/yumi_sgim_pb.ron";

/// The embedded operator scenario the console opens without one: SGIM-PB, its teachers and
/// the operator's inbox.
pub const OPERATOR_SCENARIO_RON: &str = include_str!("../../scenarios/yumi_operator.ron");
/// The name the embedded operator scenario is reported under.
pub const OPERATOR_SCENARIO_SOURCE: &str = "embedded:scenarios/yumi_operator.ron";

/// Which world a scenario runs in, with its settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum WorldSettings {
    /// An arm before the interactive table: the embedded YuMi unless `urdf` names
    /// another. `Yumi(...)`, its first name, is still read.
    #[serde(alias = "Yumi")]
    Arm(Box<YumiSettings>),
    /// explauto's planar arm.
    PlanarArm(PlanarArmSettings),
}

impl Default for WorldSettings {
    fn default() -> Self {
        Self::Arm(Box::default())
    }
}

/// A scenario: everything a run is made from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Short name, used for run folders.
    pub name: String,
    pub world: WorldSettings,
    pub algorithm: Algorithm,
    /// The seed of the learner's random generator.
    pub seed: u64,
    /// The episode budget of a run, at most [`crate::range::MAX_EPISODES`].
    #[serde(deserialize_with = "crate::range::episode_count")]
    pub episodes: usize,
    /// Episodes between autosaves of a headless run (0: only at the end).
    pub autosave_every: usize,
    /// Seconds the console waits for the operator to answer a request before declining it
    /// (the countdown pauses while the operator types), SPEC 3.
    pub operator_timeout_s: f64,
    /// How the learner asks the operator: `(mode: Inbox, inbox: 5, expire_episodes:
    /// 2000)` by default, or `mode: Wait`, the scripted protocol (SPEC 3).
    pub operator: OperatorSettings,
    /// Learner settings.
    pub learner: LearnerSettings,
    /// Evaluation settings.
    pub evaluation: EvaluationSettings,
    /// Where it was read from (for messages); not part of the file.
    #[serde(skip)]
    pub source: String,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            name: "yumi_sgim_pb".to_string(),
            world: WorldSettings::default(),
            algorithm: Algorithm::SgimPb,
            seed: 0,
            episodes: 25_000,
            autosave_every: 1_000,
            operator_timeout_s: 60.0,
            operator: OperatorSettings::default(),
            learner: LearnerSettings::default(),
            evaluation: EvaluationSettings::default(),
            source: String::new(),
        }
    }
}

impl Scenario {
    /// The embedded default scenario.
    pub fn embedded_default() -> Self {
        Self::from_ron(
            DEFAULT_SCENARIO_RON,
            DEFAULT_SCENARIO_SOURCE,
            Path::new("."),
        )
        // The embedded file writes out the defaults in code (a test holds them equal), so
        // were it ever unreadable, the defaults are the same scenario.
        .unwrap_or_else(|_| Self {
            source: DEFAULT_SCENARIO_SOURCE.to_string(),
            ..Self::default()
        })
    }

    /// The embedded operator scenario (`sgim` and `sgim console` without a scenario).
    pub fn embedded_operator() -> Result<Self, ScenarioError> {
        Self::from_ron(
            OPERATOR_SCENARIO_RON,
            OPERATOR_SCENARIO_SOURCE,
            Path::new("."),
        )
    }

    /// Reads a scenario file; relative paths in it are taken from the file's folder.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let (file, text) = ScenarioError::read(path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_ron(&text, &file, base)
    }

    /// Parses scenario text; `file` names it in messages, `base` resolves relative paths.
    pub fn from_ron(text: &str, file: &str, base: &Path) -> Result<Self, ScenarioError> {
        let options =
            ron::Options::default().with_default_extension(Extensions::UNWRAP_VARIANT_NEWTYPES);
        let mut scenario: Scenario = options
            .from_str(text)
            .map_err(|error| ScenarioError::parse(file, error))?;
        scenario.source = file.to_string();
        if let Some(problem) = scenario.problem() {
            return Err(ScenarioError::Invalid {
                file: file.to_string(),
                position: locate(text, &problem.field),
                field: problem.field,
                message: problem.message,
            });
        }
        if let WorldSettings::Arm(settings) = &mut scenario.world {
            settings.resolve_paths(base);
        }
        if let Some(path) = scenario.evaluation.benchmark.as_mut()
            && path.is_relative()
        {
            *path = base.join(&*path);
        }
        Ok(scenario)
    }

    /// Checks what serde cannot check field by field.
    pub(crate) fn problem(&self) -> Option<SettingsProblem> {
        let world = match &self.world {
            WorldSettings::Arm(settings) => settings.problem(),
            WorldSettings::PlanarArm(settings) => {
                settings.problem().map(|problem| SettingsProblem {
                    field: "world".to_string(),
                    message: problem.to_string(),
                })
            }
        };
        if world.is_some() {
            return world;
        }
        let planar = matches!(self.world, WorldSettings::PlanarArm(_));
        let yumi_only = matches!(
            self.algorithm,
            Algorithm::SgimPb | Algorithm::SgimActs | Algorithm::Teachers
        );
        if planar && yumi_only {
            return Some(SettingsProblem {
                field: "algorithm".to_string(),
                message: format!(
                    "{} needs the YuMi world's teachers; the planar arm runs random-policy, sagg-riac or goal-babbling",
                    self.algorithm.name()
                ),
            });
        }
        if let Some(message) = name_problem(&self.name) {
            return Some(SettingsProblem {
                field: "name".to_string(),
                message,
            });
        }
        if self.evaluation.every == 0 {
            return Some(SettingsProblem {
                field: "evaluation.every".to_string(),
                message: "0 is out of range: evaluate every 1 episode or more".to_string(),
            });
        }
        if !(self.operator_timeout_s.is_finite() && self.operator_timeout_s > 0.0) {
            return Some(SettingsProblem {
                field: "operator_timeout_s".to_string(),
                message: format!(
                    "{} is out of range: give the seconds a request waits, more than 0",
                    self.operator_timeout_s
                ),
            });
        }
        if let Some((field, message)) = self.operator.problem() {
            return Some(SettingsProblem { field, message });
        }
        if let Some(message) = self.learner.inverse.problem() {
            return Some(SettingsProblem {
                field: "learner.inverse.k".to_string(),
                message,
            });
        }
        let procedural = if self.algorithm.uses_procedural_teachers() {
            PROCEDURAL_TEACHER_COUNT
        } else {
            0
        };
        if let Some(message) = self.learner.unknown_teacher(self.algorithm, procedural) {
            return Some(SettingsProblem {
                field: "learner.teachers".to_string(),
                message,
            });
        }
        None
    }

    /// Builds the scenario's world (loading its URDF).
    pub fn build_world(&self) -> Result<AnyWorld, ScenarioError> {
        Ok(match &self.world {
            WorldSettings::Arm(settings) => AnyWorld::Yumi(Box::new(settings.build(&self.source)?)),
            WorldSettings::PlanarArm(settings) => {
                let arm =
                    PlanarArm::new(settings.clone()).map_err(|problem| ScenarioError::Invalid {
                        file: self.source.clone(),
                        position: None,
                        field: "world".to_string(),
                        message: problem.to_string(),
                    })?;
                AnyWorld::PlanarArm(arm)
            }
        })
    }

    /// Builds the scenario's world, which must be the YuMi one.
    pub fn build_yumi_world(&self) -> Result<YumiWorld, ScenarioError> {
        match &self.world {
            WorldSettings::Arm(settings) => settings.build(&self.source),
            WorldSettings::PlanarArm(_) => Err(ScenarioError::Invalid {
                file: self.source.clone(),
                position: None,
                field: "world".to_string(),
                message: "this needs the YuMi world, not the planar arm".to_string(),
            }),
        }
    }
}

/// Longest scenario name: it names run folders and saves.
pub const MAX_NAME_LENGTH: usize = 100;

/// What is wrong with a scenario name, if anything: it names folders under `runs/` and files
/// under `saves/`, so it is a plain file name (letters, digits, `-`, `_`, `.`), never a
/// path and never `.` or `..`.
fn name_problem(name: &str) -> Option<String> {
    let plain = name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if name.is_empty() || name == "." || name == ".." {
        Some(format!(
            "{name:?} cannot name a run folder: give a name of letters and digits"
        ))
    } else if name.len() > MAX_NAME_LENGTH {
        Some(format!(
            "{} characters: a name has at most {MAX_NAME_LENGTH}",
            name.len()
        ))
    } else if !plain {
        Some(format!(
            "{name:?} may hold letters, digits, `-`, `_` and `.` only (it names a run folder)"
        ))
    } else {
        None
    }
}

/// Line and column (1-based) of a dotted field path in RON text: each key is looked for
/// after the previous one, so `world.table.width` finds the `width` inside `table`.
/// `None` when the file does not write the field (its value came from the defaults).
fn locate(text: &str, field: &str) -> Option<(usize, usize)> {
    let mut from = 0;
    let mut found = None;
    for key in field.split('.') {
        let offset = find_key(&text[from..], key)?;
        found = Some(from + offset);
        from += offset + key.len();
    }
    let at = found?;
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = at - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    Some((line, column))
}

/// Byte offset of `key` used as a field name (a whole word followed by `:`) or, for the
/// world variant, as a name followed by `(`.
fn find_key(text: &str, key: &str) -> Option<usize> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(key).map(|(i, _)| i).find(|&i| {
        let before_ok = text[..i].chars().next_back().is_none_or(|c| !is_word(c));
        let after = text[i + key.len()..].trim_start();
        before_ok && (after.starts_with(':') || after.starts_with('('))
    })
}

#[cfg(test)]
#[path = "scenario_tests.rs"]
mod tests;
