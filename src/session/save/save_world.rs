//! What a save must agree with: the spaces, primitive size, algorithm, strategies and
//! teachers of the world its scenario builds. Taken from a fresh session of the scenario,
//! so a save is judged by exactly what would run it.

use crate::learner::Algorithm;
use crate::learner::Strategy;
use crate::learner::interest::InterestModel;
use crate::session::session::Session;
use crate::space::OutcomeSpace;
use crate::world::World;

/// The world a save is checked against.
#[derive(Clone, Debug)]
pub struct SaveWorld {
    /// The world's outcome spaces.
    pub spaces: Vec<OutcomeSpace>,
    /// Parameters of one primitive.
    pub primitive_dims: usize,
    /// The scenario's algorithm.
    pub algorithm: Algorithm,
    /// The strategies the learner chooses among.
    pub strategies: Vec<Strategy>,
    /// Policy teachers the learner has.
    pub policy_teachers: usize,
    /// Procedural teachers the learner has.
    pub procedural_teachers: usize,
}

impl SaveWorld {
    /// What a fresh session of the scenario has.
    pub fn of(session: &Session) -> Self {
        let learner = session.learner();
        Self {
            spaces: session.world().spaces().to_vec(),
            primitive_dims: learner.primitive_dims(),
            algorithm: learner.algorithm(),
            strategies: learner.strategies().to_vec(),
            policy_teachers: learner.policy_teachers.len(),
            procedural_teachers: learner.procedural_teachers.len(),
        }
    }

    /// The (space, strategy) pairs of the interest model the algorithm keeps (none for
    /// the algorithms that do not choose by interest).
    pub fn interest_pairs(&self) -> Vec<(usize, Strategy)> {
        let strategies: &[Strategy] = if self.algorithm.is_interest_driven() {
            &self.strategies
        } else {
            &[]
        };
        InterestModel::new(&self.spaces, strategies)
            .pairs()
            .to_vec()
    }

    /// Whether an episode may have been made by `strategy`: one the learner chooses, or
    /// an operator injection (offered by the console whatever the settings).
    pub fn allows(&self, strategy: Strategy) -> bool {
        matches!(
            strategy,
            Strategy::OperatorPolicy | Strategy::OperatorProcedure
        ) || self.strategies.contains(&strategy)
    }
}
