//! Complex policies as the learner sees them: sequences of primitives of normalised
//! parameters.
//!
//! A policy keeps all its parameters in one allocation, primitive after primitive, with no
//! spare capacity, and lends its primitives out as slices. A memory holds one policy per
//! episode: with one `Vec` per primitive, a restored 30,000-episode state spent 29.0 MB of
//! heap on its 213,074 primitives, 136 bytes for each one's 112 bytes of numbers before
//! the allocator's own overhead; flat, 23.9 MB, the numbers alone (issue 20,
//! `docs/performance.md`). Saves still write a policy as a sequence of sequences, byte
//! for byte as before ([`policy_serde`](super::policy_serde)).

use rand::Rng;
use rand_distr::{Distribution, Normal};
use smallvec::SmallVec;

use crate::math::Real;
use crate::world::{Primitive, RaggedPolicy};

/// A complex policy: any number of primitives, all of the same size, executed one after
/// the other.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ComplexPolicy {
    /// Every primitive's parameters, one primitive after the other.
    parameters: Box<[Real]>,
    /// Number of primitives. Kept rather than their size so that primitives without
    /// parameters still count: a damaged save's `[[]]` is refused by the memory's checks
    /// as one primitive of 0 values, as it was before policies were flat.
    primitives: usize,
}

impl ComplexPolicy {
    /// The policy of one primitive.
    pub fn single(primitive: Primitive) -> Self {
        Self {
            parameters: primitive.0.into_boxed_slice(),
            primitives: 1,
        }
    }

    /// The policy of `primitives` primitives of `width` parameters each, drawn from
    /// `parameter` in order (the first primitive's parameters first).
    pub fn from_fn(primitives: usize, width: usize, parameter: impl FnMut() -> Real) -> Self {
        Self {
            parameters: std::iter::repeat_with(parameter)
                .take(primitives * width)
                .collect(),
            primitives,
        }
    }

    /// The policy of `primitives` in order; an error if they differ in size.
    pub fn from_primitives<P: AsRef<[Real]>>(
        primitives: impl IntoIterator<Item = P>,
    ) -> Result<Self, RaggedPolicy> {
        // Gathered first, so that the parameters are allocated once at their size (a
        // procedure's adapted policy grew by reallocation, issue 20's lean loop).
        let primitives: SmallVec<[P; 4]> = primitives.into_iter().collect();
        let mut parameters = Vec::with_capacity(primitives.iter().map(|p| p.as_ref().len()).sum());
        let (mut count, mut width) = (0, 0);
        for primitive in primitives {
            let values = primitive.as_ref();
            if count > 0 && values.len() != width {
                return Err(RaggedPolicy {
                    primitive: count,
                    expected: width,
                    found: values.len(),
                });
            }
            width = values.len();
            parameters.extend_from_slice(values);
            count += 1;
        }
        Ok(Self::from_flat(parameters, count))
    }

    /// The policy of `primitives` primitives whose parameters, one primitive after the
    /// other, are `parameters`; the caller has checked that they cut into equal parts.
    pub(super) fn from_flat(parameters: Vec<Real>, primitives: usize) -> Self {
        debug_assert!(
            parameters
                .len()
                .checked_rem(primitives)
                .unwrap_or(parameters.len())
                == 0,
            "{} parameters in {primitives} primitives",
            parameters.len()
        );
        Self {
            parameters: parameters.into_boxed_slice(),
            primitives,
        }
    }

    /// Number of primitives (`n` in the performance `d * gamma^n`).
    pub fn len(&self) -> usize {
        self.primitives
    }

    /// Whether the policy holds no primitive.
    pub fn is_empty(&self) -> bool {
        self.primitives == 0
    }

    /// Parameters per primitive (0 for the empty policy).
    pub fn width(&self) -> usize {
        self.parameters
            .len()
            .checked_div(self.primitives)
            .unwrap_or(0)
    }

    /// Every parameter, one primitive after the other.
    pub fn parameters(&self) -> &[Real] {
        &self.parameters
    }

    /// Every parameter, to change in place (the primitives keep their size).
    pub fn parameters_mut(&mut self) -> &mut [Real] {
        &mut self.parameters
    }

    /// The primitives in order.
    pub fn primitives(
        &self,
    ) -> impl ExactSizeIterator<Item = &[Real]> + DoubleEndedIterator + Clone + '_ {
        let width = self.width();
        (0..self.primitives).map(move |index| &self.parameters[index * width..][..width])
    }

    /// Primitive `index`, if the policy has it.
    pub fn primitive(&self, index: usize) -> Option<&[Real]> {
        let width = self.width();
        (index < self.primitives).then(|| &self.parameters[index * width..][..width])
    }

    /// The last primitive, to change in place (a search tries candidates for it).
    pub fn last_primitive_mut(&mut self) -> Option<&mut [Real]> {
        let width = self.width();
        let last = self.primitives.checked_sub(1)?;
        self.parameters.get_mut(last * width..)
    }

    /// Appends `primitive`; an error, the policy unchanged, if its size is not that of the
    /// primitives already there.
    pub fn push(&mut self, primitive: &[Real]) -> Result<(), RaggedPolicy> {
        if !self.is_empty() && primitive.len() != self.width() {
            return Err(RaggedPolicy {
                primitive: self.primitives,
                expected: self.width(),
                found: primitive.len(),
            });
        }
        let mut parameters = std::mem::take(&mut self.parameters).into_vec();
        parameters.extend_from_slice(primitive);
        self.parameters = parameters.into_boxed_slice();
        self.primitives += 1;
        Ok(())
    }

    /// The policy with every parameter plus N(0, sigma^2), clipped to `[-1, 1]`: how
    /// mimicry repeats a demonstration (SPEC 2.3) and how local exploration perturbs one.
    /// A non-positive or non-finite `sigma` leaves the policy as it is. The draws follow the
    /// parameters in order, first primitive first.
    pub fn perturbed<R: Rng>(&self, sigma: Real, rng: &mut R) -> ComplexPolicy {
        let Ok(noise) = Normal::new(0.0, sigma) else {
            return self.clone();
        };
        Self {
            parameters: self
                .parameters
                .iter()
                .map(|x| (x + noise.sample(rng)).clamp(-1.0, 1.0))
                .collect(),
            primitives: self.primitives,
        }
    }
}

impl From<Primitive> for ComplexPolicy {
    fn from(primitive: Primitive) -> Self {
        Self::single(primitive)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two() -> ComplexPolicy {
        ComplexPolicy::from_primitives([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]).unwrap()
    }

    #[test]
    fn a_policy_is_no_larger_than_the_list_it_replaces() {
        assert_eq!(
            std::mem::size_of::<ComplexPolicy>(),
            std::mem::size_of::<Vec<Primitive>>()
        );
    }

    #[test]
    fn primitives_are_cut_from_the_flat_parameters_in_order() {
        let policy = two();
        assert_eq!((policy.len(), policy.width()), (2, 3));
        assert_eq!(policy.parameters(), &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
        let primitives: Vec<&[Real]> = policy.primitives().collect();
        assert_eq!(primitives, [&[0.1, 0.2, 0.3][..], &[0.4, 0.5, 0.6][..]]);
        assert_eq!(policy.primitive(1), Some(&[0.4, 0.5, 0.6][..]));
        assert_eq!(policy.primitive(2), None);
        assert_eq!(policy.primitives().next_back(), policy.primitive(1));
    }

    #[test]
    fn the_empty_policy_has_no_primitive_and_no_width() {
        let empty = ComplexPolicy::default();
        assert!(empty.is_empty());
        assert_eq!((empty.len(), empty.width()), (0, 0));
        assert_eq!(empty.primitives().count(), 0);
        assert_eq!(
            ComplexPolicy::from_primitives(Vec::<Vec<Real>>::new()),
            Ok(empty)
        );
    }

    #[test]
    fn primitives_without_parameters_still_count() {
        let policy = ComplexPolicy::from_primitives([[0.0; 0], [0.0; 0]]).unwrap();
        assert_eq!((policy.len(), policy.width()), (2, 0));
        let empty: &[Real] = &[];
        assert_eq!(policy.primitives().collect::<Vec<_>>(), [empty, empty]);
        assert_eq!(policy, ComplexPolicy::from_fn(2, 0, || 1.0));
    }

    #[test]
    fn a_ragged_policy_is_refused_where_it_breaks() {
        let ragged = ComplexPolicy::from_primitives([vec![0.0; 3], vec![0.0; 3], vec![0.0; 2]]);
        let expected = RaggedPolicy {
            primitive: 2,
            expected: 3,
            found: 2,
        };
        assert_eq!(ragged, Err(expected.clone()));
        let mut policy = two();
        assert_eq!(
            policy.push(&[0.0; 2]),
            Err(RaggedPolicy {
                primitive: 2,
                ..expected
            })
        );
        assert_eq!(policy, two());
    }

    #[test]
    fn push_and_the_last_primitive_edit_the_flat_parameters() {
        let mut policy = ComplexPolicy::default();
        assert_eq!(policy.last_primitive_mut(), None);
        policy.push(&[0.1, 0.2, 0.3]).unwrap();
        policy.push(&[0.0; 3]).unwrap();
        policy
            .last_primitive_mut()
            .unwrap()
            .copy_from_slice(&[0.4, 0.5, 0.6]);
        assert_eq!(policy, two());
        assert_eq!(
            ComplexPolicy::single(Primitive(vec![0.1, 0.2])),
            ComplexPolicy::from_primitives([[0.1, 0.2]]).unwrap()
        );
    }

    #[test]
    fn from_fn_draws_the_first_primitive_first() {
        let mut next = 0.0;
        let policy = ComplexPolicy::from_fn(2, 3, || {
            next += 0.1;
            next
        });
        let first: Vec<Real> = policy.primitive(0).unwrap().to_vec();
        assert!(first[0] < first[2] && first[2] < policy.primitive(1).unwrap()[0]);
    }
}
