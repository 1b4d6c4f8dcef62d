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
use crate::space::OutcomeSpace;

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
    by_size: Vec<BTreeMap<usize, OutcomeIndex>>,
    /// Per space, per distinct point of `indices`: the (policy size, episode) of its
    /// shortest policy, the earliest among equals. All entries of a point share its
    /// distance to any target, so this is the point's best entry for the inverse model.
    shortest: Vec<Vec<(usize, usize)>>,
    /// Which entries the inverse model compares.
    inverse_rule: InverseRule,
}

impl Memory {
    /// An empty memory over `spaces`, its inverse model on the default rule.
    pub fn new(spaces: Vec<OutcomeSpace>) -> Self {
        let indices = spaces.iter().map(|s| OutcomeIndex::new(s.dims())).collect();
        let procedure_indices = spaces.iter().map(|s| OutcomeIndex::new(s.dims())).collect();
        let by_size = spaces.iter().map(|_| BTreeMap::new()).collect();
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
            let dims = self.spaces[space].dims();
            self.by_size[space]
                .entry(size)
                .or_insert_with(|| OutcomeIndex::new(dims))
                .insert(&unit, number);
            if episode.procedure.is_some() {
                self.procedure_indices[space].insert(&unit, number);
            }
        }
        self.episodes.push(episode);
        number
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

    /// A space's outcomes per policy size, smallest size first.
    pub fn indices_by_size(&self, space: usize) -> impl Iterator<Item = (usize, &OutcomeIndex)> {
        self.by_size[space]
            .iter()
            .map(|(size, index)| (*size, index))
    }

    /// The nearest reached outcome to `point` (own units) and its normalised distance.
    pub fn nearest_outcome(&self, space: usize, point: &[Real]) -> Option<(Vec<Real>, Real)> {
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
