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
mod tests {
    use std::f64::consts::FRAC_PI_3;

    use super::*;
    use crate::world::episode_noise_key;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn arm() -> PlanarArm {
        PlanarArm::new(PlanarArmSettings::default()).unwrap()
    }

    fn single(parameters: Vec<Real>) -> ComplexPolicy {
        ComplexPolicy::single(Primitive(parameters))
    }

    fn random_policy(rng: &mut ChaCha8Rng, joints: usize) -> ComplexPolicy {
        single((0..joints).map(|_| rng.random_range(-1.0..=1.0)).collect())
    }

    #[test]
    fn defaults_and_validation() {
        let settings = PlanarArmSettings::default();
        assert_eq!(settings.problem(), None);
        assert_eq!(settings.joints, 7);
        assert_eq!(settings.joint_limit, FRAC_PI_3);
        let bad = [
            (
                PlanarArmSettings {
                    joints: 0,
                    ..settings.clone()
                },
                "joints",
            ),
            (
                PlanarArmSettings {
                    joints: 33,
                    ..settings.clone()
                },
                "joints",
            ),
            (
                PlanarArmSettings {
                    joint_limit: 0.0,
                    ..settings.clone()
                },
                "joint_limit",
            ),
            (
                PlanarArmSettings {
                    joint_limit: Real::NAN,
                    ..settings.clone()
                },
                "joint_limit",
            ),
            (
                PlanarArmSettings {
                    length_ratio: -1.5,
                    ..settings.clone()
                },
                "length_ratio",
            ),
            (
                PlanarArmSettings {
                    noise: -0.01,
                    ..settings.clone()
                },
                "noise",
            ),
            (
                PlanarArmSettings {
                    noise: Real::INFINITY,
                    ..settings.clone()
                },
                "noise",
            ),
        ];
        for (settings, field) in bad {
            let problem = settings.problem().expect("should be refused").to_string();
            assert!(problem.starts_with(field), "{problem}");
        }
        assert_eq!(
            PlanarArmSettings {
                joints: 32,
                ..settings
            }
            .problem(),
            None
        );
    }

    #[test]
    fn settings_parse_with_defaults() {
        let parsed: PlanarArmSettings = ron::from_str("(noise: 0.05)").unwrap();
        assert_eq!(
            parsed,
            PlanarArmSettings {
                noise: 0.05,
                ..PlanarArmSettings::default()
            }
        );
        assert!(ron::from_str::<PlanarArmSettings>("(nosie: 0.05)").is_err());
    }

    #[test]
    fn link_lengths_sum_to_one_with_ratio() {
        let arm = arm();
        let lengths = arm.link_lengths();
        assert_eq!(lengths.len(), 7);
        assert!((lengths.iter().sum::<Real>() - 1.0).abs() < 1e-12);
        for pair in lengths.windows(2) {
            assert!((pair[0] / pair[1] - 1.5).abs() < 1e-12);
        }
        // l_0 = 1 / sum 1.5^-i = (1 - 1/1.5) / (1 - 1.5^-7).
        let first = (1.0 - 1.0 / 1.5) / (1.0 - 1.5_f64.powi(-7));
        assert!((lengths[0] - first).abs() < 1e-12);
    }

    #[test]
    fn hand_at_zero_and_known_postures() {
        let arm = arm();
        let [x, y] = arm.hand(&[0.0; 7]);
        assert!((x - 1.0).abs() < 1e-12 && y.abs() < 1e-12, "{x} {y}");
        // Only the base joint turned: the straight arm rotates as a whole.
        let mut angles = [0.0; 7];
        angles[0] = FRAC_PI_3;
        let [x, y] = arm.hand(&angles);
        assert!((x - 0.5).abs() < 1e-12 && (y - 3.0_f64.sqrt() / 2.0).abs() < 1e-12);
        // Only the last joint turned by pi/3: everything but the last link stays on x.
        let mut angles = [0.0; 7];
        angles[6] = -FRAC_PI_3;
        let l = arm.link_lengths();
        let [x, y] = arm.hand(&angles);
        let straight: Real = l[..6].iter().sum();
        assert!((x - (straight + l[6] * 0.5)).abs() < 1e-12);
        assert!((y + l[6] * 3.0_f64.sqrt() / 2.0).abs() < 1e-12);
        // Joint 0 at pi/2 and joint 1 at -pi/2: link 0 up, the rest along +x.
        let mut angles = [0.0; 7];
        angles[0] = std::f64::consts::FRAC_PI_2;
        angles[1] = -std::f64::consts::FRAC_PI_2;
        let [x, y] = arm.hand(&angles);
        assert!((x - (1.0 - l[0])).abs() < 1e-12 && (y - l[0]).abs() < 1e-12);
    }

    #[test]
    fn parameters_map_linearly_to_the_limits() {
        let arm = arm();
        let angles = arm.angles(&[-1.0, -0.5, 0.0, 0.5, 1.0, 2.0, -3.0]);
        let expected = [-1.0, -0.5, 0.0, 0.5, 1.0, 1.0, -1.0].map(|p| p * FRAC_PI_3);
        for (a, e) in angles.iter().zip(expected) {
            assert!((a - e).abs() < 1e-15);
        }
        let back = arm.primitive_to(&angles);
        assert!(
            back.0[..5]
                .iter()
                .zip([-1.0, -0.5, 0.0, 0.5, 1.0])
                .all(|(b, e)| (b - e).abs() < 1e-15)
        );
        assert_eq!(arm.primitive_dims(), 7);
        assert_eq!(arm.spaces().len(), 1);
        assert_eq!(arm.spaces()[0].name, "hand");
    }

    #[test]
    fn noise_free_execution_reaches_the_exact_hand() {
        let arm = PlanarArm::new(PlanarArmSettings {
            noise: 0.0,
            ..PlanarArmSettings::default()
        })
        .unwrap();
        let mut parameters = vec![0.0; 7];
        parameters[0] = 1.0;
        let outcome = arm.execute(&single(parameters));
        let point = outcome.point(0).unwrap();
        assert!((point[0] - 0.5).abs() < 1e-12 && (point[1] - 3.0_f64.sqrt() / 2.0).abs() < 1e-12);
    }

    #[test]
    fn last_primitive_sets_the_hand_and_empty_reaches_nothing() {
        let arm = PlanarArm::new(PlanarArmSettings {
            noise: 0.0,
            ..PlanarArmSettings::default()
        })
        .unwrap();
        let policy =
            ComplexPolicy::from_primitives([Primitive(vec![0.7; 7]), Primitive(vec![0.0; 7])])
                .unwrap();
        let point = arm.execute(&policy).point(0).unwrap().to_vec();
        assert!((point[0] - 1.0).abs() < 1e-12 && point[1].abs() < 1e-12);
        let empty = arm.execute(&ComplexPolicy::default());
        assert_eq!(empty.points, vec![None]);
        assert_eq!(empty.cancelled, None);
    }

    #[test]
    fn wrong_size_primitive_is_cancelled() {
        let arm = arm();
        // A policy's primitives share one size (a ragged one cannot be built), so the
        // first primitive is the one reported.
        let policy = ComplexPolicy::from_fn(2, 6, || 0.0);
        let outcome = arm.execute(&policy);
        assert_eq!(outcome.points, vec![None]);
        assert_eq!(
            outcome.cancelled,
            Some(Cancellation::MalformedPrimitive {
                primitive: 0,
                expected: 7,
                found: 6
            })
        );
        let outcome = arm.execute(&single(vec![0.0; 8]));
        assert_eq!(
            outcome.cancelled,
            Some(Cancellation::MalformedPrimitive {
                primitive: 0,
                expected: 7,
                found: 8
            })
        );
    }

    fn bits(outcome: &Outcome) -> [u64; 2] {
        let point = outcome.point(0).expect("the hand is reached");
        [point[0].to_bits(), point[1].to_bits()]
    }

    #[test]
    fn the_same_key_gives_the_same_noise_bit_for_bit() {
        let arm = arm();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for key in 0..50 {
            let policy = random_policy(&mut rng, 7);
            let first = arm.execute_keyed(&policy, key);
            assert_eq!(bits(&first), bits(&arm.execute_keyed(&policy.clone(), key)));
        }
        // A rebuilt world with the same seed agrees; another seed does not.
        let policy = single(vec![0.1; 7]);
        let first = arm.execute_keyed(&policy, 5);
        let rebuilt = PlanarArm::new(PlanarArmSettings::default()).unwrap();
        assert_eq!(bits(&rebuilt.execute_keyed(&policy, 5)), bits(&first));
        let other = PlanarArm::new(PlanarArmSettings {
            noise_seed: 9,
            ..PlanarArmSettings::default()
        })
        .unwrap();
        assert_ne!(other.execute_keyed(&policy, 5), first);
        // Without a key, key 0.
        assert_eq!(
            bits(&arm.execute(&policy)),
            bits(&arm.execute_keyed(&policy, 0))
        );
    }

    #[test]
    fn one_policy_gets_fresh_noise_at_every_episode_and_the_same_for_the_same_episode() {
        let arm = arm();
        let policy = single(vec![0.2, -0.1, 0.3, 0.0, 0.1, -0.2, 0.05]);
        let at = |seed: u64, episode: usize| {
            arm.execute_keyed(&policy, episode_noise_key(seed, episode))
        };
        // Same seed and episode: bit for bit, also from a rebuilt world.
        let rebuilt = PlanarArm::new(PlanarArmSettings::default()).unwrap();
        let key = episode_noise_key(3, 41);
        assert_eq!(bits(&at(3, 41)), bits(&at(3, 41)));
        assert_eq!(bits(&at(3, 41)), bits(&rebuilt.execute_keyed(&policy, key)));
        // Another episode or another seed: another draw, in both coordinates.
        let [x, y] = bits(&at(3, 41));
        for [ox, oy] in [bits(&at(3, 42)), bits(&at(4, 41))] {
            assert!(x != ox && y != oy, "{x} {y} vs {ox} {oy}");
        }
    }

    #[test]
    fn the_noise_depends_on_the_key_alone() {
        let arm = arm();
        // Two policies with the same last posture: same noise-free hand, and under one key
        // the same outcome (the earlier primitive does not change the draw).
        let a = single(vec![0.2; 7]);
        let b = ComplexPolicy::from_primitives([Primitive(vec![0.5; 7]), Primitive(vec![0.2; 7])])
            .unwrap();
        assert_eq!(arm.noise_free_hand(&a), arm.noise_free_hand(&b));
        assert_eq!(
            bits(&arm.execute_keyed(&a, 8)),
            bits(&arm.execute_keyed(&b, 8))
        );
        assert_ne!(arm.execute_keyed(&a, 8), arm.execute_keyed(&a, 9));
        // Two postures inside the bounds (mirror images) under one key: the same offset from
        // the noise-free hand.
        let c = single(vec![-0.2; 7]);
        let offset = |policy: &ComplexPolicy| {
            let clean = arm.noise_free_hand(policy).unwrap();
            let point = arm.execute_keyed(policy, 8).point(0).unwrap().to_vec();
            [point[0] - clean[0], point[1] - clean[1]]
        };
        let (offset_a, offset_c) = (offset(&a), offset(&c));
        assert!(offset_a[0] != 0.0 && offset_a[1] != 0.0, "{offset_a:?}");
        for k in 0..2 {
            assert!(
                (offset_a[k] - offset_c[k]).abs() < 1e-12,
                "{offset_a:?} {offset_c:?}"
            );
        }
    }

    #[test]
    fn one_policy_repeated_under_fresh_keys_spreads_with_the_set_deviation() {
        let arm = arm();
        let policy = single(vec![0.2, -0.1, 0.3, 0.0, 0.1, -0.2, 0.05]);
        let clean = arm.noise_free_hand(&policy).unwrap();
        let deltas: Vec<Real> = (0..2_000)
            .flat_map(|episode| {
                let key = episode_noise_key(0, episode);
                let point = arm.execute_keyed(&policy, key).point(0).unwrap().to_vec();
                [point[0] - clean[0], point[1] - clean[1]]
            })
            .collect();
        let (mean, std) = mean_and_deviation(&deltas);
        assert!(mean.abs() < 0.002, "mean {mean}");
        assert!((0.018..=0.022).contains(&std), "std {std}");
    }

    fn mean_and_deviation(values: &[Real]) -> (Real, Real) {
        let n = values.len() as Real;
        let mean = values.iter().sum::<Real>() / n;
        let variance = values.iter().map(|d| (d - mean).powi(2)).sum::<Real>() / (n - 1.0);
        (mean, variance.sqrt())
    }

    #[test]
    fn noise_has_the_set_deviation_and_outcomes_stay_in_bounds() {
        let arm = arm();
        let space = arm.spaces()[0].clone();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut deltas = Vec::new();
        for key in 0..2_000 {
            let policy = random_policy(&mut rng, 7);
            let outcome = arm.execute_keyed(&policy, key);
            assert_eq!(outcome.cancelled, None);
            let point = outcome.point(0).unwrap();
            assert!(space.contains(point), "{point:?}");
            let clean = arm.noise_free_hand(&policy).unwrap();
            // Keep points whose noise-free hand lies 5 deviations inside the bounds, where
            // clipping practically never happens.
            let margin = 5.0 * DEFAULT_NOISE;
            let inside = (0..2)
                .all(|k| clean[k] > HAND_LOWER[k] + margin && clean[k] < HAND_UPPER[k] - margin);
            if inside {
                deltas.push(point[0] - clean[0]);
                deltas.push(point[1] - clean[1]);
            }
        }
        assert!(
            deltas.len() > 2_000,
            "only {} coordinates kept",
            deltas.len()
        );
        let (mean, std) = mean_and_deviation(&deltas);
        assert!(mean.abs() < 0.002, "mean {mean}");
        assert!((0.018..=0.022).contains(&std), "std {std}");
    }

    #[test]
    fn clipping_keeps_extreme_hands_in_bounds() {
        // Huge noise clips nearly every point onto a bound.
        let arm = PlanarArm::new(PlanarArmSettings {
            noise: 10.0,
            ..PlanarArmSettings::default()
        })
        .unwrap();
        let space = arm.spaces()[0].clone();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for key in 0..200 {
            let point = arm
                .execute_keyed(&random_policy(&mut rng, 7), key)
                .point(0)
                .unwrap()
                .to_vec();
            assert!(space.contains(&point), "{point:?}");
        }
    }
}
