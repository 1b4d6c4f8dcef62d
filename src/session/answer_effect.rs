//! What an operator's answer did (SPEC 3, "seeing what an answer did"): how far its
//! episode landed from the request's goal, which spaces it reached and whether each was new
//! to the learner, and how the interest of the request's region changed. Measured around
//! the answer by the driver, said by the console's event log.

use crate::learner::{Learner, Memory};
use crate::math::Real;
use crate::session::answer_baseline::{AnswerBaseline, region_interest};

/// An outcome this close (normalised) to one already known is a repetition of it: the
/// scale of the mimicry noise (SPEC 2.3, 0.01), below which a repeated policy's outcomes
/// spread.
pub const KNOWN_WITHIN: Real = 0.01;

/// What one reached space was to the learner before the answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Novelty {
    /// The space had never been reached.
    NewSpace,
    /// The space was reached, but nothing within [`KNOWN_WITHIN`] of this outcome.
    New(Real),
    /// An outcome within [`KNOWN_WITHIN`] was known already.
    Known(Real),
}

/// What an answer's episode did.
#[derive(Clone, Debug, PartialEq)]
pub struct AnswerEffect {
    /// The answer's episode.
    pub episode: usize,
    /// The request's space.
    pub space: usize,
    /// The normalised distance from the goal to what it reached there (`None`: missed the
    /// space).
    pub goal_distance: Option<Real>,
    /// The spaces it reached, each with what it was to the learner.
    pub reached: Vec<(usize, Novelty)>,
    /// The interest of the region holding the goal, for the strategy credited, before the
    /// answer and after it.
    pub interest: Option<(Real, Real)>,
}

impl AnswerEffect {
    /// Measures episode `episode`, just run by the answer `baseline` was read for, against
    /// what the learner knew before it.
    pub fn measure(learner: &Learner, episode: usize, baseline: &AnswerBaseline) -> Option<Self> {
        let goal = &baseline.goal;
        let memory = learner.memory();
        let spaces = memory.spaces();
        let outcome = &memory.episodes().get(episode)?.outcome;
        let goal_distance = outcome
            .point(goal.space)
            .map(|reached| spaces[goal.space].distance(reached, &goal.point));
        let reached = (0..spaces.len())
            .filter_map(|space| {
                let point = outcome.point(space)?;
                Some((space, novelty(memory, space, point, episode)))
            })
            .collect();
        let interest_after = region_interest(learner, goal, baseline.strategy);
        Some(Self {
            episode,
            space: goal.space,
            goal_distance,
            reached,
            interest: baseline.interest.zip(interest_after),
        })
    }
}

/// What `point` in `space` was to the learner before `episode`.
fn novelty(memory: &Memory, space: usize, point: &[Real], episode: usize) -> Novelty {
    match memory.nearest_distance_before(space, point, episode) {
        None => Novelty::NewSpace,
        Some(d) if d <= KNOWN_WITHIN => Novelty::Known(d),
        Some(d) => Novelty::New(d),
    }
}
