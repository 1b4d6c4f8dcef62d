//! The buffers a collision test keeps between steps: the frames' rotations, the shapes'
//! bounding centres and their exact bounds. A child of `collision.rs`.

use super::MovingShape;
use crate::math::{Isometry3, Vector3};
use crate::world::shape_bounds::{Rotation, exact_bounds as bounds};

/// Buffers of [`super::CollisionModel::first_contact_in`], kept by the caller between steps.
#[derive(Clone, Debug, Default)]
pub struct CollisionScratch {
    /// Each frame's rotation matrix at this step.
    pub(super) rotations: Vec<Rotation>,
    /// Each shape's bounding centre at this step.
    pub(super) centres: Vec<Vector3>,
    /// Each shape's exact bounds at this step, when a test has needed them.
    pub(super) exact: ExactBounds,
}

/// Each shape's exact bounds, computed when a test first needs them, and the step they
/// were computed at (`bounds[i]` holds this step's bounds when `stamps[i] == step`). A
/// field of its own, so that the step's rotations can be read while it is filled.
#[derive(Clone, Debug, Default)]
pub(super) struct ExactBounds {
    bounds: Vec<(Vector3, Vector3)>,
    stamps: Vec<u64>,
    step: u64,
}

impl ExactBounds {
    /// A new step for `shapes` shapes: every bound computed before is stale.
    pub(super) fn next_step(&mut self, shapes: usize) {
        // Stamps start at 0 and steps count from 1, so no stale bounds are ever used.
        self.step += 1;
        self.bounds
            .resize(shapes, (Vector3::zeros(), Vector3::zeros()));
        self.stamps.resize(shapes, 0);
    }

    /// The exact bounds of `shape` (the `index`-th) with its frame at `frame`, computed once
    /// per step.
    pub(super) fn get(
        &mut self,
        index: usize,
        shape: &MovingShape,
        frame: &Isometry3,
    ) -> (Vector3, Vector3) {
        if self.stamps[index] != self.step {
            self.bounds[index] = bounds(&shape.geometry, frame);
            self.stamps[index] = self.step;
        }
        self.bounds[index]
    }
}
