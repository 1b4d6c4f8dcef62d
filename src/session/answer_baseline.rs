//! What an operator's answer is measured against (SPEC 3, "seeing what an answer did"),
//! read just before it runs: the goal of the request it answers, the strategy it will be
//! credited to, and that strategy's interest in the goal's region.

use crate::goal::Goal;
use crate::learner::{Learner, OperatorAnswer, OperatorRequest, Strategy};
use crate::math::Real;

/// The learner's side of a request before its answer.
#[derive(Clone, Debug, PartialEq)]
pub struct AnswerBaseline {
    /// The request's goal.
    pub goal: Goal,
    /// The operator strategy the answer is credited to (the kind given).
    pub strategy: Strategy,
    /// Its interest in the region holding the goal (`None` without a region tree).
    pub interest: Option<Real>,
}

impl AnswerBaseline {
    /// Reads the baseline of `answer` to `request`.
    pub fn read(learner: &Learner, request: &OperatorRequest, answer: &OperatorAnswer) -> Self {
        let strategy = answer.credited_strategy();
        let goal = request.goal.clone();
        let interest = region_interest(learner, &goal, strategy);
        Self {
            goal,
            strategy,
            interest,
        }
    }
}

/// The interest of the region holding `goal` in the tree of `(goal.space, strategy)`.
pub fn region_interest(learner: &Learner, goal: &Goal, strategy: Strategy) -> Option<Real> {
    let space = learner.memory().spaces().get(goal.space)?;
    let tree = learner.state.interest.tree(goal.space, strategy)?;
    let id = tree.leaf_at(&space.normalise(&goal.point));
    Some(tree.region(id).interest())
}
