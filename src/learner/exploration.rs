//! How each strategy builds the episode's policy (SPEC 2.3).

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::goal::Goal;
use crate::learner::learner::Learner;
use crate::learner::regression::locally_weighted;
use crate::learner::strategy::Strategy;
use crate::math::Real;
use crate::procedure::Procedure;
use crate::space::SpacePoint;
use crate::world::{ComplexPolicy, World};

/// Perturbation of local policy exploration, normalised units.
pub const LOCAL_POLICY_NOISE: Real = 0.1;
/// Perturbation of a regressed procedure, normalised units.
pub const LOCAL_PROCEDURE_NOISE: Real = 0.05;
/// Goal babbling's exploration noise: 0.1 of a joint's range, which is 2 normalised.
pub const GOAL_BABBLING_NOISE: Real = 0.2;
/// Random episodes goal babbling starts with.
pub const GOAL_BABBLING_BOOTSTRAP: usize = 10;

impl Learner {
    /// The policy (and procedure, if any) a strategy builds for a goal.
    pub(crate) fn build<W: World>(
        &mut self,
        world: &W,
        strategy: Strategy,
        goal: Option<&Goal>,
    ) -> (ComplexPolicy, Option<Procedure>) {
        let Some(goal) = goal else {
            return (self.random_policy(), None);
        };
        match strategy {
            Strategy::PolicyExploration => (self.explore_policy(goal), None),
            Strategy::ProcedureExploration => {
                let procedure = if self.random_first(goal) {
                    self.random_procedure(world)
                } else {
                    self.regressed_procedure(world, goal)
                        .or_else(|| self.random_procedure(world))
                };
                self.adapted(procedure)
            }
            Strategy::Mimicry(teacher) => {
                let spaces = world.spaces();
                let demo = self.policy_teachers[teacher]
                    .demonstrate(goal, spaces, &mut self.state.rng)
                    .policy
                    .clone();
                let noise = self.settings().mimicry_noise;
                (self.perturbed(&demo, noise), None)
            }
            Strategy::Imitation(teacher) => {
                let procedure = self.procedural_teachers[teacher].procedure(goal);
                self.adapted(Some(procedure))
            }
            Strategy::GoalBabbling => (self.babble(goal), None),
            Strategy::RandomPolicy | Strategy::OperatorProcedure | Strategy::OperatorPolicy => {
                (self.random_policy(), None)
            }
        }
    }

    /// Adapts a procedure; one that cannot be built yet (a space never reached) becomes a
    /// random policy, so the episode still explores.
    fn adapted(&mut self, procedure: Option<Procedure>) -> (ComplexPolicy, Option<Procedure>) {
        match procedure.and_then(|p| Some((self.state.memory.adapt(&p)?, p))) {
            Some((policy, procedure)) if !policy.is_empty() => (policy, Some(procedure)),
            _ => (self.random_policy(), None),
        }
    }

    /// Random while the goal space holds fewer than 100 outcomes; then random with a
    /// probability falling from 1.0 to 0.4 over the next 200; then with probability
    /// min(1, 0.1 + 0.9 d_best / 0.1).
    pub(crate) fn random_first(&mut self, goal: &Goal) -> bool {
        let memory = &self.state.memory;
        let count = memory.reached_count(goal.space);
        let share = if count < 100 {
            1.0
        } else if count < 300 {
            1.0 - 0.6 * (count - 100) as Real / 200.0
        } else {
            let best = memory
                .nearest_outcome(goal.space, &goal.point)
                .map_or(1.0, |(_, d)| d);
            (0.1 + 0.9 * best / 0.1).min(1.0)
        };
        self.state.rng.random::<Real>() < share
    }

    /// Local policy exploration without the random-or-local draw (for tests).
    #[cfg(test)]
    pub(crate) fn explore_policy_for_test(&mut self, goal: &Goal) -> ComplexPolicy {
        let policy = self
            .state
            .memory
            .inverse_policy(goal.space, &goal.point)
            .cloned();
        self.perturbed(&policy.expect("a reached space"), LOCAL_POLICY_NOISE)
    }

    fn explore_policy(&mut self, goal: &Goal) -> ComplexPolicy {
        if self.random_first(goal) {
            return self.random_policy();
        }
        match self
            .state
            .memory
            .inverse_policy(goal.space, &goal.point)
            .cloned()
        {
            Some(policy) => self.perturbed(&policy, LOCAL_POLICY_NOISE),
            None => self.random_policy(),
        }
    }

    /// A policy of 1 to `max_random_primitives` primitives, size and parameters uniform.
    pub(crate) fn random_policy(&mut self) -> ComplexPolicy {
        let max = self.settings().max_random_primitives.max(1);
        let dims = self.primitive_dims();
        let rng = &mut self.state.rng;
        let size = rng.random_range(1..=max);
        ComplexPolicy::from_fn(size, dims, || rng.random_range(-1.0..=1.0))
    }

    /// Every parameter plus N(0, sigma^2), clipped to [-1, 1].
    fn perturbed(&mut self, policy: &ComplexPolicy, sigma: Real) -> ComplexPolicy {
        policy.perturbed(sigma, &mut self.state.rng)
    }

    /// A procedure space drawn uniformly among ordered pairs of reached spaces, and two
    /// uniform outcomes in it. `None` before any space is reached.
    fn random_procedure<W: World>(&mut self, world: &W) -> Option<Procedure> {
        let spaces = world.spaces();
        let reached: Vec<usize> = (0..spaces.len())
            .filter(|&s| self.state.memory.reached(s))
            .collect();
        if reached.is_empty() {
            return None;
        }
        let rng = &mut self.state.rng;
        let mut draw = || {
            let space = reached[rng.random_range(0..reached.len())];
            let unit: SpacePoint = (0..spaces[space].dims()).map(|_| rng.random()).collect();
            (space, spaces[space].denormalise(&unit).into_vec())
        };
        let first = draw();
        let second = draw();
        Some(Procedure::pair(first, second))
    }

    /// Local regression from outcome to procedure over the k = max(10, dim + 2) nearest
    /// procedure-made outcomes of the goal's space that share the nearest one's procedure
    /// space, evaluated at the goal, plus N(0, 0.05^2).
    pub(crate) fn regressed_procedure<W: World>(
        &mut self,
        world: &W,
        goal: &Goal,
    ) -> Option<Procedure> {
        let spaces = world.spaces();
        let spec = &spaces[goal.space];
        let unit_goal = spec.normalise(&goal.point);
        let wanted = 10.max(spec.dims() + 2);
        let memory = &self.state.memory;
        let index = memory.procedure_index(goal.space);
        let mut kinds: Option<Vec<usize>> = None;
        let (mut inputs, mut targets, mut distances) = (Vec::new(), Vec::new(), Vec::new());
        'search: for found in index.nearest(&unit_goal, 4 * wanted) {
            for &episode in index.entries(found.id) {
                let Some(procedure) = &memory.episodes()[episode].procedure else {
                    continue;
                };
                // Compared in place: a list per candidate was a temporary of every
                // regression (issue 20's lean loop).
                let kinds = kinds.get_or_insert_with(|| procedure.spaces());
                if !procedure
                    .0
                    .iter()
                    .map(|s| s.space)
                    .eq(kinds.iter().copied())
                {
                    continue;
                }
                inputs.push(index.point(found.id).to_vec());
                targets.push(procedure.normalised(spaces));
                distances.push((found.squared_distance / spec.dims() as Real).sqrt());
                if inputs.len() == wanted {
                    break 'search;
                }
            }
        }
        let kinds = kinds?;
        let fit = locally_weighted(&inputs, &targets, &distances, &unit_goal)?;
        // N(0, s^2) drawn as s times a standard normal: the draws of `Normal::new(0, s)`
        // to the bit, with no error case for a constant deviation.
        let rng = &mut self.state.rng;
        let noisy: Vec<Real> = fit
            .iter()
            .map(|x| {
                let z: Real = StandardNormal.sample(rng);
                x + LOCAL_PROCEDURE_NOISE * z
            })
            .collect();
        Some(Procedure::from_normalised(spaces, &kinds, &noisy))
    }

    /// Goal babbling: the policy of the nearest outcome to the goal plus noise (random for
    /// the first episodes).
    fn babble(&mut self, goal: &Goal) -> ComplexPolicy {
        if self.state.memory.len() < GOAL_BABBLING_BOOTSTRAP {
            return self.random_policy();
        }
        let memory = &self.state.memory;
        let unit = memory.spaces()[goal.space].normalise(&goal.point);
        let index = memory.outcome_index(goal.space);
        // Perturbed from the memory's own policy: no copy of it first (issue 20).
        match index.nearest_one(&unit) {
            Some(found) => memory.episodes()[index.entries(found.id)[0]]
                .policy
                .perturbed(GOAL_BABBLING_NOISE, &mut self.state.rng),
            None => self.random_policy(),
        }
    }
}
