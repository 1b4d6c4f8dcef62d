//! The interest model (SPEC 2.5): one region tree per (space, strategy), fed with progress
//! and novelty, and the choice of the next (space, strategy, goal).

use std::cmp::Ordering;

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use smallvec::SmallVec;

use crate::learner::interest::record_log::{LoggedPoints, RecordLog};
use crate::learner::interest::region_tree::{InterestPoint, RegionTree};
use crate::learner::strategy::Strategy;
use crate::math::Real;
use crate::space::{OutcomeSpace, SpacePoint};

/// Probability of a uniform (space, strategy) and goal.
pub const UNIFORM_SHARE: Real = 0.2;
/// Probability of a goal drawn uniformly in an interesting region.
pub const REGION_SHARE: Real = 0.6;
/// Interesting regions the draw is made among.
pub const TOP_REGIONS: usize = 10;

/// What [`InterestModel::top_regions`] returns: (tree, region, interest), on the stack.
pub type TopRegions = SmallVec<[(usize, usize, Real); TOP_REGIONS]>;
/// Largest offset around a region's best point, as a share of the space's diagonal.
pub const OFFSET_SHARE: Real = 0.05;

/// How a choice was made.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ChoiceMode {
    /// Uniform (space, strategy), uniform goal.
    Uniform,
    /// A region drawn by interest, uniform goal in it.
    Region,
    /// A region drawn by interest, the goal near its point of highest progress.
    BestPoint,
}

impl ChoiceMode {
    /// Whether the draw followed the interest (a region chosen by interest).
    pub fn is_interest_driven(self) -> bool {
        matches!(self, Self::Region | Self::BestPoint)
    }
}

/// What to practise next.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Choice {
    /// The goal's space.
    pub space: usize,
    pub strategy: Strategy,
    /// The goal, in the space's own units.
    pub goal: Vec<Real>,
    /// How it was chosen.
    pub mode: ChoiceMode,
}

/// Region trees for every (space, strategy) pair.
///
/// Each tree keeps its leaves ranked by interest ([`RegionTree::top`]): the draw's top 10
/// over all trees is among each tree's first 10, so a choice merges a few hundred entries
/// instead of sorting every leaf of every tree (which grew with the run: issue 20).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InterestModel {
    pairs: Vec<(usize, Strategy)>,
    trees: Vec<RegionTree>,
    /// The points recorded since a save took them (not saved as such: see `RecordLog`).
    #[serde(skip)]
    log: RecordLog,
}

impl InterestModel {
    /// Empty trees for every pair of the spaces and the strategies.
    pub fn new(spaces: &[OutcomeSpace], strategies: &[Strategy]) -> Self {
        let mut pairs = Vec::new();
        let mut trees = Vec::new();
        for (space, spec) in spaces.iter().enumerate() {
            for strategy in strategies {
                pairs.push((space, *strategy));
                trees.push(RegionTree::new(spec.dims()));
            }
        }
        Self {
            pairs,
            trees,
            log: RecordLog::default(),
        }
    }

    /// The (space, strategy) pairs, in tree order.
    pub fn pairs(&self) -> &[(usize, Strategy)] {
        &self.pairs
    }

    /// The trees, in the order of [`InterestModel::pairs`].
    pub fn trees(&self) -> &[RegionTree] {
        &self.trees
    }

    /// The tree of a pair, if the model has it.
    pub fn tree(&self, space: usize, strategy: Strategy) -> Option<&RegionTree> {
        self.position(space, strategy).map(|i| &self.trees[i])
    }

    fn position(&self, space: usize, strategy: Strategy) -> Option<usize> {
        self.pairs.iter().position(|p| *p == (space, strategy))
    }

    /// Records progress `progress` at the normalised point `unit` of `space` for
    /// `strategy`; its interest is progress / K(strategy). Pairs the model lacks are ignored.
    pub fn record(&mut self, space: usize, strategy: Strategy, unit: Vec<Real>, progress: Real) {
        if let Some(i) = self.position(space, strategy) {
            self.log.push(i, &unit, progress);
            self.add_to(i, unit, progress);
        }
    }

    fn add_to(&mut self, tree: usize, unit: Vec<Real>, progress: Real) {
        let strategy = self.pairs[tree].1;
        self.trees[tree].add(InterestPoint {
            unit,
            progress,
            interest: progress / strategy.cost(),
        });
    }

    /// The log of the points recorded since a save took them.
    pub fn log(&self) -> &RecordLog {
        &self.log
    }

    /// Drops the logged points before sequence number `until`: a save holds them.
    pub fn forget_logged_before(&mut self, until: u64) {
        self.log.forget_before(until);
    }

    /// Adds logged points again, in their order, as `record` added them: the trees of a
    /// save's base plus the points of its later segments are the trees the run had. The
    /// points come from a file, so each is checked first (its tree one of the model's, as
    /// many finite coordinates as the tree has dimensions, a finite progress) and the
    /// trees must have passed [`RegionTree::check`]; the first point at fault is named by
    /// its place and nothing after it is added. They are not logged again: the model read
    /// is a new lineage, whose first save is written whole.
    pub fn replay(&mut self, points: &LoggedPoints) -> Result<(), String> {
        if points.progress.len() != points.trees.len() {
            return Err(format!(
                "{} trees for {} progress values",
                points.trees.len(),
                points.progress.len()
            ));
        }
        let mut at = 0;
        for (number, (&tree, &progress)) in points.trees.iter().zip(&points.progress).enumerate() {
            let tree = tree as usize;
            let Some(dims) = self.trees.get(tree).map(RegionTree::dims) else {
                return Err(format!(
                    "point {number}: tree {tree} of a model of {}",
                    self.trees.len()
                ));
            };
            let Some(unit) = points.units.get(at..at + dims) else {
                return Err(format!("point {number}: the coordinates end before it"));
            };
            if !progress.is_finite() || unit.iter().any(|v| !v.is_finite()) {
                return Err(format!("point {number}: not a finite number"));
            }
            at += dims;
            self.add_to(tree, unit.to_vec(), progress);
        }
        if at != points.units.len() {
            return Err(format!(
                "{} coordinates left after the last point",
                points.units.len() - at
            ));
        }
        Ok(())
    }

    /// The points logged from sequence number `from` on, if the log still holds them.
    pub fn logged_since(&self, from: u64) -> Option<LoggedPoints> {
        self.log.since(from)
    }

    /// The 10 leaves of highest positive interest over all trees: (tree, region, interest),
    /// highest first, ties by tree then region.
    pub fn top_regions(&self) -> TopRegions {
        // Kept sorted as the trees' tops come, on the stack: the same ten in the same order
        // as sorting all of them (the order is total: no two share a tree and region),
        // without the list of every tree's top ten at every choice (issue 20's lean loop).
        let order = |a: &(usize, usize, Real), b: &(usize, usize, Real)| {
            b.2.total_cmp(&a.2).then((a.0, a.1).cmp(&(b.0, b.1)))
        };
        let mut regions = TopRegions::new();
        for (t, tree) in self.trees.iter().enumerate() {
            for (r, interest) in tree.top(TOP_REGIONS) {
                let candidate = (t, r, interest);
                if regions.len() == TOP_REGIONS {
                    match regions.last() {
                        Some(last) if order(&candidate, last) == Ordering::Less => {
                            regions.pop();
                        }
                        _ => continue,
                    }
                }
                let at = regions.partition_point(|kept| order(kept, &candidate) == Ordering::Less);
                regions.insert(at, candidate);
            }
        }
        regions
    }

    /// Chooses the next (space, strategy, goal): uniform with probability 0.2 (and until
    /// some interest is positive), else a region of the top 10 drawn in proportion to its
    /// interest, the goal uniform in it (0.6) or near its best point (0.2).
    pub fn choose<R: Rng>(&self, spaces: &[OutcomeSpace], rng: &mut R) -> Choice {
        let draw: Real = rng.random();
        let top = self.top_regions();
        if draw < UNIFORM_SHARE || top.is_empty() {
            let (space, strategy) = self.pairs[rng.random_range(0..self.pairs.len())];
            let unit: SpacePoint = (0..spaces[space].dims()).map(|_| rng.random()).collect();
            return Choice {
                space,
                strategy,
                goal: spaces[space].denormalise(&unit).into_vec(),
                mode: ChoiceMode::Uniform,
            };
        }
        let total: Real = top.iter().map(|r| r.2).sum();
        let mut pick: Real = rng.random::<Real>() * total;
        let mut chosen = top[top.len() - 1];
        for region in &top {
            if pick < region.2 {
                chosen = *region;
                break;
            }
            pick -= region.2;
        }
        let (tree, id, _) = chosen;
        let (space, strategy) = self.pairs[tree];
        let region = self.trees[tree].region(id);
        let (unit, mode) = match region.best_point() {
            Some(best) if draw >= UNIFORM_SHARE + REGION_SHARE => {
                (offset_around(&best.unit, rng), ChoiceMode::BestPoint)
            }
            _ => {
                let unit = region
                    .lower
                    .iter()
                    .zip(&region.upper)
                    .map(|(lo, hi)| lo + rng.random::<Real>() * (hi - lo))
                    .collect();
                (unit, ChoiceMode::Region)
            }
        };
        Choice {
            space,
            strategy,
            goal: spaces[space].denormalise(&unit).into_vec(),
            mode,
        }
    }
}

/// `centre` plus a random direction of length U(0, 0.05 x the diagonal), clipped to the
/// unit box (whose diagonal is sqrt(n)).
fn offset_around<R: Rng>(centre: &[Real], rng: &mut R) -> SpacePoint {
    let dims = centre.len();
    let direction: SpacePoint = (0..dims).map(|_| StandardNormal.sample(rng)).collect();
    let norm = direction
        .iter()
        .map(|d| d * d)
        .sum::<Real>()
        .sqrt()
        .max(1e-12);
    let length = rng.random::<Real>() * OFFSET_SHARE * (dims as Real).sqrt();
    centre
        .iter()
        .zip(direction)
        .map(|(c, d)| (c + d / norm * length).clamp(0.0, 1.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn spaces() -> Vec<OutcomeSpace> {
        vec![
            OutcomeSpace::new("a", vec![0.0, 0.0], vec![1.0, 1.0]),
            OutcomeSpace::new("b", vec![-1.0], vec![1.0]),
        ]
    }

    #[test]
    fn without_interest_every_choice_is_uniform() {
        let model = InterestModel::new(&spaces(), &[Strategy::PolicyExploration]);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for _ in 0..100 {
            let choice = model.choose(&spaces(), &mut rng);
            assert_eq!(choice.mode, ChoiceMode::Uniform);
            assert!(spaces()[choice.space].contains(&choice.goal));
        }
    }

    #[test]
    fn interest_is_progress_over_cost_and_draws_follow_it() {
        let strategies = [Strategy::PolicyExploration, Strategy::Mimicry(0)];
        let mut model = InterestModel::new(&spaces(), &strategies);
        for _ in 0..5 {
            model.record(0, Strategy::Mimicry(0), vec![0.1, 0.1], 1.0);
        }
        let top = model.top_regions();
        assert_eq!(top.len(), 1);
        assert_eq!(top[0].2, 0.1, "progress 1 over cost 10");
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut counts = [0usize; 3];
        for _ in 0..1_000 {
            let choice = model.choose(&spaces(), &mut rng);
            counts[choice.mode as usize] += 1;
            if choice.mode != ChoiceMode::Uniform {
                assert_eq!((choice.space, choice.strategy), (0, Strategy::Mimicry(0)));
            }
            if choice.mode == ChoiceMode::BestPoint {
                let offset =
                    ((choice.goal[0] - 0.1).powi(2) + (choice.goal[1] - 0.1).powi(2)).sqrt();
                assert!(offset <= 0.05 * 2f64.sqrt() + 1e-12);
            }
        }
        // About 20% / 60% / 20%.
        assert!((150..250).contains(&counts[0]), "{counts:?}");
        assert!((540..660).contains(&counts[1]), "{counts:?}");
        assert!((150..250).contains(&counts[2]), "{counts:?}");
    }

    /// The trees at some point plus the points logged since, replayed, are the trees of
    /// the model that went on recording: what a save's base and its later segments load
    /// to. Points trimmed from the log are no longer given.
    #[test]
    fn trees_at_a_point_and_the_points_logged_since_replay_to_the_same_trees() {
        let strategies = [Strategy::PolicyExploration, Strategy::Mimicry(0)];
        let mut model = InterestModel::new(&spaces(), &strategies);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut record = |model: &mut InterestModel, count: usize| {
            for _ in 0..count {
                let space = rng.random_range(0..2);
                let strategy = strategies[rng.random_range(0..2)];
                let unit: Vec<Real> = (0..spaces()[space].dims()).map(|_| rng.random()).collect();
                model.record(space, strategy, unit, rng.random());
            }
        };
        record(&mut model, 700);
        let mut base = model.clone();
        let from = model.log().end();
        record(&mut model, 900);
        let points = model.logged_since(from).unwrap();
        assert_eq!(points.len(), 900);
        assert!(model.trees().iter().any(|t| t.len() > 3), "trees split");
        assert_ne!(base, model);
        base.replay(&points).unwrap();
        assert_eq!(base, model);
        model.forget_logged_before(from + 100);
        assert!(model.logged_since(from).is_none());
        assert_eq!(model.logged_since(from + 100).unwrap().len(), 800);
    }

    #[test]
    fn a_replayed_point_at_fault_is_refused_naming_it() {
        let mut model = InterestModel::new(&spaces(), &[Strategy::PolicyExploration]);
        let point = |tree: u32, units: Vec<Real>, progress: Real| LoggedPoints {
            trees: vec![0, tree],
            progress: vec![0.5, progress],
            units: [vec![0.5, 0.5], units].concat(),
        };
        let cases = [
            (point(7, vec![0.5], 0.1), "point 1: tree 7 of a model of 2"),
            (
                point(1, vec![], 0.1),
                "point 1: the coordinates end before it",
            ),
            (
                point(1, vec![Real::NAN], 0.1),
                "point 1: not a finite number",
            ),
            (
                point(1, vec![0.5], Real::INFINITY),
                "point 1: not a finite number",
            ),
            (
                point(1, vec![0.5, 0.5], 0.1),
                "1 coordinates left after the last point",
            ),
        ];
        for (points, expected) in cases {
            assert_eq!(model.replay(&points).unwrap_err(), expected);
        }
    }

    /// Every tree's leaves of positive interest, fully sorted as the choice ranked them
    /// before the top ten were merged as they came.
    fn sorted_over_all_trees(model: &InterestModel) -> Vec<(usize, usize, Real)> {
        let mut all: Vec<(usize, usize, Real)> = model
            .trees()
            .iter()
            .enumerate()
            .flat_map(|(t, tree)| {
                tree.leaves()
                    .map(move |(r, region)| (t, r, region.interest()))
                    .filter(|(_, _, interest)| *interest > 0.0)
            })
            .collect();
        all.sort_by(|a, b| b.2.total_cmp(&a.2).then((a.0, a.1).cmp(&(b.0, b.1))));
        all.truncate(TOP_REGIONS);
        all
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
        #[test]
        fn the_merged_top_regions_equal_a_full_sort_of_every_tree(
            points in proptest::collection::vec(
                (0..2usize, 0..3usize, 0.0..1.0f64, 0.0..1.0f64, 0..8u8), 1..600),
        ) {
            let strategies = [
                Strategy::PolicyExploration,
                Strategy::ProcedureExploration,
                Strategy::GoalBabbling,
            ];
            let mut model = InterestModel::new(&spaces(), &strategies);
            for (space, strategy, x, y, level) in points {
                // Progress on a few levels, so that leaves of different trees tie.
                let progress = Real::from(level) / 4.0 - 0.5;
                let unit = if space == 0 { vec![x, y] } else { vec![x] };
                model.record(space, strategies[strategy], unit, progress);
                let merged: Vec<(usize, usize, Real)> = model.top_regions().into_iter().collect();
                proptest::prop_assert_eq!(merged, sorted_over_all_trees(&model));
            }
        }
    }
}
