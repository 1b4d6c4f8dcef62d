//! The one driver of a session (issue 11): headless runs, `sgim bench` and the console's
//! worker step it. It owns the session, the run's outputs (SPEC 5), its save writer
//! (autosaves, saves on demand) and the operator's part: the script's timed actions and
//! answer rule, the live operator's actions (journaled), the fallbacks when an answer is
//! refused. It is stepped one unit at a time, so a caller can interleave anything between
//! episodes; it never writes to the terminal (problems are [`SessionEvent::Error`]s).

use std::collections::VecDeque;
use std::path::PathBuf;
use std::time::Instant;

use crate::math::Real;
use crate::run::action_error::ActionError;
use crate::run::journal::Journal;
use crate::run::output_error::OutputError;
use crate::run::request_tally::RequestTally;
use crate::run::run_outputs::{OutputStart, RunOutputs};
use crate::run::run_provenance::RunProvenance;
use crate::run::run_summary::{RunSummary, write_run_summary};
use crate::session::operator_action::{AnswerRule, OperatorAction, TimedAction};
use crate::session::operator_script::OperatorScript;
use crate::session::request_view::RequestView;
use crate::session::save::save_writer::SaveWriter;
use crate::session::session::{Session, SessionStep};
use crate::session::session_event::{DeclinedBy, SessionEvent};
use crate::world::World;

/// Replacements remembered for answers to follow (a person's form stays open for far fewer
/// filings).
const REPLACEMENTS_KEPT: usize = 4_096;

/// Where and how a driven session writes, and who takes the operator's part.
#[derive(Clone, Debug)]
pub struct DriverSettings {
    /// The run's folder.
    pub out: PathBuf,
    /// Start the CSV files anew (with the session's history) or continue them from a
    /// save's marks (a resumed run in its own folder).
    pub start: OutputStart,
    /// The operator's script (timed actions and the answer rule); without one, requests
    /// are declined, unless `live`.
    pub operator: Option<OperatorScript>,
    /// A person answers: with the rule `Ask`, requests wait for [`Driver::apply`]; every
    /// action applied is journaled into the run folder.
    pub live: bool,
    /// Save every how many episodes (0: only at the end), when the run has a save.
    pub save_every: usize,
    /// Save before the first episode, so the save matches this run's outputs from the
    /// start (a new run over an older save of the same name).
    pub save_at_start: bool,
    /// The script's file and the save branched from, for `summary.json`.
    pub provenance: RunProvenance,
}

/// What a step did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress {
    /// Something happened (an episode, an evaluation, an action, a request answered).
    Ran,
    /// A request waits for the live operator.
    Waiting,
    /// The budget is spent and evaluated, or the run was stopped.
    Finished,
}

/// A session being driven.
pub struct Driver {
    session: Session,
    outputs: RunOutputs,
    save: Option<SaveWriter>,
    out: PathBuf,
    script: OperatorScript,
    queue: VecDeque<TimedAction>,
    journal: Option<Journal>,
    live: bool,
    save_every: usize,
    save_seconds: Real,
    started: Instant,
    start_episodes: usize,
    provenance: RunProvenance,
    refused: usize,
    /// The open request, explained, once announced (previewed in a live session): made
    /// once when it opens, not at every snapshot.
    announced: Option<RequestView>,
    /// Requests filed and answerable.
    requests: RequestTally,
    /// The inbox's requests, explained (previewed in a live session) when filed, in the
    /// inbox's order.
    inbox_views: Vec<RequestView>,
    /// Requests filed that a rule answering each request (`Teacher`, `Fixed`) answers next.
    rule_queue: VecDeque<usize>,
    /// The episode count at which the `Top` rule last looked at the inbox.
    top_tried_at: Option<usize>,
    /// Requests answered in the run (what `Top`'s `max` counts), the resumed part included.
    answers_given: usize,
    /// Which request replaced which (same region): an answer to a replaced request goes to
    /// its replacement, so a person's answer typed while the inbox moved is not lost.
    replaced_by: std::collections::BTreeMap<usize, usize>,
    stopped: bool,
}

impl Driver {
    /// Opens the run's outputs (writing the session's history into a fresh folder), starts
    /// the journal of a live session, and saves at once when asked to.
    pub fn new(
        session: Session,
        settings: DriverSettings,
        save: Option<SaveWriter>,
    ) -> Result<Self, OutputError> {
        let spaces = session.world().spaces().to_vec();
        let mut outputs = RunOutputs::open(&settings.out, &spaces, &settings.start)?;
        let start_episodes = session.learner().memory().len();
        if settings.start == OutputStart::Fresh {
            for (number, episode) in session.learner().memory().episodes().iter().enumerate() {
                outputs.episode(session.learner(), number, episode)?;
            }
            for evaluation in session.evaluations() {
                outputs.evaluation(evaluation)?;
            }
        }
        let script = settings.operator.unwrap_or_else(|| {
            let rule = if settings.live {
                AnswerRule::Ask
            } else {
                AnswerRule::Decline
            };
            OperatorScript::new(rule, Vec::new())
        });
        let mut actions = script.actions.clone();
        // Stable: actions of one episode keep their order.
        actions.sort_by_key(|a| a.episode);
        let queue = actions
            .into_iter()
            .filter(|a| a.episode >= start_episodes)
            .collect();
        let journal = match (&settings.start, settings.live) {
            (_, false) => None,
            (OutputStart::Continue(_), true) => Some(Journal::resume(
                &settings.out,
                script.answer.clone(),
                start_episodes,
            )?),
            (OutputStart::Fresh, true) => {
                Some(Journal::start(&settings.out, script.answer.clone())?)
            }
        };
        let mut driver = Self {
            session,
            outputs,
            save,
            out: settings.out,
            script: OperatorScript::new(script.answer, Vec::new()),
            queue,
            journal,
            live: settings.live,
            save_every: settings.save_every,
            save_seconds: 0.0,
            started: Instant::now(),
            start_episodes,
            provenance: settings.provenance,
            refused: 0,
            announced: None,
            requests: RequestTally::default(),
            inbox_views: Vec::new(),
            rule_queue: VecDeque::new(),
            top_tried_at: None,
            answers_given: 0,
            replaced_by: std::collections::BTreeMap::new(),
            stopped: false,
        };
        driver.answers_given = driver
            .session
            .learner()
            .memory()
            .episodes()
            .iter()
            .filter(|e| e.operator_made && e.goal.is_some())
            .count();
        driver.explain_inbox();
        if settings.save_at_start && driver.save.is_some() {
            driver.write_save(false)?;
        }
        Ok(driver)
    }

    /// One unit of work: a due evaluation, else the script's actions due now, else one
    /// learner step (an episode, or a request the rule answers or the operator must).
    pub fn step(&mut self, events: &mut Vec<SessionEvent>) -> Result<Progress, OutputError> {
        if self.stopped {
            return Ok(Progress::Finished);
        }
        if self.evaluate_if_due(events)? {
            return Ok(Progress::Ran);
        }
        let done = self.episodes();
        if done >= self.session.budget() {
            return Ok(Progress::Finished);
        }
        self.drop_stale(done, events);
        if self.run_scripted(done, events)? {
            return Ok(Progress::Ran);
        }
        if self.inbox_mode() && self.answer_inbox_by_rule(done, events)? {
            return Ok(Progress::Ran);
        }
        match self.session.step() {
            SessionStep::Episode(number) => {
                self.inbox_changed(events);
                self.episode_done(number, events)?;
                if self.inbox_mode() && self.has_operator() {
                    self.requests.sample_inbox(self.session.inbox().len());
                }
                Ok(Progress::Ran)
            }
            SessionStep::Evaluation(evaluation) => {
                self.outputs.evaluation(&evaluation)?;
                self.outputs.flush()?;
                events.push(SessionEvent::Evaluated(evaluation));
                Ok(Progress::Ran)
            }
            SessionStep::Finished => Ok(Progress::Finished),
            SessionStep::AwaitingOperator(request) => {
                if self.announced.is_none() {
                    let (learner, world) = (self.session.learner(), self.session.world());
                    let view = if self.live {
                        RequestView::previewed(&request, learner, world)
                    } else {
                        RequestView::of(&request, learner, world)
                    };
                    self.requests.count(done, view.answerable);
                    events.push(SessionEvent::RequestOpened(Box::new(view.clone())));
                    self.announced = Some(view);
                }
                if self.run_scripted(done, events)? {
                    return Ok(Progress::Ran);
                }
                if self.live && self.script.answer == AnswerRule::Ask {
                    return Ok(Progress::Waiting);
                }
                self.answer_by_rule(events)?;
                Ok(Progress::Ran)
            }
        }
    }

    /// Applies a live operator action between episodes (after a due evaluation, so an
    /// action at a multiple of `every` never skips it) and journals it with the episode
    /// count it was applied at. A refused action changes nothing.
    pub fn apply(
        &mut self,
        action: OperatorAction,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        if self.stopped {
            return Err(ActionError::Stopped);
        }
        self.evaluate_if_due(events)?;
        let runs_an_episode = matches!(
            action,
            OperatorAction::Inject(_)
                | OperatorAction::Answer(_)
                | OperatorAction::AnswerRequest(..)
        );
        let budget = self.session.budget();
        if runs_an_episode && self.episodes() >= budget {
            return Err(ActionError::BudgetSpent(budget));
        }
        // A save is journaled as a save into the run's own file: a replay must not write
        // over the file the console saved to.
        let journaled = match &action {
            OperatorAction::Save(_) => OperatorAction::Save(None),
            other => other.clone(),
        };
        let timed = TimedAction {
            episode: self.episodes(),
            while_asking: self.session.learner().state.pending.is_some() && !action.answers(),
            action: journaled,
        };
        self.perform(action, DeclinedBy::Operator, events)?;
        if let Some(journal) = &mut self.journal {
            journal.record(timed)?;
        }
        Ok(())
    }

    /// Ends the run: the last evaluation (a stopped run still ends on one), the final save,
    /// the end-of-run files (figures, `policy_sizes.csv`, `summary.json`).
    pub fn finish(mut self) -> Result<(Session, RunSummary), OutputError> {
        let done = self.episodes();
        if self.session.evaluations().last().map(|e| e.episode) != Some(done) {
            let evaluation = self.session.evaluate();
            self.outputs.evaluation(&evaluation)?;
            self.session.push_evaluation(evaluation);
        }
        self.outputs.flush()?;
        if self.save.is_some() {
            self.write_save(false)?;
        }
        if let Some(save) = &mut self.save {
            save.finish()?;
        }
        let save_bytes = self.save.as_ref().map_or(0, SaveWriter::bytes_written);
        let seconds = self.started.elapsed().as_secs_f64();
        let summary = write_run_summary(
            &self.session,
            self.outputs.folder(),
            self.start_episodes,
            (seconds, self.save_seconds, save_bytes),
            &self.provenance,
            self.has_operator().then_some(&self.requests),
        )?;
        Ok((self.session, summary))
    }
}

#[path = "driver_actions.rs"]
mod actions;
#[path = "driver_inbox.rs"]
mod inbox;
#[path = "driver_outputs.rs"]
mod outputs;
#[path = "driver_rules.rs"]
mod rules;
#[path = "driver_views.rs"]
mod views;

#[cfg(test)]
#[path = "driver_tests.rs"]
mod tests;
