//! The console's command line (`:` then a command): the operator-script vocabulary typed,
//! plus what only the console does (load, speed, quit). Parsing is exact: every mistake
//! says which word is wrong and what was expected.

use crate::console::command::Speed;
use crate::console::command_line_error::CommandLineError;
use crate::console::load_request::{ACCEPT_CHANGED, LoadRequest};
use crate::math::Real;
use crate::session::{AnswerRule, OperatorAction, ScriptAnswer};
use crate::teacher::{ProceduralTeacherId, UnknownTeacherError};

/// A typed command.
#[derive(Clone, Debug, PartialEq)]
pub enum TypedCommand {
    /// An operator action.
    Act(OperatorAction),
    /// Load a save (after confirmation when episodes are unsaved).
    Load(LoadRequest),
    /// Change the speed.
    Speed(Speed),
    /// Quit (after confirmation when episodes are unsaved).
    Quit,
}

fn bad(command: &str, message: impl Into<String>) -> CommandLineError {
    CommandLineError::Bad {
        command: command.to_string(),
        message: message.into(),
    }
}

/// Parses one command line (a leading `:` is allowed).
pub fn parse_command(line: &str) -> Result<TypedCommand, CommandLineError> {
    let line = line.trim().trim_start_matches(':').trim();
    let mut words = line.split_whitespace();
    let Some(command) = words.next() else {
        return Err(CommandLineError::Empty);
    };
    let rest: Vec<&str> = words.collect();
    match command {
        "inject" => Ok(TypedCommand::Act(OperatorAction::Inject(parse_answer(
            command, &rest,
        )?))),
        "answer" => Ok(TypedCommand::Act(OperatorAction::Answer(parse_answer(
            command, &rest,
        )?))),
        "decline" => none_after(command, &rest, TypedCommand::Act(OperatorAction::Decline)),
        "rule" => match rest.as_slice() {
            ["ask"] => Ok(TypedCommand::Act(OperatorAction::Rule(AnswerRule::Ask))),
            ["decline"] => Ok(TypedCommand::Act(OperatorAction::Rule(AnswerRule::Decline))),
            ["teacher", name] => Ok(TypedCommand::Act(OperatorAction::Rule(
                AnswerRule::Teacher(
                    teacher(name).map_err(|unknown| bad(command, unknown.to_string()))?,
                ),
            ))),
            _ => Err(bad(
                command,
                "rule ask, rule decline or rule teacher NAME (1-4 or ProceduralTeacherN)",
            )),
        },
        "save" => match rest.as_slice() {
            [] => Ok(TypedCommand::Act(OperatorAction::Save(None))),
            _ => Ok(TypedCommand::Act(OperatorAction::Save(Some(
                rest.join(" "),
            )))),
        },
        // The option before or after the path, as `sgim resume` takes it.
        "load" => LoadRequest::from_text(&rest.join(" "))
            .map(TypedCommand::Load)
            .ok_or_else(|| {
                bad(
                    command,
                    format!("load PATH [{ACCEPT_CHANGED}]: name the save to load"),
                )
            }),
        "budget" => match rest.as_slice() {
            [n] => n
                .replace(['_', ','], "")
                .parse::<usize>()
                .map(|n| TypedCommand::Act(OperatorAction::Budget(n)))
                .map_err(|_| bad(command, format!("`{n}` is not a whole number of episodes"))),
            _ => Err(bad(command, "budget N: the total number of episodes")),
        },
        "speed" => match rest.as_slice() {
            ["max"] => Ok(TypedCommand::Speed(Speed::Max)),
            [n] => match n.parse::<u32>() {
                Ok(n) if n > 0 => Ok(TypedCommand::Speed(Speed::PerSecond(n))),
                _ => Err(bad(
                    command,
                    format!("`{n}`: give episodes per second (1 or more) or max"),
                )),
            },
            _ => Err(bad(command, "speed N (episodes per second) or speed max")),
        },
        "quit" | "q" => none_after(command, &rest, TypedCommand::Quit),
        other => Err(CommandLineError::Unknown(other.to_string())),
    }
}

fn none_after(
    command: &str,
    rest: &[&str],
    parsed: TypedCommand,
) -> Result<TypedCommand, CommandLineError> {
    match rest.first() {
        None => Ok(parsed),
        Some(word) => Err(bad(
            command,
            format!("takes nothing after it, found `{word}`"),
        )),
    }
}

/// `1`..`4` stand for `ProceduralTeacher1`..`4`, which may also be typed whole.
fn teacher(name: &str) -> Result<ProceduralTeacherId, UnknownTeacherError> {
    name.parse::<usize>()
        .ok()
        .and_then(ProceduralTeacherId::new)
        .map_or_else(|| name.parse(), Ok)
}

/// `procedure SPACE X Y [| SPACE X Y ...]` or `pointing X Y [X Y ...]`.
fn parse_answer(command: &str, words: &[&str]) -> Result<ScriptAnswer, CommandLineError> {
    match words.split_first() {
        Some((&"procedure", rest)) => {
            let text = rest.join(" ");
            let mut steps = Vec::new();
            for (i, step) in text.split('|').enumerate() {
                let mut parts = step.split_whitespace();
                let Some(space) = parts.next() else {
                    return Err(bad(
                        command,
                        format!("step {}: give a space and its values", i + 1),
                    ));
                };
                let values = parts
                    .map(|w| number(command, w))
                    .collect::<Result<Vec<Real>, _>>()?;
                if values.is_empty() {
                    return Err(bad(
                        command,
                        format!("step {} ({space}): give its values", i + 1),
                    ));
                }
                steps.push((space.to_string(), values));
            }
            Ok(ScriptAnswer::Procedure(steps))
        }
        Some((&"pointing", rest)) => {
            let values = rest
                .iter()
                .map(|w| number(command, w))
                .collect::<Result<Vec<Real>, _>>()?;
            if values.is_empty() || values.len() % 2 != 0 {
                return Err(bad(
                    command,
                    format!(
                        "pointing takes table points as X Y pairs; got {} numbers",
                        values.len()
                    ),
                ));
            }
            Ok(ScriptAnswer::Pointing(
                values.chunks(2).map(|p| [p[0], p[1]]).collect(),
            ))
        }
        _ => Err(bad(
            command,
            format!(
                "{command} procedure SPACE X Y | SPACE X Y ..., or {command} pointing X Y [X Y ...]"
            ),
        )),
    }
}

fn number(command: &str, word: &str) -> Result<Real, CommandLineError> {
    match word
        .trim_matches(|c| c == '(' || c == ')' || c == ',')
        .parse::<Real>()
    {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(bad(command, format!("`{word}` is not a finite number"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_commands_of_the_issue_parse_to_the_script_vocabulary() {
        assert_eq!(
            parse_command(":inject procedure omega1 0.1 0.05 | omega2 -0.1 0"),
            Ok(TypedCommand::Act(OperatorAction::Inject(
                ScriptAnswer::Procedure(vec![
                    ("omega1".into(), vec![0.1, 0.05]),
                    ("omega2".into(), vec![-0.1, 0.0]),
                ])
            )))
        );
        assert_eq!(
            parse_command("answer pointing 0.1 0.2 -0.1 0"),
            Ok(TypedCommand::Act(OperatorAction::Answer(
                ScriptAnswer::Pointing(vec![[0.1, 0.2], [-0.1, 0.0]])
            )))
        );
        assert_eq!(
            parse_command(":decline"),
            Ok(TypedCommand::Act(OperatorAction::Decline))
        );
        assert_eq!(
            parse_command(":rule teacher 3"),
            Ok(TypedCommand::Act(OperatorAction::Rule(
                AnswerRule::Teacher(ProceduralTeacherId::new(3).unwrap())
            )))
        );
        assert_eq!(
            parse_command(":rule ask"),
            Ok(TypedCommand::Act(OperatorAction::Rule(AnswerRule::Ask)))
        );
        assert_eq!(
            parse_command(":save"),
            Ok(TypedCommand::Act(OperatorAction::Save(None)))
        );
        assert_eq!(
            parse_command(":save /tmp/a b.save"),
            Ok(TypedCommand::Act(OperatorAction::Save(Some(
                "/tmp/a b.save".into()
            ))))
        );
        assert_eq!(
            parse_command(":load x.save"),
            Ok(TypedCommand::Load(LoadRequest::of("x.save")))
        );
        // The option before or after the path, which may hold spaces.
        let accepting = Ok(TypedCommand::Load(LoadRequest {
            path: "my runs/x.save".into(),
            accept_changed: true,
        }));
        assert_eq!(
            parse_command(":load my runs/x.save --accept-changed"),
            accepting
        );
        assert_eq!(
            parse_command(":load --accept-changed my runs/x.save"),
            accepting
        );
        assert!(parse_command(":load --accept-changed").is_err());
        assert_eq!(
            parse_command(":budget 30_000"),
            Ok(TypedCommand::Act(OperatorAction::Budget(30_000)))
        );
        assert_eq!(
            parse_command(":speed max"),
            Ok(TypedCommand::Speed(Speed::Max))
        );
        assert_eq!(
            parse_command(":speed 20"),
            Ok(TypedCommand::Speed(Speed::PerSecond(20)))
        );
        assert_eq!(parse_command(":quit"), Ok(TypedCommand::Quit));
    }

    #[test]
    fn mistakes_name_the_word_and_what_was_expected() {
        let message = |line: &str| parse_command(line).map(|_| ()).unwrap_err().to_string();
        assert_eq!(
            message(""),
            "type a command: inject, answer, decline, rule, save, load, budget, speed, quit"
        );
        assert!(message(":fly").starts_with("no command `fly`"));
        assert_eq!(
            message(":inject pointing 0.1"),
            "inject: pointing takes table points as X Y pairs; got 1 numbers"
        );
        assert_eq!(
            message(":inject pointing 0.1 NaN"),
            "inject: `NaN` is not a finite number"
        );
        assert_eq!(
            message(":answer procedure omega1"),
            "answer: step 1 (omega1): give its values"
        );
        assert_eq!(
            message(":answer procedure omega1 1 2 |"),
            "answer: step 2: give a space and its values"
        );
        assert_eq!(
            message(":budget many"),
            "budget: `many` is not a whole number of episodes"
        );
        assert_eq!(
            message(":speed 0"),
            "speed: `0`: give episodes per second (1 or more) or max"
        );
        assert_eq!(
            message(":decline now"),
            "decline: takes nothing after it, found `now`"
        );
        assert!(message(":inject").starts_with("inject: inject procedure SPACE"));
    }
}
