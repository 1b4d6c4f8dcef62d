//! Scenarios: a RON file naming the world and its settings. Defaults live in code; a file
//! patches them, and anything it gets wrong is refused with the file, line and column.

use std::path::{Path, PathBuf};

use ron::extensions::Extensions;
use serde::{Deserialize, Serialize};

use crate::learner::{Algorithm, LearnerSettings, OperatorSettings};
use crate::session::scenario_error::ScenarioError;
use crate::session::unknown_evaluation_mode_error::UnknownEvaluationModeError;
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

/// How evaluations are made (SPEC 2.7); written `"nn"` or `"exec"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum EvaluationMode {
    /// The nearest reached outcome to each benchmark point.
    Nn,
    /// Re-executing L(point) for a sample of points.
    Exec,
}

impl TryFrom<String> for EvaluationMode {
    type Error = UnknownEvaluationModeError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        match name.as_str() {
            "nn" => Ok(Self::Nn),
            "exec" => Ok(Self::Exec),
            _ => Err(UnknownEvaluationModeError(name)),
        }
    }
}

impl From<EvaluationMode> for String {
    fn from(mode: EvaluationMode) -> String {
        match mode {
            EvaluationMode::Nn => "nn",
            EvaluationMode::Exec => "exec",
        }
        .to_string()
    }
}

/// Evaluation settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EvaluationSettings {
    /// Episodes between evaluations (and one at episode 0).
    pub every: usize,
    /// Nearest-neighbour or execution.
    pub mode: EvaluationMode,
    /// Benchmark points per space re-executed in `exec` mode.
    #[serde(deserialize_with = "crate::range::sample_size")]
    pub exec_sample: usize,
    /// A CSV benchmark (relative to the scenario's folder) instead of the built-in grids.
    pub benchmark: Option<PathBuf>,
}

impl Default for EvaluationSettings {
    fn default() -> Self {
        Self {
            every: 1_000,
            mode: EvaluationMode::Nn,
            exec_sample: 200,
            benchmark: None,
        }
    }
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
mod tests {
    use super::*;

    /// The defaults in code as the embedded scenario writes them out (the surface and the
    /// left arm, optional so that an own URDF gets its own defaults, written as the
    /// YuMi's).
    fn written_defaults() -> WorldSettings {
        WorldSettings::Arm(Box::new(YumiSettings {
            surface_z: Some(crate::session::yumi_settings::DEFAULT_SURFACE_Z),
            left_arm: Some(true),
            ..YumiSettings::default()
        }))
    }

    #[test]
    fn the_embedded_default_is_the_specified_world() {
        let scenario = Scenario::embedded_default();
        assert_eq!(scenario.world, written_defaults());
        assert_eq!(scenario.name, "yumi_sgim_pb");
        let WorldSettings::Arm(settings) = &scenario.world else {
            panic!("a YuMi world");
        };
        let defaults = YumiSettings::default();
        assert_eq!(
            (settings.surface_height(), settings.mirrored_arm()),
            (defaults.surface_height(), defaults.mirrored_arm())
        );
    }

    #[test]
    fn a_patch_changes_only_what_it_names() {
        let text = "(name: \"small\", world: Yumi(table: (width: 0.5)))";
        let scenario = Scenario::from_ron(text, "patch.ron", Path::new(".")).unwrap();
        let WorldSettings::Arm(settings) = scenario.world else {
            panic!("a YuMi world");
        };
        assert_eq!(settings.table.width, 0.5);
        assert_eq!(settings.table.depth, 0.4);
        assert_eq!(
            settings.start_posture_deg,
            YumiSettings::default().start_posture_deg
        );
    }

    #[test]
    fn an_unknown_field_is_refused_with_its_line_and_column() {
        let text = "(\n  name: \"x\",\n  world: Yumi(tabel: (width: 0.5)),\n)";
        let error = Scenario::from_ron(text, "bad.ron", Path::new(".")).unwrap_err();
        let message = error.to_string();
        assert!(message.starts_with("bad.ron:3:"), "{message}");
        assert!(message.contains("tabel"), "{message}");
    }

    #[test]
    fn a_negative_width_is_refused_with_its_position() {
        let text = "(world: Yumi(table: (width: -0.5)))";
        let message = Scenario::from_ron(text, "neg.ron", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("neg.ron:1:"), "{message}");
        assert!(message.contains("-0.5 is out of range"), "{message}");
    }

    #[test]
    fn an_object_off_the_table_is_refused_naming_the_field_and_its_line() {
        let text = "(\n world: Yumi(\n  table: (\n   object_starts: ((0.5, 0.0), (0.12, 0.0)),\n  ),\n ),\n)";
        let message = Scenario::from_ron(text, "off.ron", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(
            message.starts_with("off.ron:4:4: world.table.object_starts"),
            "{message}"
        );
        assert!(message.contains("(0.5, 0) lies off the table"), "{message}");
    }

    #[test]
    fn the_inverse_rule_defaults_to_the_whole_memory_and_reads_both_values() {
        use crate::learner::InverseRule;
        let read = |text: &str| Scenario::from_ron(text, "rule.ron", Path::new(".")).unwrap();
        assert_eq!(read("()").learner.inverse, InverseRule::WholeMemory);
        assert_eq!(
            Scenario::embedded_default().learner.inverse,
            InverseRule::WholeMemory
        );
        assert_eq!(
            read("(learner: (inverse: Nearest(k: 10)))").learner.inverse,
            InverseRule::Nearest { k: 10 }
        );
        let whole = read("(learner: (inverse: WholeMemory))");
        assert_eq!(whole.learner.inverse, InverseRule::WholeMemory);
        let three = read("(learner: (inverse: Nearest(k: 3)))");
        assert_eq!(three.learner.inverse, InverseRule::Nearest { k: 3 });
        assert_eq!(
            three.learner.max_random_primitives, 4,
            "the rest stays default"
        );
    }

    #[test]
    fn an_unknown_inverse_rule_is_refused_with_its_position() {
        let text = "(\n  learner: (\n    inverse: Closest,\n  ),\n)";
        let message = Scenario::from_ron(text, "rule.ron", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("rule.ron:3:"), "{message}");
        assert!(message.contains("Closest"), "{message}");
        let text = "(learner: (inverse: Nearest(k: 3, far: 2)))";
        let message = Scenario::from_ron(text, "rule.ron", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("rule.ron:1:"), "{message}");
        assert!(message.contains("far"), "{message}");
    }

    #[test]
    fn relative_urdf_and_demos_paths_are_taken_from_the_scenarios_folder() {
        let text = "(world: Yumi(urdf: Some(\"arm.urdf\"), demos: Some(\"demos\")))";
        let scenario = Scenario::from_ron(text, "s.ron", Path::new("lab/arm")).unwrap();
        let WorldSettings::Arm(settings) = scenario.world else {
            panic!("a YuMi world");
        };
        assert_eq!(settings.urdf, Some(PathBuf::from("lab/arm/arm.urdf")));
        assert_eq!(settings.demos, Some(PathBuf::from("lab/arm/demos")));
        let absolute = "(world: Yumi(demos: Some(\"/data/demos\")))";
        let scenario = Scenario::from_ron(absolute, "s.ron", Path::new("lab")).unwrap();
        let WorldSettings::Arm(settings) = scenario.world else {
            panic!("a YuMi world");
        };
        assert_eq!(settings.demos, Some(PathBuf::from("/data/demos")));
        assert_eq!(Scenario::embedded_default().world, written_defaults());
    }

    #[test]
    fn an_episode_count_above_the_bound_is_refused_with_its_position() {
        use crate::range::MAX_EPISODES;
        let read = |text: &str| Scenario::from_ron(text, "runs.ron", Path::new("."));
        assert_eq!(read("(episodes: 0)").unwrap().episodes, 0);
        let most = format!("(episodes: {MAX_EPISODES})");
        assert_eq!(read(&most).unwrap().episodes, MAX_EPISODES);
        let message = read(&format!("(episodes: {})", MAX_EPISODES + 1))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("runs.ron:1:"), "{message}");
        assert!(
            message.contains("100000001 is out of range: expected at most 100000000 episodes"),
            "{message}"
        );
    }

    #[test]
    fn locate_follows_the_dotted_path() {
        let text = "(centre: 1, world: Yumi(table: (centre: (0.3, 0.1))))";
        assert_eq!(locate(text, "world.table.centre"), Some((1, 33)));
        assert_eq!(locate(text, "world.dmp"), None);
    }
}
