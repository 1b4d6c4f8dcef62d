//! Tests of `planar_arm.rs`.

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
        ComplexPolicy::from_primitives([Primitive(vec![0.7; 7]), Primitive(vec![0.0; 7])]).unwrap();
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
    let at =
        |seed: u64, episode: usize| arm.execute_keyed(&policy, episode_noise_key(seed, episode));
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
    let b =
        ComplexPolicy::from_primitives([Primitive(vec![0.5; 7]), Primitive(vec![0.2; 7])]).unwrap();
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
        let inside =
            (0..2).all(|k| clean[k] > HAND_LOWER[k] + margin && clean[k] < HAND_UPPER[k] - margin);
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
