//! The planar arm: a second, much simpler world for comparison with explauto's classic
//! simple-arm task. A policy sets the joint angles directly (no DMP) and the only outcome is
//! where the hand ends up, with a little Gaussian noise.
//!
//! # The arm
//!
//! [`PlanarArmSettings::joints`] revolute joints (7 by default) in a plane, each limited to
//! `[-joint_limit, joint_limit]` (`pi / 3` by default). The base is at the origin and the
//! arm lies along `+x` when every angle is zero. Link `i` (0-based, from the base) has the
//! length
//!
//! ```text
//! l_i = r^(-i) / (r^0 + r^(-1) + ... + r^(-(n-1)))
//! ```
//!
//! with `r` = [`PlanarArmSettings::length_ratio`] ([`DEFAULT_LENGTH_RATIO`] = 1.5): each
//! link is the previous one divided by `r`, and the lengths are normalised so that the
//! fully stretched arm has length 1. Forward kinematics takes the cumulative sums of the
//! angles, `phi_i = a_0 + ... + a_i`, and the hand is `sum_i l_i (cos phi_i, sin phi_i)`.
//!
//! # Policies
//!
//! A primitive has one parameter per joint in `[-1, 1]` (clipped first), mapped linearly to
//! `[-joint_limit, joint_limit]`: it is a posture. A complex policy of several primitives
//! moves through the postures in order and the hand position reported is that of the
//! **last** primitive's posture (the earlier ones change nothing, not even the noise). The
//! empty policy reaches nothing (no space, no cancellation); a primitive with the wrong
//! number of parameters cancels the whole policy with
//! [`Cancellation::MalformedPrimitive`].
//!
//! # Outcome and noise
//!
//! One outcome space, `hand`: `x` in `[-0.5, 1]`, `y` in `[-1, 1]`. Each coordinate of the
//! hand gets independent Gaussian noise of standard deviation [`PlanarArmSettings::noise`]
//! (0.02 by default), then the point is clipped into the space's bounds.
//!
//! The noise is drawn afresh at every execution, as explauto draws it, yet reproducibly:
//! [`World::execute_keyed`] takes its two standard normal draws from splitmix64 outputs of
//! the noise key mixed with [`PlanarArmSettings::noise_seed`], and from nothing else. The
//! learner keys each episode by the run's seed and the episode's number, the execution
//! evaluation each point by the seed, the evaluation's episode and the point (see
//! [`crate::world::noise_key`]), so repeating a policy gives a new noisy outcome while a
//! run with the same seed repeats bit for bit. [`World::execute`], for callers without a
//! key, uses key 0: every such execution gets the same draw.
//!
//! The noise used to be a hash of the policy's parameters, so that the same policy always
//! got the same noise. That froze the noise per policy: re-executing a remembered policy
//! reproduced its remembered outcome exactly, which flattered the execution evaluation
//! and the comparison with explauto, whose arm never repeats a noisy outcome.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::space::OutcomeSpace;
use crate::world::noise_key::{mix, splitmix64};
use crate::world::planar_arm_error::PlanarArmError;
use crate::world::{Cancellation, ComplexPolicy, Outcome, Primitive, World};

/// Name of the planar arm's only outcome space.
pub const HAND_SPACE_NAME: &str = "hand";
/// Default number of joints.
pub const DEFAULT_JOINTS: usize = 7;
/// Most joints the settings accept.
pub const MAX_JOINTS: usize = 32;
/// Default joint limit, radians: every joint moves in `[-pi/3, pi/3]`.
pub const DEFAULT_JOINT_LIMIT: Real = std::f64::consts::FRAC_PI_3;
/// Default ratio between a link's length and the next one's (`l_i / l_{i+1}`).
pub const DEFAULT_LENGTH_RATIO: Real = 1.5;
/// Default standard deviation of the hand noise, per coordinate.
pub const DEFAULT_NOISE: Real = 0.02;
/// Lower bounds of the `hand` space (`x`, `y`).
pub const HAND_LOWER: [Real; 2] = [-0.5, -1.0];
/// Upper bounds of the `hand` space (`x`, `y`).
pub const HAND_UPPER: [Real; 2] = [1.0, 1.0];

/// The settings of the planar arm; every field has a default (see the module doc).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct PlanarArmSettings {
    /// Number of revolute joints, `1..=32`.
    pub joints: usize,
    /// Joint limit, radians: each joint moves in `[-joint_limit, joint_limit]`; in
    /// `(0, pi]`.
    pub joint_limit: Real,
    /// Ratio between a link's length and the next one's; finite and positive.
    pub length_ratio: Real,
    /// Standard deviation of the Gaussian noise on each hand coordinate; finite, `>= 0`.
    pub noise: Real,
    /// Seed mixed into every noise draw.
    pub noise_seed: u64,
}

impl Default for PlanarArmSettings {
    fn default() -> Self {
        Self {
            joints: DEFAULT_JOINTS,
            joint_limit: DEFAULT_JOINT_LIMIT,
            length_ratio: DEFAULT_LENGTH_RATIO,
            noise: DEFAULT_NOISE,
            noise_seed: 0,
        }
    }
}

impl PlanarArmSettings {
    /// What is wrong with these settings, naming the field, or `None` if they are usable.
    pub fn problem(&self) -> Option<PlanarArmError> {
        if self.joints == 0 || self.joints > MAX_JOINTS {
            return Some(PlanarArmError::Joints {
                joints: self.joints,
                max: MAX_JOINTS,
            });
        }
        if !(self.joint_limit.is_finite()
            && self.joint_limit > 0.0
            && self.joint_limit <= std::f64::consts::PI)
        {
            return Some(PlanarArmError::JointLimit(self.joint_limit));
        }
        if !(self.length_ratio.is_finite() && self.length_ratio > 0.0) {
            return Some(PlanarArmError::LengthRatio(self.length_ratio));
        }
        if !(self.noise.is_finite() && self.noise >= 0.0) {
            return Some(PlanarArmError::Noise(self.noise));
        }
        None
    }
}

/// The planar arm world (see the module doc).
#[derive(Clone, Debug)]
pub struct PlanarArm {
    settings: PlanarArmSettings,
    lengths: Vec<Real>,
    spaces: Vec<OutcomeSpace>,
}

impl PlanarArm {
    /// Builds the arm, or says what is wrong with `settings` (as `settings.problem()`).
    pub fn new(settings: PlanarArmSettings) -> Result<Self, PlanarArmError> {
        if let Some(problem) = settings.problem() {
            return Err(problem);
        }
        let lengths = link_lengths(settings.joints, settings.length_ratio);
        let spaces = vec![OutcomeSpace::new(
            HAND_SPACE_NAME,
            HAND_LOWER.to_vec(),
            HAND_UPPER.to_vec(),
        )];
        Ok(Self {
            settings,
            lengths,
            spaces,
        })
    }

    /// The settings it was built from.
    pub fn settings(&self) -> &PlanarArmSettings {
        &self.settings
    }

    /// The link lengths from the base out; they sum to 1.
    pub fn link_lengths(&self) -> &[Real] {
        &self.lengths
    }

    /// The noise-free hand position for joint angles in radians (one per joint, not
    /// clipped to the limits nor to the outcome space).
    ///
    /// # Panics
    ///
    /// If `angles` does not have one angle per joint.
    pub fn hand(&self, angles: &[Real]) -> [Real; 2] {
        assert_eq!(
            angles.len(),
            self.lengths.len(),
            "one angle per joint expected"
        );
        self.hand_at(angles.iter().copied())
    }

    /// The hand for angles as they come, one per joint.
    fn hand_at(&self, angles: impl Iterator<Item = Real>) -> [Real; 2] {
        let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
        for (angle, length) in angles.zip(&self.lengths) {
            phi += angle;
            x += length * phi.cos();
            y += length * phi.sin();
        }
        [x, y]
    }

    /// The joint angle of one normalised parameter.
    fn angle_of(&self, parameter: Real) -> Real {
        parameter.clamp(-1.0, 1.0) * self.settings.joint_limit
    }

    /// The joint angles, radians, of a primitive's normalised parameters (each clipped to
    /// `[-1, 1]` first, then scaled by the joint limit).
    pub fn angles(&self, parameters: &[Real]) -> Vec<Real> {
        parameters.iter().map(|&p| self.angle_of(p)).collect()
    }

    /// The primitive that sets `angles` (radians, clipped to the joint limits): the inverse
    /// of [`PlanarArm::angles`].
    pub fn primitive_to(&self, angles: &[Real]) -> Primitive {
        Primitive(
            angles
                .iter()
                .map(|a| (a / self.settings.joint_limit).clamp(-1.0, 1.0))
                .collect(),
        )
    }

    /// The hand position of `policy` without noise (the last primitive's posture), or
    /// `None` for the empty policy. Does not check primitive sizes: `execute_keyed` has.
    pub fn noise_free_hand(&self, policy: &ComplexPolicy) -> Option<[Real; 2]> {
        // The angles as they come: a list of them was the last temporary of the goal
        // babbling loop (issue 20's lean loop).
        policy.primitives().next_back().map(|last| {
            debug_assert_eq!(last.len(), self.lengths.len(), "one angle per joint");
            self.hand_at(last.iter().map(|&p| self.angle_of(p)))
        })
    }

    /// The two standard normal draws of the execution keyed by `noise_key`.
    fn noise_draws(&self, noise_key: u64) -> [Real; 2] {
        let state = mix(&[self.settings.noise_seed, noise_key]);
        // Two more splitmix64 outputs as uniforms (a generator seeded per execution would cost
        // more than the arm); Box-Muller with u in (0, 1] keeps the logarithm finite.
        let unit = |bits: u64| (bits >> 11) as Real / (1u64 << 53) as Real;
        let u: Real = 1.0 - unit(splitmix64(state ^ 0x5555_5555_5555_5555));
        let v: Real = unit(splitmix64(state ^ 0xAAAA_AAAA_AAAA_AAAA));
        let radius = (-2.0 * u.ln()).sqrt();
        let turn = std::f64::consts::TAU * v;
        [radius * turn.cos(), radius * turn.sin()]
    }
}

impl World for PlanarArm {
    fn spaces(&self) -> &[OutcomeSpace] {
        &self.spaces
    }

    fn primitive_dims(&self) -> usize {
        self.settings.joints
    }

    fn execute(&self, policy: &ComplexPolicy) -> Outcome {
        self.execute_keyed(policy, 0)
    }

    fn execute_keyed(&self, policy: &ComplexPolicy, noise_key: u64) -> Outcome {
        let spaces = self.spaces.len();
        let expected = self.primitive_dims();
        for (index, primitive) in policy.primitives().enumerate() {
            if primitive.len() != expected {
                return Outcome::cancelled(
                    spaces,
                    Cancellation::MalformedPrimitive {
                        primitive: index,
                        expected,
                        found: primitive.len(),
                    },
                );
            }
        }
        let Some(hand) = self.noise_free_hand(policy) else {
            return Outcome {
                points: vec![None; spaces],
                cancelled: None,
                duration_s: None,
            };
        };
        let draws = if self.settings.noise > 0.0 {
            self.noise_draws(noise_key)
        } else {
            [0.0, 0.0]
        };
        let point = (0..2)
            .map(|k| (hand[k] + self.settings.noise * draws[k]).clamp(HAND_LOWER[k], HAND_UPPER[k]))
            .collect();
        Outcome {
            points: vec![Some(point)],
            cancelled: None,
            duration_s: None,
        }
    }
}

/// The link lengths of an arm of `joints` links, each `ratio` times shorter than the
/// previous one, normalised to a total length of 1.
pub fn link_lengths(joints: usize, ratio: Real) -> Vec<Real> {
    let raw: Vec<Real> = (0..joints).map(|i| ratio.powi(-(i as i32))).collect();
    let total: Real = raw.iter().sum();
    raw.into_iter().map(|l| l / total).collect()
}

#[cfg(test)]
#[path = "planar_arm_tests.rs"]
mod tests;
