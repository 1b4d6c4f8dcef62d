//! Episodic memory: every episode, and per outcome space a nearest-neighbour index of the
//! outcomes reached (SPEC 2.1). The indices are rebuilt from the episodes on load, once
//! the save is checked (a memory is read as a [`crate::learner::MemoryRecord`], never
//! deserialised directly, since indexing trusts every outcome); the
//! inverse model's rule is a learner setting, installed by the learner (it is saved with
//! the scenario, not with the memory).

use std::collections::BTreeMap;

use serde::{Serialize, Serializer};

use crate::learner::episode::Episode;
use crate::learner::inverse_rule::InverseRule;
use crate::learner::outcome_index::OutcomeIndex;
use crate::math::Real;
use crate::space::{OutcomeSpace, SpacePoint};

/// The memory of a learner.
pub struct Memory {
    spaces: Vec<OutcomeSpace>,
    episodes: Vec<Episode>,
    /// Per space: every outcome reached.
    indices: Vec<OutcomeIndex>,
    /// Per space: outcomes reached by procedure-built episodes (for local regression).
    procedure_indices: Vec<OutcomeIndex>,
    /// Per space, per policy size: the outcomes reached by policies of that size, so the
    /// whole-memory inverse model can find the best entry of each size.
    by_size: Vec<SizeIndices>,
    /// Per space, per distinct point of `indices`: the (policy size, episode) of its
    /// shortest policy, the earliest among equals. All entries of a point share its
    /// distance to any target, so this is the point's best entry for the inverse model.
    shortest: Vec<Vec<(usize, usize)>>,
    /// Which entries the inverse model compares.
    inverse_rule: InverseRule,
}

/// A space's outcomes by policy size. While every outcome came from policies of one size
/// (the planar arm's, always), that size's index would be the space's own index, point for
/// point and id for id, so it is not kept twice: the copy is made when a second size
/// arrives (issue 20: one index insert less per episode).
enum SizeIndices {
    /// Nothing reached yet.
    None,
    /// Every outcome so far came from policies of this size: the space's own index serves.
    One(usize),
    /// Outcomes of several sizes, an index each.
    Many(BTreeMap<usize, OutcomeIndex>),
}

impl SizeIndices {
    /// Records that `entry`, a policy of `size`, reached `unit`; `all` is the space's own
    /// index, which already holds it.
    fn insert(&mut self, all: &OutcomeIndex, size: usize, unit: &[Real], entry: usize) {
        match self {
            Self::None => *self = Self::One(size),
            Self::One(only) if *only == size => {}
            Self::One(only) => {
                // `all` holds this point already: the old size's index is `all` as it was
                // before it, rebuilt by replaying its points in order (the same ids).
                let mut before = OutcomeIndex::new(all.dims());
                for id in 0..all.distinct() {
                    for &earlier in all.entries(id) {
                        if earlier != entry {
                            before.insert(all.point(id), earlier);
                        }
                    }
                }
                let mut fresh = OutcomeIndex::new(all.dims());
                fresh.insert(unit, entry);
                *self = Self::Many(BTreeMap::from([(*only, before), (size, fresh)]));
            }
            Self::Many(by_size) => {
                by_size
                    .entry(size)
                    .or_insert_with(|| OutcomeIndex::new(unit.len()))
                    .insert(unit, entry);
            }
        }
    }
}

impl Memory {
    /// An empty memory over `spaces`, its inverse model on the default rule.
    pub fn new(spaces: Vec<OutcomeSpace>) -> Self {
        let indices = spaces.iter().map(|s| OutcomeIndex::new(s.dims())).collect();
        let procedure_indices = spaces.iter().map(|s| OutcomeIndex::new(s.dims())).collect();
        let by_size = spaces.iter().map(|_| SizeIndices::None).collect();
        let shortest = spaces.iter().map(|_| Vec::new()).collect();
        Self {
            spaces,
            episodes: Vec::new(),
            indices,
            procedure_indices,
            by_size,
            shortest,
            inverse_rule: InverseRule::default(),
        }
    }

    /// The rule of the inverse model.
    pub fn inverse_rule(&self) -> InverseRule {
        self.inverse_rule
    }

    /// Sets the rule of the inverse model (the indices serve both rules).
    pub fn set_inverse_rule(&mut self, rule: InverseRule) {
        self.inverse_rule = rule;
    }

    /// Adds an episode and indexes what it reached; returns its number.
    pub fn push(&mut self, episode: Episode) -> usize {
        let number = self.episodes.len();
        self.index(&episode, number);
        self.episodes.push(episode);
        number
    }

    /// A memory over `spaces` holding `episodes`, indexed in order: the memory that pushing
    /// them one by one makes, without a second list of them while it is built (a restored
    /// save's episodes move in whole; pushed one by one, the list they came from stayed
    /// allocated beside the growing one: `sgim inspect` of a 615,000-episode save peaked at
    /// 1.80 GB that way, 1.68 GB this way, `docs/performance.md`).
    pub fn with_episodes(
        spaces: Vec<OutcomeSpace>,
        rule: InverseRule,
        episodes: Vec<Episode>,
    ) -> Self {
        let mut memory = Self::new(spaces);
        memory.set_inverse_rule(rule);
        for (number, episode) in episodes.iter().enumerate() {
            memory.index(episode, number);
        }
        memory.episodes = episodes;
        memory
    }

    /// Indexes what episode `number` reached.
    fn index(&mut self, episode: &Episode, number: usize) {
        for (space, point) in episode.outcome.reached_points() {
            let unit = self.spaces[space].normalise(point);
            let id = self.indices[space].insert(&unit, number);
            let size = episode.policy.len();
            let shortest = &mut self.shortest[space];
            if id == shortest.len() {
                shortest.push((size, number));
            } else if size < shortest[id].0 {
                shortest[id] = (size, number);
            }
            self.by_size[space].insert(&self.indices[space], size, &unit, number);
            if episode.procedure.is_some() {
                self.procedure_indices[space].insert(&unit, number);
            }
        }
    }

    /// The outcome spaces.
    pub fn spaces(&self) -> &[OutcomeSpace] {
        &self.spaces
    }

    /// Every episode, in order.
    pub fn episodes(&self) -> &[Episode] {
        &self.episodes
    }

    /// Number of episodes.
    pub fn len(&self) -> usize {
        self.episodes.len()
    }

    /// Whether no episode was kept.
    pub fn is_empty(&self) -> bool {
        self.episodes.is_empty()
    }

    /// Number of outcomes reached in `space` (with repeats).
    pub fn reached_count(&self, space: usize) -> usize {
        self.indices[space].len()
    }

    /// Whether `space` was ever reached.
    pub fn reached(&self, space: usize) -> bool {
        !self.indices[space].is_empty()
    }

    /// The index of a space (for evaluation and the inverse model).
    pub fn outcome_index(&self, space: usize) -> &OutcomeIndex {
        &self.indices[space]
    }

    /// The index of a space's procedure-made outcomes.
    pub fn procedure_index(&self, space: usize) -> &OutcomeIndex {
        &self.procedure_indices[space]
    }

    /// The (policy size, episode) of the shortest policy that reached a distinct point of
    /// [`Memory::outcome_index`] (the earliest among equals).
    pub fn shortest_entry(&self, space: usize, id: usize) -> (usize, usize) {
        self.shortest[space][id]
    }

    /// A space's outcomes per policy size, smallest size first (an iterator, not a list:
    /// the inverse model asks at every episode, issue 20's lean loop).
    pub fn indices_by_size(
        &self,
        space: usize,
    ) -> impl Iterator<Item = (usize, &OutcomeIndex)> + '_ {
        let (one, many) = match &self.by_size[space] {
            SizeIndices::None => (None, None),
            SizeIndices::One(size) => (Some((*size, &self.indices[space])), None),
            SizeIndices::Many(by_size) => (None, Some(by_size)),
        };
        one.into_iter().chain(
            many.into_iter()
                .flat_map(|by_size| by_size.iter().map(|(s, index)| (*s, index))),
        )
    }

    /// The nearest reached outcome to `point` (own units) and its normalised distance.
    pub fn nearest_outcome(&self, space: usize, point: &[Real]) -> Option<(SpacePoint, Real)> {
        let unit = self.spaces[space].normalise(point);
        let found = self.indices[space].nearest_one(&unit)?;
        let dims = self.spaces[space].dims() as Real;
        let outcome = self.spaces[space].denormalise(self.indices[space].point(found.id));
        Some((outcome, (found.squared_distance / dims).sqrt()))
    }

    /// The normalised distance from `point` (own units) to the nearest outcome of its space
    /// reached by an episode before `episode`; `None` if none was. An index query, not a
    /// scan: the newest episode's own point is at most one of the two nearest.
    pub fn nearest_distance_before(
        &self,
        space: usize,
        point: &[Real],
        episode: usize,
    ) -> Option<Real> {
        let index = &self.indices[space];
        let unit = self.spaces[space].normalise(point);
        let found = index
            .nearest(&unit, 2)
            .into_iter()
            .find(|n| index.entries(n.id).first().is_some_and(|e| *e < episode))?;
        Some((found.squared_distance / self.spaces[space].dims() as Real).sqrt())
    }

    /// The normalised distance from `point` (own units) to the nearest reached outcome of
    /// its space: the competence of SPEC 2.5; `None` if the space was never reached.
    pub fn nearest_distance(&self, space: usize, point: &[Real]) -> Option<Real> {
        let unit = self.spaces[space].normalise(point);
        let found = self.indices[space].nearest_one(&unit)?;
        Some((found.squared_distance / self.spaces[space].dims() as Real).sqrt())
    }
}

#[derive(Serialize)]
struct MemoryRecordRef<'a> {
    spaces: &'a [OutcomeSpace],
    episodes: &'a [Episode],
}

impl Serialize for Memory {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        MemoryRecordRef {
            spaces: &self.spaces,
            episodes: &self.episodes,
        }
        .serialize(serializer)
    }
}
