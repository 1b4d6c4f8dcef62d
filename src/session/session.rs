//! A session: a scenario's world, learner, teachers and evaluation schedule, stepped by
//! its caller (the console between frames, headless runs in a loop, tests directly).

use crate::eval::benchmark::Benchmark;
use crate::eval::evaluation::{Evaluation, evaluate_execution, evaluate_nearest};
use crate::learner::{
    AnswerError, FiledRequest, InboxEvent, Learner, LearnerState, LearnerStep, OperatorAnswer,
    OperatorRequest,
};
use crate::session::evaluation_settings::EvaluationMode;
use crate::session::save::source_change::SourceChange;
use crate::session::save::source_digest::SourceDigest;
use crate::session::scenario::Scenario;
use crate::session::session_error::SessionError;
use crate::session::session_teachers::teachers;
use crate::world::{AnyWorld, World};

/// What one step of a session did (the driver turns these into
/// [`crate::session::SessionEvent`]s).
#[derive(Clone, Debug, PartialEq)]
pub enum SessionStep {
    /// An episode ran; its number in the memory.
    Episode(usize),
    /// An evaluation was made.
    Evaluation(Evaluation),
    /// The learner waits for the operator's answer.
    AwaitingOperator(OperatorRequest),
    /// The episode budget is spent (and the final evaluation made).
    Finished,
}

/// A running session.
pub struct Session {
    scenario: Scenario,
    world: AnyWorld,
    learner: Learner,
    benchmark: Benchmark,
    evaluations: Vec<Evaluation>,
    budget: usize,
    sources: Vec<SourceDigest>,
    accepted_changes: Vec<SourceChange>,
}

impl Session {
    /// Sets up the scenario's world, teachers, learner and benchmark.
    pub fn new(scenario: Scenario) -> Result<Self, SessionError> {
        let world = scenario.build_world()?;
        // Every file read to build the session, in the order read, for the save's digests.
        let mut files = world
            .yumi()
            .map(|w| w.arm().files.clone())
            .unwrap_or_default();
        let benchmark = match (&scenario.evaluation.benchmark, &world) {
            (Some(path), _) => {
                files.push(path.clone());
                Benchmark::from_csv(path, world.spaces())?
            }
            (None, AnyWorld::Yumi(_)) => Benchmark::yumi(world.spaces())?,
            (None, AnyWorld::PlanarArm(_)) => Benchmark::planar(world.spaces())?,
        };
        let (policy_teachers, procedural_teachers) = teachers(&scenario, &world, &mut files)?;
        let sources = digests(&files)?;
        let learner = Learner::new(
            &world,
            scenario.algorithm,
            scenario.learner.clone(),
            policy_teachers,
            procedural_teachers,
            scenario.seed,
        )
        .with_operator(scenario.operator.clone());
        // The "teachers" reference replays every demonstration once, then stops.
        let budget = match learner.demonstration_count() {
            Some(count) => count,
            None => scenario.episodes,
        };
        Ok(Self {
            scenario,
            world,
            learner,
            benchmark,
            evaluations: Vec::new(),
            budget,
            sources,
            accepted_changes: Vec::new(),
        })
    }

    /// A session continued from a state: the scenario's world and teachers, the given
    /// learner state, evaluation history and budget. The state is trusted: a save's is
    /// checked against the world first ([`crate::session::save::load`]).
    pub fn restore(
        scenario: Scenario,
        state: LearnerState,
        evaluations: Vec<Evaluation>,
        budget: usize,
    ) -> Result<Self, SessionError> {
        Ok(Self::new(scenario)?.with_restored(state, evaluations, budget))
    }

    /// This fresh session continued from a save's state (checked against this session's
    /// world by the caller), evaluation history and budget.
    pub fn with_restored(
        mut self,
        state: LearnerState,
        evaluations: Vec<Evaluation>,
        budget: usize,
    ) -> Self {
        self.learner.set_state(state);
        self.evaluations = evaluations;
        self.budget = budget;
        self
    }

    /// One step: an evaluation when one is due, else an episode (or the operator request
    /// it waits on), or `Finished` once the budget is spent and evaluated.
    pub fn step(&mut self) -> SessionStep {
        let done = self.learner.memory().len();
        if self.evaluation_due() {
            let evaluation = self.evaluate();
            self.evaluations.push(evaluation.clone());
            return SessionStep::Evaluation(evaluation);
        }
        if done >= self.budget {
            return SessionStep::Finished;
        }
        match self.learner.step(&self.world) {
            LearnerStep::Episode(number) => SessionStep::Episode(number),
            LearnerStep::AwaitingOperator(request) => SessionStep::AwaitingOperator(request),
        }
    }

    /// Whether an evaluation is due before anything else happens: at every multiple of the
    /// scenario's `every` and at the budget, once.
    pub fn evaluation_due(&self) -> bool {
        let done = self.learner.memory().len();
        let last = self.evaluations.last().map(|e| e.episode);
        let due = done.is_multiple_of(self.scenario.evaluation.every) || done >= self.budget;
        due && last != Some(done)
    }

    /// The open operator request, if the learner waits on one.
    pub fn pending_request(&self) -> Option<&OperatorRequest> {
        self.learner.state.pending.as_ref()
    }

    /// Evaluates the memory now, in the scenario's mode.
    pub fn evaluate(&self) -> Evaluation {
        let memory = self.learner.memory();
        let episode = memory.len();
        match self.scenario.evaluation.mode {
            EvaluationMode::Nn => evaluate_nearest(memory, &self.benchmark, episode),
            EvaluationMode::Exec => evaluate_execution(
                memory,
                &self.world,
                &self.benchmark,
                self.scenario.evaluation.exec_sample,
                self.scenario.seed,
                episode,
            ),
        }
    }

    /// Answers the open operator request.
    pub fn answer(&mut self, answer: OperatorAnswer) -> Result<Option<usize>, AnswerError> {
        self.learner.answer(&self.world, answer)
    }

    /// Answers the inbox's request `id` (its episode's number; `None` for a `Decline`,
    /// which dismisses it).
    pub fn answer_request(
        &mut self,
        id: usize,
        answer: OperatorAnswer,
    ) -> Result<Option<usize>, AnswerError> {
        self.learner.answer_request(&self.world, id, answer)
    }

    /// Dismisses the inbox's request `id`.
    pub fn dismiss(&mut self, id: usize) -> Result<(), AnswerError> {
        self.learner.dismiss(&self.world, id)
    }

    /// The inbox's open requests, best ranked first.
    pub fn inbox(&self) -> &[FiledRequest] {
        self.learner.inbox()
    }

    /// What happened to the inbox since the last call.
    pub fn take_inbox_events(&mut self) -> Vec<InboxEvent> {
        self.learner.take_inbox_events()
    }

    /// Runs an operator injection as the next episode.
    pub fn inject(&mut self, answer: OperatorAnswer) -> Result<usize, AnswerError> {
        self.learner.inject(&self.world, answer)
    }

    /// Gives the learner a fresh random generator seeded with `seed` ([`Learner::reseed`]).
    pub fn reseed_learner(&mut self, seed: u64) {
        self.learner.reseed(seed);
    }

    /// Sets the episode budget (the total the session runs to).
    pub fn set_budget(&mut self, episodes: usize) {
        self.budget = episodes;
    }

    /// The episode budget.
    pub fn budget(&self) -> usize {
        self.budget
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The world.
    pub fn world(&self) -> &AnyWorld {
        &self.world
    }

    /// The learner.
    pub fn learner(&self) -> &Learner {
        &self.learner
    }

    /// The benchmark.
    pub fn benchmark(&self) -> &Benchmark {
        &self.benchmark
    }

    /// The files the world, the teachers and the benchmark were read from, with their
    /// digests taken when the session was built (none for the embedded YuMi, its
    /// demonstrations and its benchmark): what a save records, so that a resume can tell
    /// whether the world it would build is the one this session learned in.
    pub fn sources(&self) -> &[SourceDigest] {
        &self.sources
    }

    /// The source files found changed, and carried on with, at the resumes of this
    /// session's history, oldest first (none for a fresh session): its results after each
    /// come from another world than those before, which every later save and summary
    /// must still say, though [`Self::sources`] then records the files as they are.
    pub fn accepted_changes(&self) -> &[SourceChange] {
        &self.accepted_changes
    }

    /// This session with `changes` as the changes accepted in its history.
    pub fn with_accepted_changes(mut self, changes: Vec<SourceChange>) -> Self {
        self.accepted_changes = changes;
        self
    }

    /// Every evaluation so far.
    pub fn evaluations(&self) -> &[Evaluation] {
        &self.evaluations
    }

    /// Forgets the interest points logged before sequence number `until`: a save holds
    /// them (see `RecordLog`).
    pub fn forget_logged_points(&mut self, until: u64) {
        self.learner.state.interest.forget_logged_before(until);
    }

    /// Adds an evaluation made outside the schedule (the last one of a stopped run).
    pub fn push_evaluation(&mut self, evaluation: Evaluation) {
        self.evaluations.push(evaluation);
    }
}

/// The digests of `files`, taken right after the session read them.
fn digests(files: &[std::path::PathBuf]) -> Result<Vec<SourceDigest>, SessionError> {
    files
        .iter()
        .map(|path| {
            SourceDigest::of(path).map_err(|source| SessionError::SourceDigest {
                file: path.display().to_string(),
                source,
            })
        })
        .collect()
}

/// The console's worker thread owns the session: it must be able to move there.
const _: fn() = || {
    fn send<T: Send>() {}
    send::<Session>();
};
