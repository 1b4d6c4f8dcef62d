//! The collision model on the embedded YuMi: the start posture, the surface, the torso,
//! the left arm, self-collision and the pair rules.

use std::cmp::Ordering;

use parry3d_f64::math::Vector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::obstacles::{mirror, placed_static};
use super::parry_shapes::{support_points, to_vector};
use super::*;
use crate::math::Point3;
use crate::world::kinematics::pose_at;
use crate::world::test_arm::{start_posture as start, yumi};

const SURFACE: Real = -0.10;

fn settings(left_arm: bool) -> CollisionSettings {
    CollisionSettings {
        surface_z: SURFACE,
        left_arm,
    }
}

fn model(boxes: &[BoxObstacle]) -> CollisionModel {
    CollisionModel::new(&yumi(), &start(), &settings(true), boxes).expect("the start is clear")
}

/// The first contact at `posture` (radians), by the full model.
fn contact_at(posture: &[Real]) -> Option<Contact> {
    model(&[]).first_contact(&pose_at(&yumi(), posture))
}

#[test]
fn the_start_posture_is_clear_of_everything() {
    assert_eq!(contact_at(&start()), None);
}

#[test]
fn every_kind_of_pair_is_tested() {
    let model = model(&[]);
    // 4 torso boxes and the 10 mirrored shapes of the left arm.
    assert_eq!(model.obstacle_count(), 14);
    assert!(model.self_pairs() > 0, "self-collision pairs are tested");
    assert!(model.obstacle_pairs() > 0);
}

/// A posture drawn uniformly within the joint limits.
fn random_posture(arm: &ArmModel, rng: &mut ChaCha8Rng) -> Vec<Real> {
    arm.joints
        .iter()
        .map(|j| rng.random_range(j.lower..j.upper))
        .collect()
}

/// The first of `samples` uniform postures (seeded) whose contact satisfies `wanted`.
fn sampled_contact(seed: u64, wanted: impl Fn(&Contact) -> bool) -> Option<(Vec<Real>, Contact)> {
    let arm = yumi();
    let model = model(&[]);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..20_000).find_map(|_| {
        let posture = random_posture(&arm, &mut rng);
        let contact = model.first_contact(&pose_at(&arm, &posture))?;
        wanted(&contact).then_some((posture, contact))
    })
}

#[test]
fn an_arm_swung_through_the_plane_collides_with_the_surface() {
    let (posture, _) =
        sampled_contact(3, |c| c.with == "work surface").expect("some posture reaches down");
    let pose = pose_at(&yumi(), &posture);
    assert!(
        pose.frames
            .iter()
            .any(|f| f.translation.vector.z < SURFACE + 0.05)
    );
}

#[test]
fn the_surface_is_at_its_height_not_at_the_base() {
    // The all-zero posture stretches the arm forward at shoulder height (the flange at
    // z = 0.418): clear of a surface at -0.10 and at 0, not of one at 0.45.
    let arm = yumi();
    let pose = pose_at(&arm, &[0.0; 7]);
    for (surface, hit) in [(SURFACE, false), (0.0, false), (0.45, true)] {
        let settings = CollisionSettings {
            surface_z: surface,
            left_arm: false,
        };
        let model = CollisionModel::new(&arm, &[0.0; 7], &settings, &[]).unwrap();
        let found = model.first_contact(&pose);
        assert_eq!(
            found.as_ref().is_some_and(|c| c.with == "work surface"),
            hit,
            "surface at {surface}: {found:?}"
        );
    }
}

#[test]
fn a_box_around_the_tip_is_not_hit_and_one_on_the_hand_is() {
    let arm = yumi();
    let pose = pose_at(&arm, &start());
    let around_tip = BoxObstacle {
        centre: pose.tip.coords,
        half_extents: Vector3::new(0.01, 0.01, 0.01),
    };
    // The tip itself is no collision shape; the hand box ends 4.2 cm above the tip.
    assert_eq!(model(&[around_tip]).first_contact(&pose), None);
    let on_hand = BoxObstacle {
        centre: pose.flange().translation.vector,
        half_extents: Vector3::new(0.01, 0.01, 0.01),
    };
    let result = CollisionModel::new(&arm, &start(), &settings(true), &[on_hand]);
    // A scenario box the start posture already hits is an error, never a dropped pair.
    assert!(matches!(result, Err(StartContact(c)) if c.with == "obstacle 1"));
}

#[test]
fn the_arm_folded_onto_itself_is_a_self_collision() {
    let links: Vec<String> = yumi().link_shapes.iter().map(|s| s.link.clone()).collect();
    let (_, contact) = sampled_contact(5, |c| links.contains(&c.with)).expect("a self-collision");
    assert_ne!(contact.link, contact.with);
}

#[test]
fn some_posture_reaches_into_the_left_arm_and_it_can_be_switched_off() {
    let arm = yumi();
    let with = model(&[]);
    let without = CollisionModel::new(&arm, &start(), &settings(false), &[]).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut hits = 0;
    for _ in 0..20_000 {
        let posture = random_posture(&arm, &mut rng);
        let pose = pose_at(&arm, &posture);
        if with
            .first_contact(&pose)
            .is_some_and(|c| c.with == "left arm")
        {
            hits += 1;
            assert!(
                without
                    .first_contact(&pose)
                    .is_none_or(|c| c.with != "left arm")
            );
        }
    }
    assert!(hits > 0, "no sampled posture touched the left arm");
}

#[test]
fn the_far_half_of_link_two_is_tested_against_the_torso() {
    // The link-2 shape away from the shoulder is not exempt: some sampled posture puts it
    // into the torso.
    let found = sampled_contact(11, |c| c.link == "yumi_link_2_r" && c.with == "torso");
    assert!(found.is_some());
}

#[test]
fn the_mirror_of_a_box_is_a_proper_rotation_through_the_xz_plane() {
    let frame = Isometry3::from_parts(
        nalgebra::Translation3::new(0.1, -0.2, 0.3),
        nalgebra::UnitQuaternion::from_euler_angles(0.3, -0.4, 1.1),
    );
    let shape = ShapeGeometry::Cuboid {
        pose: Isometry3::translation(0.01, 0.02, 0.03),
        half_extents: Vector3::new(0.05, 0.02, 0.01),
    };
    let ShapeGeometry::Cuboid { pose, .. } = mirror(&shape, &frame) else {
        panic!("a box stays a box");
    };
    // Every corner maps to the mirror of the original corner.
    for corner in [
        Point3::new(0.05, 0.02, 0.01),
        Point3::new(-0.05, 0.02, -0.01),
        Point3::new(0.05, -0.02, 0.01),
    ] {
        let original = frame * Isometry3::translation(0.01, 0.02, 0.03) * corner;
        let flipped = Point3::new(corner.x, -corner.y, corner.z);
        let mirrored = pose * flipped;
        let expected = Point3::new(original.x, -original.y, original.z);
        assert!(
            (mirrored - expected).norm() < 1e-12,
            "{mirrored} vs {expected}"
        );
    }
}

/// The first contact by the tests before the bounding balls and boxes: exact bounds, then
/// parry, over the same pairs in the same order.
fn contact_without_pre_tests(model: &CollisionModel, pose: &ArmPose) -> Option<Contact> {
    let exact: Vec<_> = model
        .shapes
        .iter()
        .map(|s| bounds(&s.geometry, &pose.frames[s.frame]))
        .collect();
    for (shape, (lower, upper)) in model.shapes.iter().zip(&exact) {
        let frame = &pose.frames[shape.frame];
        if lower.z < model.surface_z {
            return Some(Contact {
                link: shape.link.clone(),
                with: "work surface".to_string(),
            });
        }
        for &o in &shape.obstacles {
            let obstacle = &model.obstacles[o];
            if boxes_overlap(lower, upper, &obstacle.lower, &obstacle.upper)
                && hits_obstacle(shape, frame, obstacle)
            {
                return Some(Contact {
                    link: shape.link.clone(),
                    with: obstacle.name.clone(),
                });
            }
        }
    }
    for (a, shape) in model.shapes.iter().enumerate() {
        for &b in &shape.others {
            let other = &model.shapes[b];
            if boxes_overlap(&exact[a].0, &exact[a].1, &exact[b].0, &exact[b].1)
                && hits_each_other(
                    shape,
                    &pose.frames[shape.frame],
                    other,
                    &pose.frames[other.frame],
                )
            {
                return Some(Contact {
                    link: shape.link.clone(),
                    with: other.link.clone(),
                });
            }
        }
    }
    None
}

#[test]
fn the_bounding_pre_tests_change_no_contact() {
    let arm = yumi();
    let model = model(&[BoxObstacle {
        centre: Vector3::new(0.35, -0.3, 0.05),
        half_extents: Vector3::new(0.05, 0.05, 0.1),
    }]);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut scratch = CollisionScratch::default();
    let mut contacts = 0;
    for _ in 0..20_000 {
        let posture = random_posture(&arm, &mut rng);
        let pose = pose_at(&arm, &posture);
        let expected = contact_without_pre_tests(&model, &pose);
        contacts += usize::from(expected.is_some());
        assert_eq!(
            model.first_contact_in(&pose, &mut scratch),
            expected,
            "{posture:?}"
        );
    }
    assert!(contacts > 1_000, "the sample reaches contacts ({contacts})");
}

/// A capsule or a box of random size, at a random pose within 0.08 m of the origin.
fn random_shape(rng: &mut ChaCha8Rng) -> (ShapeGeometry, Isometry3) {
    let mut around = |reach: Real| Vector3::from_fn(|_, _| rng.random_range(-reach..reach));
    let kind = around(1.0).x;
    let geometry = if kind > 0.5 {
        let cloud: Vec<Point3> = (0..12).map(|_| Point3::from(around(0.06))).collect();
        ShapeGeometry::Hull {
            points: convex_hull(&cloud).expect("twelve random points span a volume"),
        }
    } else if kind > 0.0 {
        let a = Point3::from(around(0.05));
        ShapeGeometry::Capsule {
            a,
            b: a + around(0.06),
            radius: 0.01 + around(0.04).x.abs(),
        }
    } else {
        ShapeGeometry::Cuboid {
            pose: Isometry3::new(around(0.03), around(3.0)),
            half_extents: around(0.06).abs() + Vector3::repeat(0.005),
        }
    };
    (geometry, Isometry3::new(around(0.08), around(3.0)))
}

#[test]
fn the_shape_tests_past_the_boxes_never_part_shapes_in_contact() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut apart, mut touching, mut capsule_box_apart) = (0, 0, 0);
    for _ in 0..200_000 {
        let (geometry_a, frame_a) = random_shape(&mut rng);
        let (geometry_b, frame_b) = random_shape(&mut rng);
        let (pose_a, shape_a) = parry_shape(&geometry_a, &frame_a);
        let (pose_b, shape_b) = parry_shape(&geometry_b, &frame_b);
        let in_contact = intersects(&pose_a, shape_a.as_ref(), &pose_b, shape_b.as_ref());
        let placed_a = placed_static(&geometry_a, &frame_a);
        let placed_b = placed_static(&geometry_b, &frame_b);
        let parted = placed_a.apart(&placed_b);
        assert_eq!(
            parted,
            placed_b.apart(&placed_a),
            "{geometry_a:?} {geometry_b:?}"
        );
        assert!(
            !(parted && in_contact),
            "parted in contact: {geometry_a:?} at {frame_a:?}, {geometry_b:?} at {frame_b:?}"
        );
        if let (ShapeGeometry::Cuboid { .. }, ShapeGeometry::Cuboid { .. }) =
            (&geometry_a, &geometry_b)
        {
            // Fifteen axes make the separating-axis test exact for two boxes.
            assert_eq!(parted, !in_contact, "{geometry_a:?} {geometry_b:?}");
        }
        touching += usize::from(in_contact);
        apart += usize::from(parted);
        let mixed = matches!(
            (&geometry_a, &geometry_b),
            (ShapeGeometry::Capsule { .. }, ShapeGeometry::Cuboid { .. })
                | (ShapeGeometry::Cuboid { .. }, ShapeGeometry::Capsule { .. })
        );
        capsule_box_apart += usize::from(mixed && parted);
    }
    // Not vacuous: many pairs in contact, many parted, capsules and boxes among them.
    assert!(touching > 50_000 && apart > 50_000, "{touching} {apart}");
    assert!(capsule_box_apart > 10_000, "{capsule_box_apart}");
}

#[test]
fn a_capsule_five_millimetres_from_an_edge_is_parted() {
    // A capsule along z beside a box's vertical edge, 5 mm away on the diagonal: the box
    // around the capsule overlaps the cuboid, so only the segment's distance parts them.
    let cuboid = ShapeGeometry::Cuboid {
        pose: Isometry3::identity(),
        half_extents: Vector3::new(0.1, 0.1, 0.1),
    };
    let radius = 0.055;
    let offset = (radius + 0.005) / (2.0 as Real).sqrt();
    let capsule = |gap: Real| ShapeGeometry::Capsule {
        a: Point3::new(0.1 + offset + gap, 0.1 + offset + gap, -0.015),
        b: Point3::new(0.1 + offset + gap, 0.1 + offset + gap, 0.015),
        radius,
    };
    let placed_cuboid = placed_static(&cuboid, &Isometry3::identity());
    let at_origin = Isometry3::identity();
    assert!(placed_static(&capsule(0.0), &at_origin).apart(&placed_cuboid));
    // Moved 8 mm closer along each axis, it touches the edge and is not parted.
    assert!(!placed_static(&capsule(-0.008), &at_origin).apart(&placed_cuboid));
    let (pose, shape) = parry_shape(&capsule(-0.008), &at_origin);
    let (pose_cuboid, shape_cuboid) = parry_shape(&cuboid, &at_origin);
    assert!(intersects(
        &pose,
        shape.as_ref(),
        &pose_cuboid,
        shape_cuboid.as_ref()
    ));
}

#[test]
fn a_large_hull_is_simplified_to_its_support_points_and_a_flat_one_refused() {
    // 2,000 points on a sphere of radius 0.1: the full hull keeps most of them.
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let sphere: Vec<Point3> = (0..2000)
        .map(|_| {
            let v = Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0));
            Point3::from(v.normalize() * 0.1)
        })
        .collect();
    let hull = convex_hull(&sphere).expect("a sphere has a hull");
    assert!(
        hull.len() <= MAX_HULL_VERTICES && hull.len() >= 40,
        "{}",
        hull.len()
    );
    // Every kept vertex is one of the mesh's, so the simplified hull lies inside the full one.
    assert!(hull.iter().all(|p| sphere.contains(p)));
    let small = convex_hull(&sphere[..20]).expect("20 points span a volume");
    assert!(small.len() <= 20);
    let flat: Vec<Point3> = sphere.iter().map(|p| Point3::new(p.x, p.y, 0.0)).collect();
    assert_eq!(convex_hull(&flat), None);
    assert_eq!(convex_hull(&sphere[..3]), None);
}

#[test]
fn a_mesh_beyond_the_full_hull_cap_keeps_the_hull_the_full_one_would_reduce_to() {
    // Points on a sphere: every one lies on the hull, the case whose full hull grew
    // without bound (issue 21).
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let sphere: Vec<Point3> = (0..MAX_FULL_HULL_INPUT + 2_000)
        .map(|_| {
            let v = Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0));
            Point3::from(v.normalize() * 0.1)
        })
        .collect();
    let capped = convex_hull(&sphere).expect("a sphere has a hull");
    // What the full hull would have been reduced to: the hull of its support points.
    let vectors: Vec<Vector> = sphere.iter().map(|p| to_vector(&p.coords)).collect();
    let full = parry3d_f64::transformation::try_convex_hull(&vectors).unwrap();
    assert!(full.0.len() > MAX_HULL_VERTICES);
    let (reduced, _) =
        parry3d_f64::transformation::try_convex_hull(&support_points(&full.0)).unwrap();
    let as_points: Vec<Point3> = reduced.iter().map(|v| Point3::new(v.x, v.y, v.z)).collect();
    assert_eq!(capped, as_points);
    assert!(capped.len() <= MAX_HULL_VERTICES);
    // The one-pass support points are those of a search per direction (`max_by`), on the
    // hull's vertices and on them doubled (every maximum then reached twice).
    let golden = std::f64::consts::PI * (3.0 - (5.0 as Real).sqrt());
    let doubled: Vec<Vector> = full.0.iter().chain(&full.0).copied().collect();
    let mut searched: Vec<Vector> = (0..MAX_HULL_VERTICES)
        .filter_map(|i| {
            let z = 1.0 - 2.0 * (i as Real + 0.5) / MAX_HULL_VERTICES as Real;
            let ring = (1.0 - z * z).sqrt();
            let angle = golden * i as Real;
            let direction = Vector::new(ring * angle.cos(), ring * angle.sin(), z);
            doubled
                .iter()
                .copied()
                .max_by(|a, b| a.dot(direction).total_cmp(&b.dot(direction)))
        })
        .collect();
    searched.sort_by(|a, b| {
        a.to_array()
            .partial_cmp(&b.to_array())
            .unwrap_or(Ordering::Equal)
    });
    searched.dedup();
    assert_eq!(support_points(&doubled), searched);
    assert_eq!(support_points(&full.0), searched);
}
