//! The buffers a YuMi execution reuses between its steps, and the spare each thread keeps
//! between executions. A child of `yumi_world.rs`.

use crate::math::Real;
use crate::world::collision::CollisionScratch;
use crate::world::dmp::DmpRollout;
use crate::world::kinematics::ArmPose;

/// Buffers one execution reuses between steps, so that the hot loop allocates nothing.
pub(super) struct Scratch {
    pub(super) pose: ArmPose,
    pub(super) collision: CollisionScratch,
    pub(super) rollout: DmpRollout,
    pub(super) goal: Vec<Real>,
    pub(super) weight: Vec<Real>,
    pub(super) previous: Vec<Real>,
    /// Each joint's largest change in one step of the current primitive.
    pub(super) largest_step: Vec<Real>,
    pub(super) crossing: Vec<Real>,
    pub(super) end: Vec<Real>,
    /// Where the current primitive starts (`YumiWorld::run_in`).
    pub(super) posture: Vec<Real>,
}

impl Scratch {
    fn new(dof: usize) -> Self {
        let zeros = vec![0.0; dof];
        Self {
            pose: ArmPose::new(dof),
            collision: CollisionScratch::default(),
            rollout: DmpRollout::default(),
            goal: Vec::with_capacity(dof),
            weight: Vec::with_capacity(dof),
            previous: zeros.clone(),
            largest_step: zeros.clone(),
            crossing: zeros.clone(),
            end: zeros.clone(),
            posture: zeros,
        }
    }

    /// A spare from this thread's last execution when there is one of the right size, or
    /// new buffers. What a spare holds is overwritten before it is read, so reusing one
    /// changes no result; it saves a dozen allocations per execution.
    pub(super) fn take(dof: usize) -> Self {
        SPARE_SCRATCH
            .with_borrow_mut(Option::take)
            .filter(|spare| spare.previous.len() == dof)
            .unwrap_or_else(|| Self::new(dof))
    }

    /// Leaves these buffers for this thread's next execution.
    pub(super) fn give_back(self) {
        SPARE_SCRATCH.with_borrow_mut(|spare| *spare = Some(self));
    }
}

thread_local! {
    /// The buffers of this thread's last execution ([`Scratch::take`]).
    static SPARE_SCRATCH: std::cell::RefCell<Option<Scratch>> = const { std::cell::RefCell::new(None) };
}
