//! The keys of the modes in which the operator types: the answer or injection form, the
//! command line and a path. Each key is an action of its mode (`keymap.rs`); every entry is
//! checked at once and the message shown beside it.

use crate::console::command::Command;
use crate::console::command_line::{TypedCommand, parse_command};
use crate::console::form::{Form, FormKind, FormPurpose};
use crate::console::keymap::{
    FORM_KEYS, FormAction, LineAction, action_of, edit_line, line_action,
};
use crate::console::load_request::LoadRequest;
use crate::console::message::Key;
use crate::console::mode::{Mode, PathPurpose};
use crate::console::model::Model;
use crate::session::answer_preview::validate;
use crate::session::{OperatorAction, ScriptAnswer};

/// What declines the form's request: a dismissal of the inbox's request, or the waiting
/// protocol's decline.
pub(super) fn decline_action(purpose: FormPurpose) -> OperatorAction {
    match purpose {
        FormPurpose::Answer(Some(id)) => OperatorAction::Dismiss(id),
        _ => OperatorAction::Decline,
    }
}

impl Model {
    pub(super) fn form_key(&mut self, mut form: Form, key: Key, commands: &mut Vec<Command>) {
        let answering = matches!(form.purpose, FormPurpose::Answer(_));
        match action_of(FORM_KEYS, key) {
            Some(FormAction::Close) => {
                if answering {
                    self.say("form closed; the request stays open (a answers, d declines)");
                }
                return;
            }
            Some(FormAction::Decline) if answering => {
                commands.push(Command::Act(decline_action(form.purpose)));
                return;
            }
            Some(FormAction::Tag(space)) => form.set_tag(space),
            Some(FormAction::ToggleKind) => form.toggle_kind(),
            Some(FormAction::Suggestion) if answering => {
                if let Some(answer) = self.suggestion_of_kind(form.purpose, form.kind) {
                    form = Form::filled(form.purpose, &answer, &self.snapshot.spaces);
                }
            }
            Some(FormAction::AddPoint) => form.add_point(form.crosshair),
            Some(FormAction::RemoveLast) => form.remove_last(),
            Some(FormAction::MoveCrosshair(dx, dy)) => form.move_crosshair(dx, dy),
            Some(FormAction::Submit) => {
                if self.submit_form(&mut form, commands) {
                    return;
                }
            }
            // In a form, other keys are the form's: a `q` does not quit.
            Some(FormAction::Decline | FormAction::Suggestion) | None => {}
        }
        self.mode = Mode::Form(form);
    }

    /// The teacher's suggestion for the form's request in the form's kind (either kind
    /// answers any request), else in the kind the request prefers.
    fn suggestion_of_kind(&self, purpose: FormPurpose, kind: FormKind) -> Option<ScriptAnswer> {
        let FormPurpose::Answer(id) = purpose else {
            return None;
        };
        let request = self.request_for(id)?;
        match (&request.previews, kind) {
            (Some((procedure, _)), FormKind::Procedure) => Some(procedure.answer.clone()),
            (Some((_, pointing)), FormKind::Pointing) => Some(pointing.answer.clone()),
            (None, _) => request.suggestion.clone(),
        }
    }

    /// Enter in the form: a check, then a preview, then (Enter again) the answer sent.
    /// True when it was sent and the form closes.
    fn submit_form(&mut self, form: &mut Form, commands: &mut Vec<Command>) -> bool {
        let answer = form.answer(&self.snapshot.spaces);
        let table = self.snapshot.map.as_ref().map(|m| &m.table);
        if let Err(error) = validate(&answer, &self.snapshot.spaces, table) {
            form.error = Some(error.to_string());
            form.preview = None;
            false
        } else if form.preview.is_some() {
            let action = match form.purpose {
                FormPurpose::Answer(Some(id)) => OperatorAction::AnswerRequest(id, answer),
                FormPurpose::Answer(None) => OperatorAction::Answer(answer),
                FormPurpose::Inject => OperatorAction::Inject(answer),
            };
            commands.push(Command::Act(action));
            self.say("sent");
            true
        } else {
            form.error = None;
            commands.push(Command::Preview(answer));
            false
        }
    }

    pub(super) fn command_key(
        &mut self,
        mut text: String,
        error: Option<String>,
        key: Key,
        commands: &mut Vec<Command>,
    ) {
        match line_action(key) {
            Some(LineAction::Cancel) => return,
            Some(LineAction::Submit) => {
                match parse_command(&text) {
                    Ok(typed) => self.typed(typed, commands),
                    Err(problem) => {
                        self.mode = Mode::CommandLine(text, Some(problem.to_string()));
                    }
                }
                return;
            }
            // Backspace on an empty line leaves it.
            Some(LineAction::Erase) if text.is_empty() => return,
            Some(action) => edit_line(&mut text, &mut self.cursor_back, action),
            None => {}
        }
        let error = if key == Key::Enter { error } else { None };
        self.mode = Mode::CommandLine(text, error);
    }

    fn typed(&mut self, typed: TypedCommand, commands: &mut Vec<Command>) {
        match typed {
            TypedCommand::Act(action) => {
                if let OperatorAction::Inject(answer) | OperatorAction::Answer(answer) = &action {
                    let table = self.snapshot.map.as_ref().map(|m| &m.table);
                    if let Err(error) = validate(answer, &self.snapshot.spaces, table) {
                        self.complain(error.to_string());
                        return;
                    }
                }
                if let OperatorAction::Inject(answer) = &action {
                    let what = match answer {
                        ScriptAnswer::Procedure(steps) => {
                            format!("a procedure of {} steps", steps.len())
                        }
                        ScriptAnswer::Pointing(points) => {
                            format!("a pointing through {} points", points.len())
                        }
                        ScriptAnswer::Decline => "nothing".to_string(),
                    };
                    self.say(format!("queued: {what}, the next episode"));
                }
                commands.push(Command::Act(action));
            }
            TypedCommand::Load(request) => self.load(request, commands),
            TypedCommand::Speed(speed) => {
                self.speed = Some(speed);
                commands.push(Command::Speed(speed));
            }
            TypedCommand::Quit => self.quit(commands, false),
        }
    }

    pub(super) fn path_key(
        &mut self,
        purpose: PathPurpose,
        mut text: String,
        key: Key,
        commands: &mut Vec<Command>,
    ) {
        match line_action(key) {
            Some(LineAction::Cancel) => return,
            Some(LineAction::Submit) if text.trim().is_empty() => {
                self.mode = Mode::Path(purpose, text, Some("type a path".to_string()));
                return;
            }
            Some(LineAction::Submit) => {
                let path = text.trim().to_string();
                match purpose {
                    PathPurpose::SaveAs => {
                        commands.push(Command::Act(OperatorAction::Save(Some(path))));
                        self.say("saving");
                    }
                    // The prompt takes `:load`'s option too; the text is not empty here.
                    PathPurpose::Load => match LoadRequest::from_text(&path) {
                        Some(request) => self.load(request, commands),
                        None => {
                            self.mode = Mode::Path(purpose, text, Some("type a path".to_string()));
                            return;
                        }
                    },
                }
                return;
            }
            Some(action) => edit_line(&mut text, &mut self.cursor_back, action),
            None => {}
        }
        self.mode = Mode::Path(purpose, text, None);
    }
}
