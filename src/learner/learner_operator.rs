//! The learner's side of the operator (SPEC 3): requests filed into the inbox, answered,
//! dismissed or declined, and the operator's procedures and policies checked and run as
//! episodes. A child of `learner.rs`.

use super::Learner;
use crate::learner::answer_error::AnswerError;
use crate::learner::episode::EpisodeGoal;
use crate::learner::filed_request::FiledRequest;
use crate::learner::inbox_event::{Departure, InboxEvent};
use crate::learner::operator_request::{OperatorAnswer, OperatorRequest};
use crate::learner::strategy::Strategy;
use crate::procedure::Procedure;
use crate::world::World;

impl Learner {
    /// Files a request into the inbox; returns the autonomous strategy its episode runs
    /// with: of policy and procedure exploration, the one whose region holding the goal
    /// has the higher interest (policy exploration on a tie). That region ranks the
    /// request.
    pub(super) fn file<W: World>(&mut self, world: &W, request: OperatorRequest) -> Strategy {
        let space = request.goal.space;
        let unit = world.spaces()[space].normalise(&request.goal.point);
        let dims = unit.len();
        let mut best = (
            Strategy::PolicyExploration,
            0.0,
            vec![0.0; dims],
            vec![1.0; dims],
        );
        let mut found = false;
        for strategy in [Strategy::PolicyExploration, Strategy::ProcedureExploration] {
            if !self.strategies.contains(&strategy) {
                continue;
            }
            let Some(tree) = self.state.interest.tree(space, strategy) else {
                continue;
            };
            let region = tree.region(tree.leaf_at(&unit));
            if !found || region.interest() > best.1 {
                best = (
                    strategy,
                    region.interest(),
                    region.lower.clone(),
                    region.upper.clone(),
                );
                found = true;
            }
        }
        let (ran_as, interest, lower, upper) = best;
        let filed = FiledRequest {
            id: self.state.inbox.next_id(),
            request,
            filed_at: self.state.memory.len(),
            ran_as,
            unit: unit.into_vec(),
            interest,
            lower,
            upper,
        };
        self.state
            .inbox
            .file(filed, self.operator.inbox, &mut self.inbox_events);
        ran_as
    }

    /// Answers the inbox's request `id`: the answer runs as the next episode toward its
    /// goal, credited to the operator strategy of the kind given; a `Decline` dismisses
    /// it. A bad answer is refused and the request stays.
    pub fn answer_request<W: World>(
        &mut self,
        world: &W,
        id: usize,
        answer: OperatorAnswer,
    ) -> Result<Option<usize>, AnswerError> {
        let filed = self
            .state
            .inbox
            .get(id)
            .cloned()
            .ok_or(AnswerError::NoSuchRequest(id))?;
        if answer == OperatorAnswer::Decline {
            self.dismiss(world, id)?;
            return Ok(None);
        }
        let number = self.run_operator(
            world,
            answer.credited_strategy(),
            Some(filed.request.episode_goal()),
            answer,
        )?;
        if let Some(filed) = self.state.inbox.take(id) {
            self.inbox_events
                .push(InboxEvent::Left(filed, Departure::Answered));
        }
        Ok(Some(number))
    }

    /// Dismisses the inbox's request `id`: it leaves the inbox, and costs the operator
    /// strategy it asked for the region's interest, like a decline (progress 0 recorded at
    /// its goal).
    pub fn dismiss<W: World>(&mut self, world: &W, id: usize) -> Result<(), AnswerError> {
        let filed = self
            .state
            .inbox
            .take(id)
            .ok_or(AnswerError::NoSuchRequest(id))?;
        let goal = &filed.request.goal;
        let unit = world.spaces()[goal.space].normalise(&goal.point);
        self.state
            .interest
            .record(goal.space, filed.request.strategy, unit.into_vec(), 0.0);
        self.inbox_events
            .push(InboxEvent::Left(filed, Departure::Dismissed));
        Ok(())
    }

    /// Answers the open request. A procedure or policy runs as the episode and is recorded
    /// as operator-made; a decline records no progress for the strategy at the goal. A bad
    /// answer is refused and the request stays open.
    pub fn answer<W: World>(
        &mut self,
        world: &W,
        answer: OperatorAnswer,
    ) -> Result<Option<usize>, AnswerError> {
        let request = self
            .state
            .pending
            .clone()
            .ok_or(AnswerError::NothingPending)?;
        let result = match answer {
            OperatorAnswer::Decline => {
                let unit = world.spaces()[request.goal.space].normalise(&request.goal.point);
                self.state.interest.record(
                    request.goal.space,
                    request.strategy,
                    unit.into_vec(),
                    0.0,
                );
                None
            }
            // Credited to the operator strategy of the kind given, whichever the request
            // preferred (SPEC 3): a pointing request answered by a procedure is procedure
            // teaching.
            other => Some(self.run_operator(
                world,
                other.credited_strategy(),
                Some(request.episode_goal()),
                other,
            )?),
        };
        self.state.pending = None;
        Ok(result)
    }

    /// Runs an operator injection (a procedure or policy) as the next episode.
    pub fn inject<W: World>(
        &mut self,
        world: &W,
        answer: OperatorAnswer,
    ) -> Result<usize, AnswerError> {
        self.run_operator(world, answer.credited_strategy(), None, answer)
    }

    fn run_operator<W: World>(
        &mut self,
        world: &W,
        strategy: Strategy,
        goal: Option<EpisodeGoal>,
        answer: OperatorAnswer,
    ) -> Result<usize, AnswerError> {
        let (policy, procedure) = match answer {
            OperatorAnswer::Procedure(procedure) => {
                self.check_procedure(world, &procedure)?;
                let policy = self
                    .state
                    .memory
                    .adapt(&procedure)
                    .ok_or(AnswerError::Empty)?;
                (policy, Some(procedure))
            }
            OperatorAnswer::Policy(policy) => {
                if policy.is_empty() {
                    return Err(AnswerError::Empty);
                }
                // A policy's primitives all have one size: the first is wrong or none is.
                if policy.width() != self.primitive_dims {
                    return Err(AnswerError::WrongPrimitive {
                        primitive: 1,
                        expected: self.primitive_dims,
                        found: policy.width(),
                    });
                }
                (policy, None)
            }
            OperatorAnswer::Decline => return Err(AnswerError::Empty),
        };
        Ok(self.execute(world, strategy, goal, procedure, policy, true))
    }

    /// Checks every step of an operator's procedure: space, size, bounds, reached.
    pub fn check_procedure<W: World>(
        &self,
        world: &W,
        procedure: &Procedure,
    ) -> Result<(), AnswerError> {
        if procedure.0.is_empty() {
            return Err(AnswerError::Empty);
        }
        for (i, step) in procedure.0.iter().enumerate() {
            let spec = world
                .spaces()
                .get(step.space)
                .ok_or(AnswerError::UnknownSpace {
                    step: i + 1,
                    space: step.space,
                })?;
            if step.point.len() != spec.dims() {
                return Err(AnswerError::WrongArity {
                    step: i + 1,
                    space: spec.name.clone(),
                    expected: spec.dims(),
                    found: step.point.len(),
                });
            }
            if !spec.contains(&step.point) {
                return Err(AnswerError::OutOfBounds {
                    step: i + 1,
                    space: spec.name.clone(),
                    point: step.point.clone(),
                });
            }
            if !self.state.memory.reached(step.space) {
                return Err(AnswerError::Unreached {
                    step: i + 1,
                    space: spec.name.clone(),
                });
            }
        }
        Ok(())
    }
}
