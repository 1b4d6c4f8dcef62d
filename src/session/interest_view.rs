//! The interest of one outcome space as the console's heat map draws it: the leaves of its
//! region trees (one strategy's, or every strategy's) projected on two chosen dimensions,
//! Omega3 (4-D) and Omega4 (3-D) included, with the regions the draws follow marked.

use crate::learner::{Learner, Strategy};
use crate::math::Real;
use crate::space::OutcomeSpace;

/// Which trees of the space to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StrategyFilter {
    /// Every strategy's tree of the space, overlaid (the best interest shows on top).
    Best,
    /// One strategy's tree.
    Only(Strategy),
}

/// One leaf, projected.
#[derive(Clone, Debug, PartialEq)]
pub struct LeafView {
    /// Lower corner on the two dimensions, in the space's units.
    pub lower: [Real; 2],
    /// Upper corner on the two dimensions.
    pub upper: [Real; 2],
    /// The leaf's interest.
    pub interest: Real,
    /// Its rank among the top regions over all pairs (1 the most interesting), if there.
    pub rank: Option<usize>,
    /// The strategy whose tree it is.
    pub strategy: Strategy,
}

/// The leaves of a space on two of its dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct InterestView {
    pub space: usize,
    /// The two dimensions shown.
    pub dims: [usize; 2],
    /// The bounds of those dimensions: ([lower x, lower y], [upper x, upper y]).
    pub bounds: ([Real; 2], [Real; 2]),
    /// The leaves, lowest interest first (so the most interesting are drawn last).
    pub leaves: Vec<LeafView>,
    /// The largest interest among them (0 when none is positive).
    pub max_interest: Real,
}

impl InterestView {
    /// The view of `space` through `filter` on dimensions `dims` (taken modulo the space's
    /// dimension count, so any pair of numbers is a valid choice).
    pub fn of(
        learner: &Learner,
        spaces: &[OutcomeSpace],
        space: usize,
        filter: StrategyFilter,
        dims: [usize; 2],
    ) -> Option<Self> {
        let spec = spaces.get(space)?;
        let n = spec.dims();
        let dims = if n == 1 {
            [0, 0]
        } else {
            [dims[0] % n, dims[1] % n]
        };
        let interest = &learner.state.interest;
        let top = interest.top_regions();
        let mut leaves = Vec::new();
        for (tree_index, ((tree_space, strategy), tree)) in
            interest.pairs().iter().zip(interest.trees()).enumerate()
        {
            if *tree_space != space {
                continue;
            }
            if let StrategyFilter::Only(only) = filter
                && only != *strategy
            {
                continue;
            }
            for (id, leaf) in tree.leaves() {
                let lower = spec.denormalise(&leaf.lower);
                let upper = spec.denormalise(&leaf.upper);
                leaves.push(LeafView {
                    lower: [lower[dims[0]], lower[dims[1]]],
                    upper: [upper[dims[0]], upper[dims[1]]],
                    interest: leaf.interest(),
                    rank: top
                        .iter()
                        .position(|(t, r, _)| (*t, *r) == (tree_index, id))
                        .map(|i| i + 1),
                    strategy: *strategy,
                });
            }
        }
        leaves.sort_by(|a, b| a.interest.total_cmp(&b.interest));
        let max_interest = leaves.iter().map(|l| l.interest).fold(0.0, Real::max);
        Some(Self {
            space,
            dims,
            bounds: (
                [spec.lower[dims[0]], spec.lower[dims[1]]],
                [spec.upper[dims[0]], spec.upper[dims[1]]],
            ),
            leaves,
            max_interest,
        })
    }
}
