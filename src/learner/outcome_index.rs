//! The only user of kiddo: a nearest-neighbour index of the outcomes reached in one space,
//! in normalised coordinates, safe with any number of identical outcomes.
//!
//! Identical outcomes are frequent (a repeated demonstration reaches the same point), and
//! kiddo's mutable tree refuses to split a bucket whose points all share a coordinate. So
//! the index keeps each distinct point once, with the episodes that reached it, and files
//! it in the tree under a key moved by less than 1e-9 (a fixed function of its id), so no
//! two keys share a coordinate. Distances are then recomputed from the true points, so
//! results are exact up to the order of points closer than 1e-9 to each other.
//!
//! The index holds one entry per outcome of a run's every episode (a million-episode run
//! keeps several million), so it is laid out compactly (issue 20): the points in one flat
//! array, each point's first episode inline (the others, for the points reached more than
//! once, aside), and the distinct points found by a 64-bit hash of their bits, checked
//! against the point itself (the rare point whose hash another one holds is kept aside by
//! its full bits).

use std::collections::hash_map::Entry;
use std::collections::{BTreeMap, HashMap};
use std::num::NonZeroUsize;

use kiddo::{MutableKdTree, SquaredEuclidean};

use crate::math::Real;

/// Largest shift of a key from its point, per coordinate.
const KEY_SHIFT: Real = 1e-9;
/// Most dimensions a space may have (the bit-pattern keys of distinct points are arrays).
pub const MAX_DIMS: usize = 8;

/// A distinct outcome of the index.
#[derive(Clone, Debug, PartialEq)]
pub struct Neighbour {
    /// Id of the distinct point (dense, in insertion order).
    pub id: usize,
    /// Squared Euclidean distance in normalised coordinates.
    pub squared_distance: Real,
}

enum Tree {
    D1(Box<MutableKdTree<Real, 1>>),
    D2(Box<MutableKdTree<Real, 2>>),
    D3(Box<MutableKdTree<Real, 3>>),
    D4(Box<MutableKdTree<Real, 4>>),
    D5(Box<MutableKdTree<Real, 5>>),
    D6(Box<MutableKdTree<Real, 6>>),
    /// More dimensions than the trees above: a linear scan.
    Scan,
}

/// The index of one outcome space.
pub struct OutcomeIndex {
    dims: usize,
    /// The distinct points, `dims` numbers each, in id order.
    points: Vec<Real>,
    /// The first entry of each distinct point.
    first: Vec<usize>,
    /// Every entry of the points reached more than once, in insertion order.
    more: HashMap<usize, Vec<usize>>,
    /// Entries over all points, kept so that [`OutcomeIndex::len`] is O(1) (it is read at
    /// every episode, issue 20).
    count: usize,
    /// A distinct point's id by the hash of its bits.
    lookup: HashMap<u64, usize>,
    /// The ids of the points whose hash another point held first, by their bits.
    collided: BTreeMap<[u64; MAX_DIMS], usize>,
    tree: Tree,
}

impl OutcomeIndex {
    /// An empty index of `dims`-dimensional normalised points (at most [`MAX_DIMS`]).
    pub fn new(dims: usize) -> Self {
        assert!(
            dims <= MAX_DIMS,
            "outcome spaces have at most {MAX_DIMS} dimensions"
        );
        let tree = match dims {
            1 => Tree::D1(Box::default()),
            2 => Tree::D2(Box::default()),
            3 => Tree::D3(Box::default()),
            4 => Tree::D4(Box::default()),
            5 => Tree::D5(Box::default()),
            6 => Tree::D6(Box::default()),
            _ => Tree::Scan,
        };
        Self {
            dims,
            points: Vec::new(),
            first: Vec::new(),
            more: HashMap::new(),
            count: 0,
            lookup: HashMap::new(),
            collided: BTreeMap::new(),
            tree,
        }
    }

    /// Records that `entry` (an episode number) reached the normalised `point`. Returns the
    /// id of its distinct point.
    pub fn insert(&mut self, point: &[Real], entry: usize) -> usize {
        debug_assert_eq!(point.len(), self.dims);
        self.count += 1;
        let mut bits = [0u64; MAX_DIMS];
        for (bit, x) in bits.iter_mut().zip(point) {
            *bit = canonical(*x).to_bits();
        }
        let hash = bits_hash(&bits);
        if let Some(id) = self.known(hash, &bits) {
            let first = self.first[id];
            self.more
                .entry(id)
                .or_insert_with(|| vec![first])
                .push(entry);
            return id;
        }
        let id = self.first.len();
        self.points.extend_from_slice(point);
        self.first.push(entry);
        match self.lookup.entry(hash) {
            Entry::Occupied(_) => {
                self.collided.insert(bits, id);
            }
            Entry::Vacant(slot) => {
                slot.insert(id);
            }
        }
        let key = |d: usize| point[d] + KEY_SHIFT * unit_hash(id * 8 + d);
        let item = id as u32;
        let added = match &mut self.tree {
            Tree::D1(t) => t.add(&std::array::from_fn(key), item),
            Tree::D2(t) => t.add(&std::array::from_fn(key), item),
            Tree::D3(t) => t.add(&std::array::from_fn(key), item),
            Tree::D4(t) => t.add(&std::array::from_fn(key), item),
            Tree::D5(t) => t.add(&std::array::from_fn(key), item),
            Tree::D6(t) => t.add(&std::array::from_fn(key), item),
            Tree::Scan => Ok(()),
        };
        // Keys never share a coordinate, so a split cannot fail; if kiddo ever refused one
        // anyway, a linear scan keeps the index correct.
        if added.is_err() {
            self.tree = Tree::Scan;
        }
        id
    }

    /// The id of the distinct point of these bits, if it was reached.
    fn known(&self, hash: u64, bits: &[u64; MAX_DIMS]) -> Option<usize> {
        let id = *self.lookup.get(&hash)?;
        let same = self
            .point(id)
            .iter()
            .zip(bits)
            .all(|(x, bit)| canonical(*x).to_bits() == *bit);
        if same {
            Some(id)
        } else {
            self.collided.get(bits).copied()
        }
    }

    /// The `k` distinct points nearest to `query`, nearest first (ties by id).
    pub fn nearest(&self, query: &[Real], k: usize) -> Vec<Neighbour> {
        let Some(count) = NonZeroUsize::new(k.min(self.distinct())) else {
            return Vec::new();
        };
        let ids: Vec<usize> = match &self.tree {
            Tree::D1(t) => query_tree(t, query, count),
            Tree::D2(t) => query_tree(t, query, count),
            Tree::D3(t) => query_tree(t, query, count),
            Tree::D4(t) => query_tree(t, query, count),
            Tree::D5(t) => query_tree(t, query, count),
            Tree::D6(t) => query_tree(t, query, count),
            Tree::Scan => (0..self.distinct()).collect(),
        };
        let mut found: Vec<Neighbour> = ids
            .into_iter()
            .map(|id| Neighbour {
                id,
                squared_distance: squared_distance(self.point(id), query),
            })
            .collect();
        found.sort_by(|a, b| {
            a.squared_distance
                .total_cmp(&b.squared_distance)
                .then(a.id.cmp(&b.id))
        });
        found.truncate(count.get());
        found
    }

    /// The nearest distinct point, if any (up to the order of points closer than 1e-9 to
    /// each other, as the tree sees shifted keys).
    pub fn nearest_one(&self, query: &[Real]) -> Option<Neighbour> {
        if self.first.is_empty() {
            return None;
        }
        let id = match &self.tree {
            Tree::D1(t) => nearest_in_tree(t, query),
            Tree::D2(t) => nearest_in_tree(t, query),
            Tree::D3(t) => nearest_in_tree(t, query),
            Tree::D4(t) => nearest_in_tree(t, query),
            Tree::D5(t) => nearest_in_tree(t, query),
            Tree::D6(t) => nearest_in_tree(t, query),
            Tree::Scan => return self.nearest(query, 1).into_iter().next(),
        };
        Some(Neighbour {
            id,
            squared_distance: squared_distance(self.point(id), query),
        })
    }

    /// The normalised point of a distinct id.
    pub fn point(&self, id: usize) -> &[Real] {
        &self.points[id * self.dims..(id + 1) * self.dims]
    }

    /// The entries (episodes) that reached a distinct point, in insertion order.
    pub fn entries(&self, id: usize) -> &[usize] {
        match self.more.get(&id) {
            Some(all) => all,
            None => std::slice::from_ref(&self.first[id]),
        }
    }

    /// Dimensions of its points.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// Number of distinct points.
    pub fn distinct(&self) -> usize {
        self.first.len()
    }

    /// Number of entries (with repeats).
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether nothing was reached.
    pub fn is_empty(&self) -> bool {
        self.first.is_empty()
    }
}

/// The tree's candidates: a few more than asked, since keys are shifted from the points.
fn query_tree<const K: usize>(
    tree: &MutableKdTree<Real, K>,
    query: &[Real],
    count: NonZeroUsize,
) -> Vec<usize> {
    let point: [Real; K] = std::array::from_fn(|d| query[d]);
    let wanted = NonZeroUsize::new(count.get() + 2).unwrap_or(count);
    tree.query(&point)
        .nearest_n::<SquaredEuclidean<Real>>(wanted)
        .execute()
        .into_iter()
        .map(|found| found.item as usize)
        .collect()
}

fn nearest_in_tree<const K: usize>(tree: &MutableKdTree<Real, K>, query: &[Real]) -> usize {
    let point: [Real; K] = std::array::from_fn(|d| query[d]);
    tree.query(&point)
        .nearest_one::<SquaredEuclidean<Real>>()
        .execute()
        .item as usize
}

fn squared_distance(a: &[Real], b: &[Real]) -> Real {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// A 64-bit hash of a point's bits (splitmix64 steps over its coordinates): which bucket
/// the index looks in; the point itself decides.
fn bits_hash(bits: &[u64; MAX_DIMS]) -> u64 {
    bits.iter().fold(0x243F_6A88_85A3_08D3u64, |h, b| {
        let mut z = (h ^ b).wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    })
}

/// -0.0 and 0.0 are the same outcome.
fn canonical(x: Real) -> Real {
    if x == 0.0 { 0.0 } else { x }
}

/// A fixed pseudo-random number in [0, 1) for `n` (splitmix64).
fn unit_hash(n: usize) -> Real {
    let mut z = (n as u64).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as Real / (1u64 << 53) as Real
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_thousand_identical_points_are_one_distinct_point_and_still_query() {
        let mut index = OutcomeIndex::new(2);
        for entry in 0..10_000 {
            index.insert(&[0.5, 0.5], entry);
        }
        index.insert(&[0.9, 0.1], 10_000);
        assert_eq!(index.distinct(), 2);
        assert_eq!(index.len(), 10_001);
        let near = index.nearest(&[0.49, 0.5], 2);
        assert_eq!(near[0].id, 0);
        assert_eq!(index.entries(near[0].id).len(), 10_000);
        assert_eq!(near[1].id, 1);
        assert!((near[0].squared_distance - 1e-4).abs() < 1e-12);
    }

    #[test]
    fn many_points_sharing_one_coordinate_do_not_break_the_tree() {
        // Sounds with the objects close together all have l = 1 exactly.
        let mut index = OutcomeIndex::new(3);
        for i in 0..5_000 {
            let x = (i % 97) as Real / 97.0;
            index.insert(&[x, 1.0, (i / 97) as Real / 60.0], i);
        }
        assert!(matches!(index.tree, Tree::D3(_)), "the tree held");
        let near = index.nearest_one(&[3.0 / 97.0, 1.0, 2.0 / 60.0]).unwrap();
        assert_eq!(index.point(near.id), &[3.0 / 97.0, 1.0, 2.0 / 60.0]);
        assert_eq!(near.squared_distance, 0.0);
    }

    #[test]
    fn nearest_agrees_with_a_linear_scan() {
        let mut index = OutcomeIndex::new(4);
        let point = |i: usize| -> Vec<Real> { (0..4).map(|d| unit_hash(i * 4 + d + 99)).collect() };
        for i in 0..2_000 {
            index.insert(&point(i), i);
        }
        for q in 0..50 {
            let query = point(100_000 + q);
            let mut scan: Vec<(Real, usize)> = (0..2_000)
                .map(|i| (squared_distance(&point(i), &query), i))
                .collect();
            scan.sort_by(|a, b| a.0.total_cmp(&b.0));
            let found: Vec<usize> = index.nearest(&query, 10).iter().map(|n| n.id).collect();
            let expected: Vec<usize> = scan[..10].iter().map(|s| s.1).collect();
            assert_eq!(found, expected);
        }
    }

    #[test]
    fn a_point_whose_hash_another_holds_is_still_its_own_distinct_point() {
        let mut index = OutcomeIndex::new(2);
        assert_eq!(index.insert(&[0.1, 0.2], 7), 0);
        // Make the next point's hash collide with the first's, as a 64-bit hash may.
        let mut bits = [0u64; MAX_DIMS];
        bits[0] = 0.3f64.to_bits();
        bits[1] = 0.4f64.to_bits();
        index.lookup.insert(bits_hash(&bits), 0);
        assert_eq!(index.insert(&[0.3, 0.4], 8), 1);
        assert_eq!(index.insert(&[0.3, 0.4], 9), 1);
        assert_eq!(index.insert(&[0.1, 0.2], 10), 0);
        assert_eq!(index.entries(0), [7, 10]);
        assert_eq!(index.entries(1), [8, 9]);
        assert_eq!(index.point(1), [0.3, 0.4]);
        assert_eq!((index.distinct(), index.len()), (2, 4));
        assert_eq!(index.nearest_one(&[0.3, 0.41]).map(|n| n.id), Some(1));
    }

    #[test]
    fn minus_zero_and_zero_are_one_outcome() {
        let mut index = OutcomeIndex::new(2);
        assert_eq!(index.insert(&[-0.0, 0.5], 1), 0);
        assert_eq!(index.insert(&[0.0, 0.5], 2), 0);
        assert_eq!(index.entries(0), [1, 2]);
    }

    #[test]
    fn an_empty_index_finds_nothing() {
        assert!(OutcomeIndex::new(2).nearest(&[0.0, 0.0], 10).is_empty());
    }
}
