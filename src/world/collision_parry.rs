//! Our shapes as parry's (the other half of `collision.rs`, the only user of parry): a
//! shape in its frame and its pose, the intersection test, and the convex hull of a mesh.

use std::cmp::Ordering;

use parry3d_f64::math::{Pose, Rot3, Vector};
use parry3d_f64::query::intersection_test;
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Shape};

use crate::math::{Isometry3, Point3, Real, Vector3};
use crate::world::arm::ShapeGeometry;
use crate::world::shape_bounds::exact_bounds as bounds;

/// The parry shape of a geometry and its pose in the frame it is attached to; a capsule
/// is placed along its own y axis (parry's convention), so it too moves by a pose only.
pub(super) fn local_shape(geometry: &ShapeGeometry) -> (Isometry3, Box<dyn Shape>) {
    match geometry {
        ShapeGeometry::Capsule { a, b, radius } => {
            let axis = b - a;
            let half = axis.norm() / 2.0;
            let rotation = nalgebra::UnitQuaternion::rotation_between(&Vector3::y(), &axis)
                .unwrap_or_else(|| {
                    // Antiparallel (or degenerate): a half turn about x.
                    nalgebra::UnitQuaternion::from_axis_angle(
                        &Vector3::x_axis(),
                        std::f64::consts::PI,
                    )
                });
            let centre = nalgebra::center(a, b);
            (
                Isometry3::from_parts(centre.coords.into(), rotation),
                Box::new(Capsule::new_y(half, *radius)),
            )
        }
        ShapeGeometry::Cuboid { pose, half_extents } => {
            (*pose, Box::new(Cuboid::new(to_vector(half_extents))))
        }
        ShapeGeometry::Ball { centre, radius } => (
            Isometry3::from_parts(centre.coords.into(), nalgebra::UnitQuaternion::identity()),
            Box::new(Ball::new(*radius)),
        ),
        ShapeGeometry::Hull { points } => {
            // Placed at the centre of its box in the frame, so that its bounding box and
            // ball (`shape_bounds`) are centred on it.
            let (lower, upper) = bounds(geometry, &Isometry3::identity());
            let centre = (lower + upper) / 2.0;
            let local: Vec<Vector> = points
                .iter()
                .map(|p| to_vector(&(p.coords - centre)))
                .collect();
            (
                Isometry3::translation(centre.x, centre.y, centre.z),
                hull_shape(&local),
            )
        }
    }
}

pub(super) fn intersects(pose_a: &Pose, a: &dyn Shape, pose_b: &Pose, b: &dyn Shape) -> bool {
    intersection_test(pose_a, a, pose_b, b)
        .map(|result| result.intersecting)
        // Every pair used here (capsule, box, ball) is supported; an unsupported pair
        // would be a bug, and counting it as a hit keeps the arm safe.
        .unwrap_or(true)
}

/// The parry shape and pose of a shape attached to `frame`.
pub(super) fn parry_shape(geometry: &ShapeGeometry, frame: &Isometry3) -> (Pose, Box<dyn Shape>) {
    match geometry {
        ShapeGeometry::Capsule { a, b, radius } => {
            let a = frame * a;
            let b = frame * b;
            (
                Pose::IDENTITY,
                Box::new(Capsule::new(
                    to_vector(&a.coords),
                    to_vector(&b.coords),
                    *radius,
                )),
            )
        }
        ShapeGeometry::Cuboid { pose, half_extents } => {
            let world = frame * pose;
            (
                to_pose(&world),
                Box::new(Cuboid::new(to_vector(half_extents))),
            )
        }
        ShapeGeometry::Ball { centre, radius } => {
            let c: Point3 = frame * centre;
            (
                Pose::from_translation(to_vector(&c.coords)),
                Box::new(Ball::new(*radius)),
            )
        }
        ShapeGeometry::Hull { points } => {
            let placed: Vec<Vector> = points
                .iter()
                .map(|p| to_vector(&(frame * p).coords))
                .collect();
            (Pose::IDENTITY, hull_shape(&placed))
        }
    }
}

/// The parry shape of a hull's vertices. [`convex_hull`] made them, so the hull exists;
/// were it ever refused, a ball around the vertices stands in, which only adds contacts.
pub(super) fn hull_shape(points: &[Vector]) -> Box<dyn Shape> {
    match ConvexPolyhedron::from_convex_hull(points) {
        Some(hull) => Box::new(hull),
        None => Box::new(Ball::new(
            points.iter().map(|p| p.length()).fold(0.0, Real::max),
        )),
    }
}

/// Smallest volume (cubic metres, a 1 mm cube) of a usable hull.
const MIN_HULL_VOLUME: Real = 1e-9;

/// Most vertices a mesh's hull keeps: a larger hull is replaced by the hull of its support
/// points along this many fixed directions, which keeps a step cheap (parry's GJK visits
/// every vertex of a polyhedron for each support point).
pub const MAX_HULL_VERTICES: usize = 48;

/// Most mesh vertices handed to the full hull. Above it the full hull is skipped and the
/// support points are taken from the vertices themselves (one pass per direction), since
/// parry's hull grows faster than linearly in the vertices that lie on it: a 15 MB STL of
/// points on a sphere took 61 s, a 50 MB one was killed after 900 s at 3.3 GB (issue 21).
/// The farthest vertex along a direction is the same whether it is sought among all the
/// vertices or among the full hull's, so the hull kept is the same whenever the full
/// hull would have had more than [`MAX_HULL_VERTICES`] vertices; a mesh of more vertices
/// than this whose hull has fewer (a finely tessellated box) keeps the hull of its
/// support points, which may lack a corner extreme along none of the directions. The
/// shipped meshes have at most a few dozen vertices.
pub const MAX_FULL_HULL_INPUT: usize = 10_000;

/// The convex hull of `points` (a collision mesh's vertices in its frame), at most
/// [`MAX_HULL_VERTICES`] vertices; `None` when the points span no volume (a flat or
/// degenerate mesh). Linear in the points above [`MAX_FULL_HULL_INPUT`].
///
/// A simplified hull is the hull of the farthest vertices along [`MAX_HULL_VERTICES`]
/// directions spread evenly over the sphere (a Fibonacci lattice): it lies inside the
/// full hull and touches it in those directions; the gap is largest at a hull's small
/// features and is reported by `sgim check` as the hull sizes it prints.
pub fn convex_hull(points: &[Point3]) -> Option<Vec<Point3>> {
    let vectors: Vec<Vector> = points.iter().map(|p| to_vector(&p.coords)).collect();
    let (hull, faces) = if vectors.len() > MAX_FULL_HULL_INPUT {
        parry3d_f64::transformation::try_convex_hull(&support_points(&vectors)).ok()?
    } else {
        let full = parry3d_f64::transformation::try_convex_hull(&vectors).ok()?;
        if full.0.len() > MAX_HULL_VERTICES {
            parry3d_f64::transformation::try_convex_hull(&support_points(&full.0)).ok()?
        } else {
            full
        }
    };
    // A flat set of points has a hull of no volume: nothing to collide with. The volume
    // of a closed triangulated hull is the sum of its faces' signed tetrahedra.
    let volume: Real = faces
        .iter()
        .map(|&[a, b, c]| {
            let (a, b, c) = (hull[a as usize], hull[b as usize], hull[c as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    if hull.len() < 4 || volume.abs() < MIN_HULL_VOLUME {
        return None;
    }
    Some(hull.iter().map(|v| Point3::new(v.x, v.y, v.z)).collect())
}

/// The farthest of `points` along each of [`MAX_HULL_VERTICES`] directions spread evenly
/// over the sphere (a Fibonacci lattice), sorted and without repeats. One pass over the
/// points (a mesh's may be millions); of points equally far, the last is kept, as
/// `Iterator::max_by` keeps it.
pub(super) fn support_points(points: &[Vector]) -> Vec<Vector> {
    let golden = std::f64::consts::PI * (3.0 - (5.0 as Real).sqrt());
    let directions: Vec<Vector> = (0..MAX_HULL_VERTICES)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as Real + 0.5) / MAX_HULL_VERTICES as Real;
            let ring = (1.0 - z * z).sqrt();
            let angle = golden * i as Real;
            Vector::new(ring * angle.cos(), ring * angle.sin(), z)
        })
        .collect();
    let mut farthest: Vec<Option<(Real, Vector)>> = vec![None; directions.len()];
    for &point in points {
        for (best, direction) in farthest.iter_mut().zip(&directions) {
            let along = point.dot(*direction);
            if best.is_none_or(|(most, _)| along.total_cmp(&most).is_ge()) {
                *best = Some((along, point));
            }
        }
    }
    let mut support: Vec<Vector> = farthest.into_iter().flatten().map(|(_, p)| p).collect();
    support.sort_by(|a, b| {
        a.to_array()
            .partial_cmp(&b.to_array())
            .unwrap_or(Ordering::Equal)
    });
    support.dedup();
    support
}

pub(super) fn to_vector(v: &Vector3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

pub(super) fn to_pose(iso: &Isometry3) -> Pose {
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        to_vector(&iso.translation.vector),
        Rot3::from_xyzw(q.i, q.j, q.k, q.w),
    )
}
