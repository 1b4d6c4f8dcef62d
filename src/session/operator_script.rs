//! Operator scripts (SPEC 3): in headless runs a RON file takes the operator's part, with
//! actions keyed by episode ([`OperatorAction`]: inject, answer, decline, save, stop, a new
//! rule, a new budget) and a rule for answering requests (fixed answers in order, a
//! procedural teacher's rule, decline, or ask the console's operator). A console session's
//! journal is a script of the same form.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::learner::{OperatorAnswer, OperatorRequest, Procedure, ProcedureStep};
use crate::session::operator_action::{AnswerRule, OperatorAction, ScriptAnswer, TimedAction};
use crate::session::scenario_error::ScenarioError;
use crate::session::script_answer_error::ScriptAnswerError;
use crate::space::OutcomeSpace;
use crate::teacher::ProceduralTeacher;
use crate::world::touch_script::TouchScript;
use crate::world::{AnyWorld, World};

/// An operator script.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperatorScript {
    /// The rule for requests.
    pub answer: AnswerRule,
    /// Actions keyed by episode.
    pub actions: Vec<TimedAction>,
    /// Fixed answers used so far (not part of the file).
    #[serde(skip)]
    used: usize,
}

impl OperatorScript {
    /// Reads a script; errors name the file, line and column.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let (file, text) = ScenarioError::read(path)?;
        let script: Self =
            ron::from_str(&text).map_err(|error| ScenarioError::parse(&file, error))?;
        if let Some((field, message)) = script.problem() {
            return Err(ScenarioError::Invalid {
                file,
                position: None,
                field,
                message,
            });
        }
        Ok(script)
    }

    /// What the script holds that no world could use, checked when it loads so that a run
    /// never meets it half-way: an empty procedure or pointing, one longer than
    /// [`MAX_ANSWER_STEPS`], a number that is not finite.
    fn problem(&self) -> Option<(String, String)> {
        let fixed = match &self.answer {
            AnswerRule::Fixed(answers) => answers.as_slice(),
            _ => &[],
        };
        let answers = fixed
            .iter()
            .enumerate()
            .map(|(i, a)| (format!("answer.Fixed[{i}]"), a));
        let injected = self
            .actions
            .iter()
            .enumerate()
            .filter_map(|(i, a)| match &a.action {
                OperatorAction::Inject(answer) => Some((format!("actions[{i}].Inject"), answer)),
                OperatorAction::Answer(answer) => Some((format!("actions[{i}].Answer"), answer)),
                _ => None,
            });
        if let AnswerRule::Top { every: 0, .. } = self.answer {
            return Some((
                "answer.Top.every".to_string(),
                "0 episodes: answer every 1 episode or more".to_string(),
            ));
        }
        if let Some(found) = answers
            .chain(injected)
            .find_map(|(field, answer)| answer_problem(answer).map(|message| (field, message)))
        {
            return Some(found);
        }
        self.actions
            .iter()
            .enumerate()
            .find_map(|(i, a)| match &a.action {
                OperatorAction::Budget(0) => Some((
                    format!("actions[{i}].Budget"),
                    "a budget of 0 episodes: give the total the run should reach".to_string(),
                )),
                OperatorAction::Save(Some(path)) if path.trim().is_empty() => Some((
                    format!("actions[{i}].Save"),
                    "an empty path: give a file, or None for the run's own save".to_string(),
                )),
                _ => None,
            })
    }

    /// The first part of the script that answers the learner's requests (an answer rule
    /// other than `Decline` or `Ask`, an `Answer` or `Decline` action, an action done while
    /// a request waits, a later such rule), as its field: such a part can only take effect
    /// for a learner with the operator strategies, the only ones that ask.
    pub fn request_use(&self) -> Option<String> {
        let answers = |rule: &AnswerRule| {
            matches!(
                rule,
                AnswerRule::Teacher(_) | AnswerRule::Fixed(_) | AnswerRule::Top { .. }
            )
        };
        if answers(&self.answer) {
            return Some("answer".to_string());
        }
        self.actions
            .iter()
            .enumerate()
            .find_map(|(i, timed)| match &timed.action {
                OperatorAction::Rule(rule) if answers(rule) => Some(format!("actions[{i}].Rule")),
                OperatorAction::Answer(_) => Some(format!("actions[{i}].Answer")),
                OperatorAction::Decline => Some(format!("actions[{i}].Decline")),
                OperatorAction::AnswerRequest(..) => Some(format!("actions[{i}].AnswerRequest")),
                OperatorAction::Dismiss(_) => Some(format!("actions[{i}].Dismiss")),
                _ if timed.while_asking => Some(format!("actions[{i}].while_asking")),
                _ => None,
            })
    }

    /// How many timed actions fall before `episode` (a save's episode count: a run resumed
    /// there never reaches them).
    pub fn actions_before(&self, episode: usize) -> usize {
        self.actions.iter().filter(|a| a.episode < episode).count()
    }

    /// The files the script's `Save(Some(file))` actions save into, with their index.
    pub fn save_files(&self) -> impl Iterator<Item = (usize, &Path)> {
        self.actions
            .iter()
            .enumerate()
            .filter_map(|(i, timed)| match &timed.action {
                OperatorAction::Save(Some(file)) => Some((i, Path::new(file.as_str()))),
                _ => None,
            })
    }

    /// A script of this rule and these actions (a journal).
    pub fn new(answer: AnswerRule, actions: Vec<TimedAction>) -> Self {
        Self {
            answer,
            actions,
            used: 0,
        }
    }

    /// The answer to a request, by the rule (`Ask`, with no one to ask, declines). `Top`
    /// previews the suggestion against the learner, which the script does not see: the
    /// driver answers by it, and here it declines.
    pub fn answer(
        &mut self,
        request: &OperatorRequest,
        world: &AnyWorld,
    ) -> Result<OperatorAnswer, ScriptAnswerError> {
        match &self.answer {
            AnswerRule::Decline | AnswerRule::Ask | AnswerRule::Top { .. } => {
                Ok(OperatorAnswer::Decline)
            }
            AnswerRule::Teacher(id) => {
                let yumi = world.yumi().ok_or(ScriptAnswerError::NeedsTable)?;
                let teacher = ProceduralTeacher::all(yumi.table()).swap_remove(id.index());
                Ok(OperatorAnswer::Procedure(teacher.procedure(&request.goal)))
            }
            AnswerRule::Fixed(answers) => {
                let answer = answers
                    .get(self.used)
                    .cloned()
                    .unwrap_or(ScriptAnswer::Decline);
                self.used += 1;
                to_answer(&answer, world)
            }
        }
    }
}

/// Most steps of a procedure, or points of a pointing, an operator's answer may have: a
/// pointed point becomes five primitives, so 1,000 points run 5,001 primitives (a
/// 2,000-point injection took 0.4 s), where a script of 64 MiB could hold millions and an
/// episode of as many (issue 21).
pub const MAX_ANSWER_STEPS: usize = 1_000;

/// An answer's length if it is beyond [`MAX_ANSWER_STEPS`]: (what, how many).
fn too_long(answer: &ScriptAnswer) -> Option<(&'static str, usize)> {
    match answer {
        ScriptAnswer::Procedure(steps) if steps.len() > MAX_ANSWER_STEPS => {
            Some(("procedure steps", steps.len()))
        }
        ScriptAnswer::Pointing(points) if points.len() > MAX_ANSWER_STEPS => {
            Some(("pointed points", points.len()))
        }
        _ => None,
    }
}

/// A scripted answer as the learner takes it: space names resolved, pointing turned into a
/// policy by inverse kinematics; an answer longer than [`MAX_ANSWER_STEPS`] is refused
/// first, however it came (a script, the console, a journal).
pub fn to_answer(
    answer: &ScriptAnswer,
    world: &AnyWorld,
) -> Result<OperatorAnswer, ScriptAnswerError> {
    if let Some((what, count)) = too_long(answer) {
        return Err(ScriptAnswerError::TooLong {
            what,
            count,
            limit: MAX_ANSWER_STEPS,
        });
    }
    match answer {
        ScriptAnswer::Decline => Ok(OperatorAnswer::Decline),
        ScriptAnswer::Procedure(steps) => {
            let spaces = world.spaces();
            let steps = steps
                .iter()
                .enumerate()
                .map(|(i, (name, point))| {
                    Ok(ProcedureStep {
                        space: space_named(spaces, name).ok_or_else(|| {
                            ScriptAnswerError::UnknownSpaceName {
                                step: i + 1,
                                name: name.clone(),
                            }
                        })?,
                        point: point.clone(),
                    })
                })
                .collect::<Result<Vec<_>, ScriptAnswerError>>()?;
            Ok(OperatorAnswer::Procedure(Procedure(steps)))
        }
        ScriptAnswer::Pointing(points) => {
            let yumi = world.yumi().ok_or(ScriptAnswerError::NeedsTable)?;
            if let Some((i, point)) = points
                .iter()
                .enumerate()
                .find(|(_, p)| !yumi.table().contains(**p))
            {
                return Err(ScriptAnswerError::OffTable {
                    point: i + 1,
                    at: *point,
                });
            }
            TouchScript::through(yumi, points)
                .map(OperatorAnswer::Policy)
                .ok_or(ScriptAnswerError::Unreachable)
        }
    }
}

/// What makes a scripted answer unusable in any world, if anything.
pub(crate) fn answer_problem(answer: &ScriptAnswer) -> Option<String> {
    if let Some((what, count)) = too_long(answer) {
        return Some(format!(
            "{count} {what}: an answer may have at most {MAX_ANSWER_STEPS}"
        ));
    }
    match answer {
        ScriptAnswer::Decline => None,
        ScriptAnswer::Procedure(steps) if steps.is_empty() => {
            Some("an empty procedure: give at least one (space, point) step".to_string())
        }
        ScriptAnswer::Procedure(steps) => steps.iter().enumerate().find_map(|(i, (_, point))| {
            (point.is_empty() || !point.iter().all(|v| v.is_finite()))
                .then(|| format!("step {}: the point {point:?} must be finite numbers", i + 1))
        }),
        ScriptAnswer::Pointing(points) if points.is_empty() => {
            Some("an empty pointing: give at least one table point".to_string())
        }
        ScriptAnswer::Pointing(points) => points.iter().enumerate().find_map(|(i, p)| {
            (!p.iter().all(|v| v.is_finite()))
                .then(|| format!("point {}: {p:?} must be finite numbers", i + 1))
        }),
    }
}

fn space_named(spaces: &[OutcomeSpace], name: &str) -> Option<usize> {
    spaces.iter().position(|s| s.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn script(text: &str) -> OperatorScript {
        ron::from_str(text).unwrap()
    }

    #[test]
    fn a_script_answers_requests_by_its_rule_its_answers_or_what_it_does_while_asked() {
        let quiet = script(
            "(answer: Decline, actions: [(episode: 5, action: Inject(Pointing([(0.1, 0.0)]))), (episode: 9, action: Stop)])",
        );
        assert_eq!(quiet.request_use(), None);
        assert_eq!(script("(answer: Ask)").request_use(), None);
        for (text, field) in [
            ("(answer: Teacher(\"ProceduralTeacher1\"))", "answer"),
            ("(answer: Fixed([Decline]))", "answer"),
            (
                "(actions: [(episode: 3, action: Stop), (episode: 4, action: Decline)])",
                "actions[1].Decline",
            ),
            (
                "(actions: [(episode: 4, action: Answer(Pointing([(0.1, 0.0)])))])",
                "actions[0].Answer",
            ),
            (
                "(actions: [(episode: 4, action: Rule(Teacher(\"ProceduralTeacher2\")))])",
                "actions[0].Rule",
            ),
            (
                "(actions: [(episode: 4, action: Stop, while_asking: true)])",
                "actions[0].while_asking",
            ),
        ] {
            assert_eq!(script(text).request_use().as_deref(), Some(field), "{text}");
        }
    }

    #[test]
    fn actions_before_an_episode_and_the_files_saved_into_are_counted() {
        let script = script(
            "(actions: [(episode: 9, action: Stop), (episode: 2, action: Save(Some(\"a.save\"))), (episode: 5, action: Save(None))])",
        );
        assert_eq!(script.actions_before(5), 1);
        assert_eq!(script.actions_before(10), 3);
        assert_eq!(
            script.save_files().collect::<Vec<_>>(),
            vec![(1, Path::new("a.save"))]
        );
    }

    #[test]
    fn an_answer_beyond_the_steps_bound_is_refused_however_it_comes() {
        let world = crate::session::Scenario::embedded_default()
            .build_world()
            .unwrap();
        let long = ScriptAnswer::Pointing(vec![[0.1, 0.1]; MAX_ANSWER_STEPS + 1]);
        assert_eq!(
            to_answer(&long, &world).unwrap_err(),
            ScriptAnswerError::TooLong {
                what: "pointed points",
                count: MAX_ANSWER_STEPS + 1,
                limit: MAX_ANSWER_STEPS
            }
        );
        let steps = vec![("omega0".to_string(), vec![0.0, 0.0]); MAX_ANSWER_STEPS + 1];
        let message = answer_problem(&ScriptAnswer::Procedure(steps)).unwrap();
        assert_eq!(
            message,
            "1001 procedure steps: an answer may have at most 1000"
        );
    }
}
