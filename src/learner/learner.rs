//! The learner as a state machine the session steps (SPEC 2): each step chooses a goal and
//! a strategy, builds a policy, executes it in the world, remembers the episode and updates
//! the interest model. An operator strategy files a request into the inbox and the episode
//! runs at once with the best autonomous strategy for its goal (SPEC 3); in the waiting
//! protocol (`operator.mode: Wait`) it opens a request and waits for [`Learner::answer`].
//! The operator's side (filing, answers, dismissals, injections) is the child
//! `learner_operator.rs`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use smallvec::SmallVec;

use crate::goal::Goal;
use crate::learner::algorithm::Algorithm;
use crate::learner::episode::{Episode, EpisodeGoal};
use crate::learner::filed_request::FiledRequest;
use crate::learner::inbox::Inbox;
use crate::learner::inbox_event::InboxEvent;
use crate::learner::interest::{ChoiceMode, InterestModel};
pub use crate::learner::learner_settings::LearnerSettings;
use crate::learner::memory::Memory;
use crate::learner::operator_request::OperatorRequest;
use crate::learner::operator_settings::{OperatorMode, OperatorSettings};
use crate::learner::strategy::Strategy;
use crate::math::Real;
use crate::procedure::Procedure;
use crate::space::SpacePoint;
use crate::teacher::{PolicyTeacher, ProceduralTeacher};
use crate::world::{ComplexPolicy, World, episode_noise_key};

/// The competence counted for a target in a space that holds no outcome (SPEC 2.5): the
/// largest normalised distance, so a space's first outcome has novelty 1 and a goal in a
/// space still unreached gains 0. Distances are capped at it, so progress stays in [-1, 1]
/// even for an outcome outside its space's bounds.
pub const UNREACHED_DISTANCE: Real = 1.0;

/// Everything of the learner that changes as it learns (what a save holds). Written as
/// is; read back as a [`crate::learner::LearnerRecord`], checked, then built.
#[derive(Serialize)]
pub struct LearnerState {
    /// Every episode and the indices over them.
    pub memory: Memory,
    /// The region trees.
    pub interest: InterestModel,
    /// The one random generator of the learner.
    pub rng: ChaCha8Rng,
    /// An operator request waiting for an answer (the waiting protocol).
    pub pending: Option<OperatorRequest>,
    /// The requests filed for the operator (the inbox protocol).
    pub inbox: Inbox,
}

/// What one step did.
#[derive(Clone, Debug, PartialEq)]
pub enum LearnerStep {
    /// An episode was executed and remembered under this number.
    Episode(usize),
    /// The learner waits for the operator.
    AwaitingOperator(OperatorRequest),
}

/// A learner: its algorithm, teachers and state.
pub struct Learner {
    /// The changing state.
    pub state: LearnerState,
    algorithm: Algorithm,
    settings: LearnerSettings,
    strategies: Vec<Strategy>,
    pub(crate) policy_teachers: Vec<PolicyTeacher>,
    pub(crate) procedural_teachers: Vec<ProceduralTeacher>,
    primitive_dims: usize,
    /// The run's seed, which keys each episode's execution noise with the episode's number;
    /// a save restores it with its scenario.
    seed: u64,
    /// How the operator is asked.
    operator: OperatorSettings,
    /// What happened to the inbox since the caller last took it.
    inbox_events: Vec<InboxEvent>,
}

impl Learner {
    /// A fresh learner over `world`'s spaces, seeded with `seed`.
    pub fn new<W: World>(
        world: &W,
        algorithm: Algorithm,
        settings: LearnerSettings,
        policy_teachers: Vec<PolicyTeacher>,
        procedural_teachers: Vec<ProceduralTeacher>,
        seed: u64,
    ) -> Self {
        let spaces = world.spaces().to_vec();
        let mut strategies = algorithm.strategies(
            policy_teachers.len(),
            procedural_teachers.len(),
            settings.operator,
        );
        strategies.retain(|strategy| settings.has_teacher_of(algorithm, *strategy));
        let interest_strategies: &[Strategy] = if algorithm.is_interest_driven() {
            &strategies
        } else {
            &[]
        };
        let interest = InterestModel::new(&spaces, interest_strategies);
        let mut memory = Memory::new(spaces);
        memory.set_inverse_rule(settings.inverse);
        let state = LearnerState {
            interest,
            memory,
            rng: ChaCha8Rng::seed_from_u64(seed),
            pending: None,
            inbox: Inbox::default(),
        };
        Self {
            state,
            algorithm,
            settings,
            strategies,
            policy_teachers,
            procedural_teachers,
            primitive_dims: world.primitive_dims(),
            seed,
            operator: OperatorSettings::default(),
            inbox_events: Vec::new(),
        }
    }

    /// The learner asking the operator as `settings` say (the inbox by default).
    pub fn with_operator(mut self, settings: OperatorSettings) -> Self {
        self.operator = settings;
        self
    }

    /// How the operator is asked.
    pub fn operator(&self) -> &OperatorSettings {
        &self.operator
    }

    /// The open requests of the inbox, best ranked first.
    pub fn inbox(&self) -> &[FiledRequest] {
        self.state.inbox.requests()
    }

    /// What happened to the inbox since the last call (filings, departures), in order.
    pub fn take_inbox_events(&mut self) -> Vec<InboxEvent> {
        std::mem::take(&mut self.inbox_events)
    }

    /// The learner with a restored state (a save's).
    pub fn with_state(mut self, state: LearnerState) -> Self {
        self.set_state(state);
        self
    }

    /// Restores a state (a save's), its inverse model on this learner's rule (the rule is
    /// a setting, saved with the scenario).
    pub fn set_state(&mut self, mut state: LearnerState) {
        state.memory.set_inverse_rule(self.settings.inverse);
        self.state = state;
    }

    /// Replaces the random generator by a fresh one seeded with `seed`, keeping the memory,
    /// the interest model and an open request: a branch of a save (`sgim resume SAVE --save
    /// NEW --seed S`) continues the same learner on another random stream, so "what if"
    /// comparisons can spread over seeds. The new generator is saved like the old one, so
    /// the branch resumes exactly. The execution noise stays keyed by the scenario's seed
    /// and the episode's number: only the learner's own draws (goals, strategies,
    /// exploration) change.
    pub fn reseed(&mut self, seed: u64) {
        self.state.rng = ChaCha8Rng::seed_from_u64(seed);
    }

    /// The algorithm.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The strategies it chooses among.
    pub fn strategies(&self) -> &[Strategy] {
        &self.strategies
    }

    /// The memory.
    pub fn memory(&self) -> &Memory {
        &self.state.memory
    }

    /// A strategy's display name (`policy`, `procedure`, `mimic:PolicyTeacher0`, ...).
    pub fn strategy_name(&self, strategy: Strategy) -> String {
        strategy.label(self.algorithm.policy_teacher_names())
    }

    /// One step: an episode, or (the waiting protocol) an operator request, the same one
    /// until it is answered. In the inbox protocol every step is an episode: requests past
    /// their time expire first, and a drawn operator strategy files its request and the
    /// episode runs with the best autonomous strategy for the goal.
    pub fn step<W: World>(&mut self, world: &W) -> LearnerStep {
        if let Some(request) = &self.state.pending {
            return LearnerStep::AwaitingOperator(request.clone());
        }
        if self.algorithm == Algorithm::Teachers {
            return LearnerStep::Episode(self.replay_next_demonstration(world));
        }
        let inbox = self.operator.mode == OperatorMode::Inbox;
        if inbox {
            let episodes = self.state.memory.len();
            self.state.inbox.expire(
                episodes,
                self.operator.expire_episodes,
                &mut self.inbox_events,
            );
        }
        let (mut strategy, goal) = self.choose(world);
        if let (Strategy::OperatorProcedure | Strategy::OperatorPolicy, Some(goal)) =
            (strategy, &goal)
        {
            let request = OperatorRequest {
                strategy,
                goal: goal.goal.clone(),
                choice: goal.choice,
            };
            if !inbox {
                self.state.pending = Some(request.clone());
                return LearnerStep::AwaitingOperator(request);
            }
            strategy = self.file(world, request);
        }
        let (policy, procedure) = self.build(world, strategy, goal.as_ref().map(|g| &g.goal));
        LearnerStep::Episode(self.execute(world, strategy, goal, procedure, policy, false))
    }

    /// Executes and remembers a given policy as an episode of `strategy` with no goal (the
    /// "teachers" reference replays the demonstrations this way).
    pub fn replay<W: World>(
        &mut self,
        world: &W,
        strategy: Strategy,
        policy: ComplexPolicy,
    ) -> usize {
        self.execute(world, strategy, None, None, policy, false)
    }

    /// For the "teachers" reference, how many demonstrations it replays; `None` for the
    /// learners.
    pub fn demonstration_count(&self) -> Option<usize> {
        (self.algorithm == Algorithm::Teachers)
            .then(|| self.policy_teachers.iter().map(|t| t.demos.len()).sum())
    }

    /// The "teachers" reference's episode: the next demonstration, in teacher order,
    /// executed as is (the last one again once all have run).
    fn replay_next_demonstration<W: World>(&mut self, world: &W) -> usize {
        let index = self.state.memory.len();
        let demos = self
            .policy_teachers
            .iter()
            .enumerate()
            .flat_map(|(teacher, set)| set.demos.iter().map(move |demo| (teacher, demo)));
        // Sessions refuse a teacher without demonstrations, so one is always found; were
        // none, an empty policy (it reaches nothing) keeps the run going.
        let (teacher, policy) = demos
            .clone()
            .nth(index)
            .or_else(|| demos.last())
            .map_or((0, ComplexPolicy::default()), |(teacher, demo)| {
                (teacher, demo.policy.clone())
            });
        self.replay(world, Strategy::Mimicry(teacher), policy)
    }

    fn choose<W: World>(&mut self, world: &W) -> (Strategy, Option<EpisodeGoal>) {
        let spaces = world.spaces();
        match self.algorithm {
            Algorithm::RandomPolicy => (Strategy::RandomPolicy, None),
            Algorithm::GoalBabbling => {
                let rng = &mut self.state.rng;
                let space = rng.random_range(0..spaces.len());
                let unit: SpacePoint = (0..spaces[space].dims()).map(|_| rng.random()).collect();
                let point = spaces[space].denormalise(&unit).into_vec();
                let goal = EpisodeGoal {
                    goal: Goal { space, point },
                    choice: ChoiceMode::Uniform,
                };
                (Strategy::GoalBabbling, Some(goal))
            }
            _ => {
                let choice = self.state.interest.choose(spaces, &mut self.state.rng);
                let goal = EpisodeGoal {
                    goal: Goal {
                        space: choice.space,
                        point: choice.goal,
                    },
                    choice: choice.mode,
                };
                (choice.strategy, Some(goal))
            }
        }
    }

    /// Executes a policy, remembers the episode and feeds the interest model with the
    /// goal's progress and every reached outcome's novelty, both on competence (SPEC 2.5:
    /// the plain distance to the nearest reached outcome, not L's performance). Returns the
    /// episode number.
    fn execute<W: World>(
        &mut self,
        world: &W,
        strategy: Strategy,
        goal: Option<EpisodeGoal>,
        procedure: Option<Procedure>,
        policy: ComplexPolicy,
        operator_made: bool,
    ) -> usize {
        // Progress and novelty feed the interest model only; the other algorithms skip
        // their nearest-neighbour queries.
        let interested = self.algorithm.is_interest_driven();
        let memory = &self.state.memory;
        let before = goal
            .as_ref()
            .filter(|_| interested)
            .map(|g| competence(memory, g.goal.space, &g.goal.point));
        let noise_key = episode_noise_key(self.seed, self.state.memory.len());
        let outcome = world.execute_keyed(&policy, noise_key);
        // On the stack for up to the YuMi's five spaces (issue 20's lean loop).
        let novelties: SmallVec<[(usize, SpacePoint, Real); 5]> = outcome
            .reached_points()
            .filter(|_| interested)
            .map(|(space, point)| {
                let novelty = competence(memory, space, point);
                (space, world.spaces()[space].normalise(point), novelty)
            })
            .collect();
        let number = self.state.memory.push(Episode {
            strategy,
            goal,
            procedure,
            policy,
            outcome,
            operator_made,
        });
        // The goal as the memory now keeps it (not a copy made to keep it here too).
        let memory = &self.state.memory;
        if let (Some(EpisodeGoal { goal, .. }), Some(before)) = (
            memory.episodes().get(number).and_then(|e| e.goal.as_ref()),
            before,
        ) {
            let after = competence(memory, goal.space, &goal.point);
            let unit = world.spaces()[goal.space].normalise(&goal.point);
            self.state
                .interest
                .record(goal.space, strategy, unit.into_vec(), before - after);
        }
        for (space, unit, novelty) in novelties {
            self.state
                .interest
                .record(space, strategy, unit.into_vec(), novelty);
        }
        number
    }

    pub(crate) fn settings(&self) -> &LearnerSettings {
        &self.settings
    }

    pub(crate) fn primitive_dims(&self) -> usize {
        self.primitive_dims
    }
}

/// Competence at a target (SPEC 2.5): the normalised distance to the nearest outcome
/// reached in its space, [`UNREACHED_DISTANCE`] while the space holds none, and never more.
fn competence(memory: &Memory, space: usize, point: &[Real]) -> Real {
    memory
        .nearest_distance(space, point)
        .map_or(UNREACHED_DISTANCE, |d| d.min(UNREACHED_DISTANCE))
}

#[path = "learner_operator.rs"]
mod operator;

#[cfg(test)]
#[path = "learner_tests.rs"]
mod tests;
