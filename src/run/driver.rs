//! The one driver of a session (issue 11): headless runs, `sgim bench` and the console's
//! worker step it. It owns the session, the run's outputs (SPEC 5), its save writer
//! (autosaves, saves on demand) and the operator's part: the script's timed actions and
//! answer rule, the live operator's actions (journaled), the fallbacks when an answer is
//! refused. It is stepped one unit at a time, so a caller can interleave anything between
//! episodes; it never writes to the terminal (problems are [`SessionEvent::Error`]s).

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::learner::{AnswerError, Departure, InboxEvent, OperatorAnswer, OperatorMode, Strategy};
use crate::math::Real;
use crate::range::MAX_EPISODES;
use crate::run::action_error::ActionError;
use crate::run::journal::Journal;
use crate::run::output_error::OutputError;
use crate::run::path_collision::{PathCollision, same_path};
use crate::run::request_tally::RequestTally;
use crate::run::run_outputs::{OutputStart, RunOutputs};
use crate::run::run_provenance::RunProvenance;
use crate::run::run_summary::{RunSummary, write_run_summary};
use crate::session::answer_baseline::AnswerBaseline;
use crate::session::answer_effect::AnswerEffect;
use crate::session::answer_preview::{AnswerPreview, preview};
use crate::session::episode_view::EpisodeView;
use crate::session::operator_action::{AnswerRule, OperatorAction, ScriptAnswer, TimedAction};
use crate::session::operator_script::{OperatorScript, to_answer};
use crate::session::request_view::RequestView;
use crate::session::save::save_writer::SaveWriter;
use crate::session::script_answer_error::ScriptAnswerError;
use crate::session::session::{Session, SessionStep};
use crate::session::session_event::{DeclinedBy, EpisodeReport, SaveReport, SessionEvent};
use crate::session::suggestion_preview::{nearer_preview, suggestion_previews};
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

    /// The session.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// Episodes in the memory.
    pub fn episodes(&self) -> usize {
        self.session.learner().memory().len()
    }

    /// The inbox's requests, explained, best ranked first.
    pub fn inbox(&self) -> &[RequestView] {
        &self.inbox_views
    }

    /// The open request, explained, if one waits (the waiting protocol).
    pub fn pending_request(&self) -> Option<RequestView> {
        let request = self.session.learner().state.pending.as_ref()?;
        match &self.announced {
            Some(view) if view.request == *request => Some(view.clone()),
            _ => Some(RequestView::of(
                request,
                self.session.learner(),
                self.session.world(),
            )),
        }
    }

    /// What `answer` would do now, without executing it.
    pub fn preview(&self, answer: &ScriptAnswer) -> Result<AnswerPreview, ScriptAnswerError> {
        preview(answer, self.session.learner(), self.session.world())
    }

    /// Episode `number` replayed for drawing (the YuMi world only).
    pub fn episode_view(&self, number: usize) -> Option<EpisodeView> {
        let yumi = self.session.world().yumi()?;
        EpisodeView::of(number, self.session.learner(), yumi)
    }

    /// The answer rule.
    pub fn rule(&self) -> &AnswerRule {
        &self.script.answer
    }

    /// The save file, if the session has one.
    pub fn save_path(&self) -> Option<&Path> {
        self.save.as_ref().map(|s| s.path())
    }

    /// The run's folder.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// The journal, in a live session.
    pub fn journal(&self) -> Option<&Journal> {
        self.journal.as_ref()
    }

    /// Whether the run was stopped.
    pub fn stopped(&self) -> bool {
        self.stopped
    }

    /// Answers refused by the learner (and declined instead) so far.
    pub fn refused(&self) -> usize {
        self.refused
    }

    fn evaluate_if_due(&mut self, events: &mut Vec<SessionEvent>) -> Result<bool, OutputError> {
        if !self.session.evaluation_due() {
            return Ok(false);
        }
        let evaluation = self.session.evaluate();
        self.session.push_evaluation(evaluation.clone());
        self.outputs.evaluation(&evaluation)?;
        self.outputs.flush()?;
        events.push(SessionEvent::Evaluated(evaluation));
        Ok(true)
    }

    /// Drops scripted actions whose episode has passed, saying which and why: an answer
    /// whose request never opened (the script no longer matches the run), or another
    /// action left behind by one that waited.
    fn drop_stale(&mut self, done: usize, events: &mut Vec<SessionEvent>) {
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

    /// The script's actions still waiting for their episode: at the end of a run, the ones
    /// it never reached.
    pub fn unapplied(&self) -> Vec<&TimedAction> {
        self.queue.iter().collect()
    }

    /// Applies the script's actions due at `done`, in order, up to the first that waits
    /// for a request not yet open; whether any was applied. An action that runs an episode
    /// (an injection, an answer) does not end the episode's actions: the others at `done`
    /// follow it, in order.
    fn run_scripted(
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

    fn perform(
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
    fn check_save_target(&self, path: &Path) -> Result<(), ActionError> {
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

    /// An answer or dismissal in the inbox: by number, or (the vocabulary of the waiting
    /// protocol, `Answer` and `Decline`) the best-ranked request. An answer to a request
    /// replaced meanwhile goes to its replacement; to one gone for good, it runs as an
    /// injection.
    fn perform_in_inbox(
        &mut self,
        action: OperatorAction,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        match action {
            OperatorAction::Answer(ScriptAnswer::Decline) | OperatorAction::Decline => {
                let id = self.top_request().ok_or(AnswerError::NothingPending)?;
                self.dismiss(id, events)?;
            }
            OperatorAction::Answer(answer) => {
                let id = self.top_request().ok_or(AnswerError::NothingPending)?;
                let answer = to_answer(&answer, self.session.world())?;
                self.answer_request(id, answer, events)?;
            }
            OperatorAction::AnswerRequest(id, ScriptAnswer::Decline)
            | OperatorAction::Dismiss(id) => {
                self.dismiss(id, events)?;
            }
            OperatorAction::AnswerRequest(id, answer) => {
                let answer = to_answer(&answer, self.session.world())?;
                match self.open_request(id) {
                    Some(open) => {
                        if open != id {
                            events.push(SessionEvent::Error(format!(
                                "request #{id} was replaced by #{open} (same region): the answer goes to #{open}"
                            )));
                        }
                        self.answer_request(open, answer, events)?;
                    }
                    // Gone for good (expired or pushed out): what the operator made still
                    // runs, as an injection.
                    None => {
                        let number = self.session.inject(answer)?;
                        events.push(SessionEvent::Error(format!(
                            "request #{id} left the inbox before the answer arrived: it ran as an injection"
                        )));
                        events.push(SessionEvent::Injected { episode: number });
                        self.episode_done(number, events)?;
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// The rule answers the open request; an answer the learner refuses is declined.
    fn answer_by_rule(&mut self, events: &mut Vec<SessionEvent>) -> Result<(), OutputError> {
        let Some(request) = self.session.learner().state.pending.clone() else {
            return Ok(());
        };
        let answer = match self.script.answer {
            AnswerRule::Top { max, .. } => Ok(self
                .nearer_suggestion(&request)
                .filter(|_| self.answers_given < max)
                .unwrap_or(OperatorAnswer::Decline)),
            _ => self.script.answer(&request, self.session.world()),
        };
        let answered = answer.and_then(|answer| {
            let before = self.before_answer(&answer, None);
            let number = self.session.answer(answer)?;
            Ok(number.map(|number| (number, before)))
        });
        match answered {
            Ok(Some((number, before))) => {
                self.announced = None;
                self.answered(number, before, events)?;
            }
            Ok(None) => {
                self.announced = None;
                events.push(SessionEvent::Declined(DeclinedBy::Rule));
            }
            Err(error) => {
                if self.refused == 0 {
                    events.push(SessionEvent::Error(format!(
                        "operator rule: answer refused ({error}); declining"
                    )));
                }
                self.decline(DeclinedBy::Refused, events);
            }
        }
        Ok(())
    }

    /// Whether the learner asks through the inbox.
    fn inbox_mode(&self) -> bool {
        self.session.scenario().operator.mode == OperatorMode::Inbox
    }

    /// Whether the learner has the operator strategies.
    fn has_operator(&self) -> bool {
        self.session
            .learner()
            .strategies()
            .contains(&Strategy::OperatorProcedure)
    }

    /// The open request answering for `id`: itself, or the request that replaced it (and
    /// so on); `None` once the line ended in an expiry or a push-out.
    fn open_request(&self, mut id: usize) -> Option<usize> {
        let inbox = self.session.inbox();
        for _ in 0..=self.replaced_by.len() {
            if inbox.iter().any(|r| r.id == id) {
                return Some(id);
            }
            id = *self.replaced_by.get(&id)?;
        }
        None
    }

    /// The inbox's best-ranked request.
    fn top_request(&self) -> Option<usize> {
        self.session.inbox().first().map(|r| r.id)
    }

    /// Explains every request of the inbox anew (a resumed inbox, whose views were not
    /// kept).
    fn explain_inbox(&mut self) {
        let (learner, world) = (self.session.learner(), self.session.world());
        self.inbox_views = self
            .session
            .inbox()
            .iter()
            .map(|filed| Self::explained(filed, learner, world))
            .collect();
    }

    /// An inbox request explained, without its previews: a filing happens every few
    /// episodes, and previewing each (two executions and an inverse kinematics search,
    /// about 7 ms) slowed the console's learner to 0.72 of its pace without the operator
    /// (`sgim bench console`); [`Driver::preview_inbox`] previews the requests that stay.
    fn explained(
        filed: &crate::learner::FiledRequest,
        learner: &crate::learner::Learner,
        world: &crate::world::AnyWorld,
    ) -> RequestView {
        RequestView::of(&filed.request, learner, world).in_inbox(filed)
    }

    /// Previews the teacher's suggestion, in both kinds, of up to `most` inbox requests
    /// not previewed yet, best ranked first; how many it previewed. The console's worker
    /// calls it when it publishes a snapshot, so the cost is bounded by the snapshot rate,
    /// whatever the rate of filings.
    pub fn preview_inbox(&mut self, most: usize) -> usize {
        let mut done = 0;
        for index in 0..self.inbox_views.len() {
            if done >= most {
                break;
            }
            let view = &self.inbox_views[index];
            let Some(filed) = view.filed.as_ref().filter(|_| view.previews.is_none()) else {
                continue;
            };
            let (learner, world) = (self.session.learner(), self.session.world());
            let previewed = RequestView::previewed(&filed.request, learner, world).in_inbox(filed);
            self.inbox_views[index] = previewed;
            done += 1;
        }
        done
    }

    /// Takes what happened to the inbox: explains the requests filed (counting them),
    /// forgets those gone, and says both.
    fn inbox_changed(&mut self, events: &mut Vec<SessionEvent>) {
        let changes = self.session.take_inbox_events();
        if changes.is_empty() {
            return;
        }
        for change in changes {
            match change {
                InboxEvent::Filed(filed) => {
                    let view =
                        Self::explained(&filed, self.session.learner(), self.session.world());
                    self.requests.count(filed.filed_at, view.answerable);
                    if self.script.answer.answers_each() {
                        self.rule_queue.push_back(filed.id);
                    }
                    self.inbox_views.push(view.clone());
                    events.push(SessionEvent::RequestFiled(Box::new(view)));
                }
                InboxEvent::Left(filed, departure) => {
                    self.inbox_views.retain(|v| v.id() != Some(filed.id));
                    if let Departure::Replaced(by) = departure {
                        self.replaced_by.insert(filed.id, by);
                        // The oldest replacements are long answered or gone: the map
                        // stays small however long the run.
                        while self.replaced_by.len() > REPLACEMENTS_KEPT {
                            self.replaced_by.pop_first();
                        }
                    }
                    if matches!(
                        departure,
                        Departure::Expired | Departure::PushedOut | Departure::Replaced(_)
                    ) {
                        self.requests.expired += 1;
                    }
                    events.push(SessionEvent::RequestLeft {
                        id: filed.id,
                        departure,
                    });
                }
            }
        }
        let order: Vec<usize> = self.session.inbox().iter().map(|r| r.id).collect();
        self.inbox_views
            .sort_by_key(|v| v.id().and_then(|id| order.iter().position(|o| *o == id)));
    }

    /// Answers the inbox's request `id`; its episode runs now.
    fn answer_request(
        &mut self,
        id: usize,
        answer: OperatorAnswer,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        let before = self.before_answer(&answer, Some(id));
        let answered = self.session.answer_request(id, answer)?;
        self.inbox_changed(events);
        if let Some(number) = answered {
            self.answered(number, before, events)?;
        }
        Ok(())
    }

    /// What an answer is measured against, read before it runs, for the request it
    /// answers (the inbox's `id`, or the open one).
    fn before_answer(&self, answer: &OperatorAnswer, id: Option<usize>) -> Option<AnswerBaseline> {
        let learner = self.session.learner();
        let request = match id {
            Some(id) => &learner.inbox().iter().find(|f| f.id == id)?.request,
            None => learner.state.pending.as_ref()?,
        };
        Some(AnswerBaseline::read(learner, request, answer))
    }

    /// An answer's episode `number` ran: counted, said, and what it did measured.
    fn answered(
        &mut self,
        number: usize,
        before: Option<AnswerBaseline>,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        self.answers_given += 1;
        events.push(SessionEvent::Answered { episode: number });
        self.episode_done(number, events)?;
        let effect = before.and_then(|b| AnswerEffect::measure(self.session.learner(), number, &b));
        if let Some(effect) = effect {
            events.push(SessionEvent::AnswerLanded(Box::new(effect)));
        }
        Ok(())
    }

    /// Dismisses the inbox's request `id`.
    fn dismiss(&mut self, id: usize, events: &mut Vec<SessionEvent>) -> Result<(), ActionError> {
        self.session.dismiss(id)?;
        self.inbox_changed(events);
        Ok(())
    }

    /// The rules' part in the inbox, before the learner's step: a rule answering each
    /// request answers the next one filed; `Top` answers the best-ranked request it can
    /// build at every multiple of its `every`. Whether an answer ran.
    fn answer_inbox_by_rule(
        &mut self,
        done: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<bool, OutputError> {
        while let Some(id) = self.rule_queue.pop_front() {
            let Some(filed) = self.session.inbox().iter().find(|r| r.id == id).cloned() else {
                continue;
            };
            let answered = self
                .script
                .answer(&filed.request, self.session.world())
                .map_err(ActionError::from)
                .and_then(|answer| self.answer_request(id, answer, events));
            self.rule_refused(answered, events)?;
            return Ok(true);
        }
        let AnswerRule::Top { every, max } = self.script.answer else {
            return Ok(false);
        };
        let due = done > 0 && done.is_multiple_of(every) && self.top_tried_at != Some(done);
        if !due || self.answers_given >= max {
            return Ok(false);
        }
        self.top_tried_at = Some(done);
        let ranked: Vec<_> = self.session.inbox().to_vec();
        for filed in ranked {
            if let Some(answer) = self.nearer_suggestion(&filed.request) {
                let answered = self.answer_request(filed.id, answer, events);
                self.rule_refused(answered, events)?;
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// An answer by rule that the learner refused is said once, and counted.
    fn rule_refused(
        &mut self,
        answered: Result<(), ActionError>,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        match answered {
            Ok(()) => Ok(()),
            Err(ActionError::Output(error)) => Err(error),
            Err(error) => {
                if self.refused == 0 {
                    events.push(SessionEvent::Error(format!(
                        "operator rule: answer refused ({error})"
                    )));
                }
                self.refused += 1;
                Ok(())
            }
        }
    }

    /// The procedural teacher's suggestion for `request`, in the kind whose preview lands
    /// nearer the goal (the preferred kind when both land alike or neither reaches the
    /// goal's space), made now against the learner as it stands; `None` when neither kind
    /// can be built.
    fn nearer_suggestion(
        &self,
        request: &crate::learner::OperatorRequest,
    ) -> Option<OperatorAnswer> {
        let (learner, world) = (self.session.learner(), self.session.world());
        let previews = suggestion_previews(request, learner, world)?;
        let chosen = nearer_preview(&previews, request.strategy == Strategy::OperatorPolicy)?;
        to_answer(&chosen.answer, world).ok()
    }

    fn decline(&mut self, by: DeclinedBy, events: &mut Vec<SessionEvent>) {
        if by == DeclinedBy::Refused {
            self.refused += 1;
        }
        // Declining an open request cannot be refused; were it, the next step would ask
        // again and be declined again.
        let _ = self.session.answer(OperatorAnswer::Decline);
        self.announced = None;
        events.push(SessionEvent::Declined(by));
    }

    fn episode_done(
        &mut self,
        number: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        let learner = self.session.learner();
        let Some(episode) = learner.memory().episodes().get(number) else {
            return Ok(());
        };
        self.outputs.episode(learner, number, episode)?;
        let spaces = self.session.world().spaces();
        let goal = episode.goal.as_ref();
        let goal_distance = goal.and_then(|g| {
            let reached = episode.outcome.point(g.goal.space)?;
            Some(spaces.get(g.goal.space)?.distance(&g.goal.point, reached))
        });
        let region = goal.and_then(|g| {
            let tree = learner
                .state
                .interest
                .tree(g.goal.space, episode.strategy)?;
            Some(tree.leaf_at(&spaces.get(g.goal.space)?.normalise(&g.goal.point)))
        });
        events.push(SessionEvent::Episode(EpisodeReport {
            number,
            strategy: episode.strategy,
            strategy_name: learner.strategy_name(episode.strategy),
            goal: goal.map(|g| g.goal.clone()),
            choice: goal.map(|g| g.choice),
            region,
            outcomes: episode.outcome.points.clone(),
            goal_distance,
            policy_size: episode.policy.len(),
            duration_s: episode.outcome.duration_s,
            operator_made: episode.operator_made,
            cancelled: episode.outcome.cancelled.is_some(),
        }));
        let every = self.save_every;
        if every > 0 && (number + 1).is_multiple_of(every) && self.save.is_some() {
            self.write_save(true)?;
            self.push_saved(true, events);
        }
        Ok(())
    }

    fn push_saved(&self, behind: bool, events: &mut Vec<SessionEvent>) {
        if let Some(save) = &self.save {
            events.push(SessionEvent::Saved(SaveReport {
                path: save.path().to_path_buf(),
                episodes: self.episodes(),
                seconds: self.save_seconds,
                behind,
            }));
        }
    }

    /// Writes a save recording where the outputs stand, `behind` (an autosave: encoded
    /// here, written on the writer's thread) or at once.
    fn write_save(&mut self, behind: bool) -> Result<(), OutputError> {
        let Some(writer) = self.save.as_mut() else {
            return Ok(());
        };
        let saving = Instant::now();
        let marks = self.outputs.marks()?;
        let save = writer.encode(&self.session, Some(&self.out), &marks)?;
        // The save holds the interest points logged so far (appended or in its base).
        self.session.forget_logged_points(save.points_through());
        if behind {
            writer.write_behind(save)?;
        } else {
            writer.write_encoded(save)?;
        }
        self.save_seconds += saving.elapsed().as_secs_f64();
        Ok(())
    }
}

#[cfg(test)]
#[path = "driver_tests.rs"]
mod tests;
