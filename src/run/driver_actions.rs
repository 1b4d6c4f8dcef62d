//! The driver's part of the operator's script (`Driver` in `driver.rs`): the timed actions
//! due at an episode, applied in order, those whose episode has passed dropped, and the
//! checks of a save an action names.

use std::path::{Path, PathBuf};

use super::Driver;
use crate::learner::{AnswerError, OperatorAnswer};
use crate::range::MAX_EPISODES;
use crate::run::action_error::ActionError;
use crate::run::output_error::OutputError;
use crate::run::path_collision::{PathCollision, same_path};
use crate::session::operator_action::{OperatorAction, ScriptAnswer};
use crate::session::operator_script::{OperatorScript, to_answer};
use crate::session::save::save_writer::SaveWriter;
use crate::session::session_event::{DeclinedBy, SessionEvent};

impl Driver {
    /// Applies the script's actions due at `done`, in order, up to the first that waits
    /// for a request not yet open; whether any was applied. An action that runs an episode
    /// (an injection, an answer) does not end the episode's actions: the others at `done`
    /// follow it, in order.
    pub(super) fn run_scripted(
        &mut self,
        done: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<bool, OutputError> {
        let mut any = false;
        let inbox = self.inbox_mode();
        while let Some(front) = self.queue.front() {
            let pending = self.session.learner().state.pending.is_some();
            // In the inbox nothing waits: an answer applies at its episode to the request
            // it names (or the top one).
            if front.episode != done || (front.waits_for_request() && !pending && !inbox) {
                break;
            }
            let Some(timed) = self.queue.pop_front() else {
                break;
            };
            any = true;
            let answers = timed.action.answers();
            if let Some(journal) = &mut self.journal {
                journal.record(timed.clone())?;
            }
            match self.perform(timed.action, DeclinedBy::Operator, events) {
                Ok(()) => {}
                Err(ActionError::Output(error)) => return Err(error),
                Err(error) => {
                    events.push(SessionEvent::Error(format!(
                        "operator script, episode {done}: {error}"
                    )));
                    if answers {
                        self.decline(DeclinedBy::Refused, events);
                    }
                }
            }
            if self.stopped {
                break;
            }
        }
        Ok(any)
    }

    pub(super) fn perform(
        &mut self,
        action: OperatorAction,
        declined_by: DeclinedBy,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        match action {
            OperatorAction::Inject(answer) => {
                let answer = to_answer(&answer, self.session.world())?;
                if answer == OperatorAnswer::Decline {
                    return Err(AnswerError::Empty.into());
                }
                let number = self.session.inject(answer)?;
                events.push(SessionEvent::Injected { episode: number });
                self.episode_done(number, events)?;
            }
            OperatorAction::Answer(_)
            | OperatorAction::Decline
            | OperatorAction::AnswerRequest(..)
            | OperatorAction::Dismiss(_)
                if self.inbox_mode() =>
            {
                self.perform_in_inbox(action, events)?;
            }
            // By number, in the waiting protocol: there is no inbox to hold the number.
            OperatorAction::AnswerRequest(id, _) | OperatorAction::Dismiss(id) => {
                return Err(AnswerError::NoSuchRequest(id).into());
            }
            OperatorAction::Answer(ScriptAnswer::Decline) | OperatorAction::Decline => {
                if self.session.learner().state.pending.is_none() {
                    return Err(AnswerError::NothingPending.into());
                }
                self.decline(declined_by, events);
            }
            OperatorAction::Answer(answer) => {
                if self.session.learner().state.pending.is_none() {
                    return Err(AnswerError::NothingPending.into());
                }
                let answer = to_answer(&answer, self.session.world())?;
                let before = self.before_answer(&answer, None);
                let answered = self.session.answer(answer)?;
                self.announced = None;
                if let Some(number) = answered {
                    self.answered(number, before, events)?;
                }
            }
            OperatorAction::Save(None) => {
                if self.save.is_none() {
                    return Err(ActionError::NoSaveFile);
                }
                self.write_save(false)?;
                self.push_saved(false, events);
            }
            OperatorAction::Save(Some(path)) => {
                self.check_save_target(Path::new(&path))?;
                let writer = SaveWriter::open(Path::new(&path))?;
                let previous = self.save.replace(writer);
                if let Err(error) = self.write_save(false) {
                    self.save = previous;
                    return Err(error.into());
                }
                if let Some(mut previous) = previous {
                    previous.finish()?;
                }
                self.push_saved(false, events);
            }
            OperatorAction::Stop => {
                self.stopped = true;
                events.push(SessionEvent::Finished);
            }
            OperatorAction::Rule(rule) => {
                self.script = OperatorScript::new(rule, Vec::new());
                events.push(SessionEvent::RuleChanged);
            }
            OperatorAction::Budget(asked) => {
                let done = self.episodes();
                if asked < done || asked > MAX_EPISODES {
                    return Err(ActionError::Budget { asked, done });
                }
                self.session.set_budget(asked);
                events.push(SessionEvent::BudgetChanged(asked));
            }
        }
        Ok(())
    }

    /// The check every save target named while the run goes (the console's `:save PATH`,
    /// a script's or a replayed journal's `Save(Some(PATH))`) passes, as `--save` does
    /// before the run: not the scenario, the benchmark, the operator script, an output of
    /// the run or an operator's journal.
    pub(super) fn check_save_target(&self, path: &Path) -> Result<(), ActionError> {
        let scenario = self.session.scenario();
        let mut inputs: Vec<(&'static str, PathBuf)> = Vec::new();
        let current = self.save.as_ref().map(|s| s.path().to_path_buf());
        // A resumed session's scenario source is its save: saving there is a plain save.
        if !scenario.source.starts_with("embedded:")
            && current
                .as_deref()
                .is_none_or(|save| !same_path(save, Path::new(&scenario.source)))
        {
            inputs.push(("the scenario", PathBuf::from(&scenario.source)));
        }
        if let Some(benchmark) = &scenario.evaluation.benchmark {
            inputs.push(("the benchmark", benchmark.clone()));
        }
        if let Some(script) = &self.provenance.operator_script {
            inputs.push(("the operator script", PathBuf::from(script)));
        }
        let named: Vec<(&'static str, &Path)> = inputs
            .iter()
            .map(|(what, p)| (*what, p.as_path()))
            .collect();
        PathCollision::check(path, &named, &self.out)?;
        Ok(())
    }

    /// Drops scripted actions whose episode has passed, saying which and why: an answer
    /// whose request never opened (the script no longer matches the run), or another
    /// action left behind by one that waited.
    pub(super) fn drop_stale(&mut self, done: usize, events: &mut Vec<SessionEvent>) {
        while let Some(front) = self.queue.front().filter(|a| a.episode < done) {
            let why = if front.action.answers() {
                "found no request to answer there"
            } else {
                "came after an answer that waited for a request that never opened"
            };
            events.push(SessionEvent::Error(format!(
                "operator script, episode {}: {:?} {why}; dropped",
                front.episode, front.action
            )));
            self.queue.pop_front();
        }
    }
}
