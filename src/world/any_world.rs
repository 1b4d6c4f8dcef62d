//! The world a scenario chose, behind one type so sessions need no generics.

use crate::space::OutcomeSpace;
use crate::world::planar_arm::PlanarArm;
use crate::world::{ComplexPolicy, Outcome, World, YumiWorld};

/// Either world.
pub enum AnyWorld {
    /// The YuMi arm and the interactive table.
    Yumi(Box<YumiWorld>),
    /// explauto's planar arm.
    PlanarArm(PlanarArm),
}

impl AnyWorld {
    /// The YuMi world, if this is it.
    pub fn yumi(&self) -> Option<&YumiWorld> {
        match self {
            Self::Yumi(world) => Some(world),
            Self::PlanarArm(_) => None,
        }
    }

    /// The world's name in files (`yumi`, `planar_arm`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Yumi(_) => "yumi",
            Self::PlanarArm(_) => "planar_arm",
        }
    }
}

impl World for AnyWorld {
    fn spaces(&self) -> &[OutcomeSpace] {
        match self {
            Self::Yumi(world) => world.spaces(),
            Self::PlanarArm(world) => world.spaces(),
        }
    }

    fn primitive_dims(&self) -> usize {
        match self {
            Self::Yumi(world) => world.primitive_dims(),
            Self::PlanarArm(world) => world.primitive_dims(),
        }
    }

    fn execute(&self, policy: &ComplexPolicy) -> Outcome {
        match self {
            Self::Yumi(world) => world.execute(policy),
            Self::PlanarArm(world) => world.execute(policy),
        }
    }

    fn execute_keyed(&self, policy: &ComplexPolicy, noise_key: u64) -> Outcome {
        match self {
            Self::Yumi(world) => world.execute_keyed(policy, noise_key),
            Self::PlanarArm(world) => world.execute_keyed(policy, noise_key),
        }
    }
}
