//! `sgim check --place-table`: the table placement, in front of the arm on its work
//! surface, where the arm touches the most points of the table's grid.
//!
//! The candidates come from the arm, not from YuMi numbers: its reach is bounded from the
//! kinematic chain (the distance from the first joint to the tip cannot exceed the sum of
//! the distances between successive joint frames and the tool offset, whatever the angles),
//! which gives the radius of the disk it can reach on the surface around its shoulder. The
//! table's centre is tried on a lattice over the part of that disk in front of the base
//! (x >= half the table's depth, so the table never reaches behind the base), with a step
//! of an eighth of the disk's radius rounded to a centimetre.
//!
//! A full 40 x 40 sweep takes about a second on the YuMi, so the lattice is first ranked
//! with a coarse 10 x 10 sweep; the best [`FINE_CANDIDATES`] and the current placement are
//! then swept on the full grid, and the best of them is refined twice among its eight
//! neighbours at half and a quarter of the step. Every figure reported is a full sweep,
//! the same `sgim check` makes, and the search is deterministic.

use crate::math::Real;
use crate::world::YumiWorld;
use crate::world::arm::ArmModel;
use crate::world::reachability::{Placement, rank_placements};

/// Grid points per side of the coarse ranking sweep.
pub const COARSE_GRID: usize = 10;
/// Lattice candidates, best by the coarse sweep, that are swept on the full grid.
pub const FINE_CANDIDATES: usize = 3;
/// Lattice steps per radius of the reachable disk.
const STEPS_PER_RADIUS: Real = 8.0;

/// How far the arm reaches, from its kinematic chain.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmReach {
    /// The first joint's position in the base frame (it does not move with the angles).
    pub shoulder: [Real; 3],
    /// The largest distance from the shoulder to the tip: the sum of the distances between
    /// successive joint frames and the tool offset.
    pub length: Real,
    /// Radius of the disk of the work surface within `length` of the shoulder (0 when the
    /// surface is out of reach).
    pub on_surface: Real,
}

impl ArmReach {
    /// The reach of `arm` over a surface at height `surface_z`.
    pub fn of(arm: &ArmModel, surface_z: Real) -> Self {
        let shoulder = arm
            .joints
            .first()
            .map_or([0.0; 3], |j| j.origin.translation.vector.into());
        let length = arm
            .joints
            .iter()
            .skip(1)
            .map(|j| j.origin.translation.vector.norm())
            .sum::<Real>()
            + arm.tip_in_last_frame.coords.norm();
        let height = shoulder[2] - surface_z;
        let on_surface = (length * length - height * height).max(0.0).sqrt();
        Self {
            shoulder,
            length,
            on_surface,
        }
    }
}

/// The outcome of a placement search.
#[derive(Clone, Debug, PartialEq)]
pub struct PlacementSearch {
    /// The arm's reach the lattice came from.
    pub reach: ArmReach,
    /// The lattice step, metres.
    pub step: Real,
    /// Lattice placements ranked by the coarse sweep.
    pub lattice: usize,
    /// Placements swept on the full grid.
    pub full_sweeps: usize,
    /// The scenario's own placement.
    pub current: Placement,
    /// The best placement found (the current one unless another reaches more points).
    pub best: Placement,
}

/// Searches the placements of the world's table (module docs); `grid` is the full sweep's.
pub fn search_table_placement(world: &YumiWorld, grid: usize) -> PlacementSearch {
    let reach = ArmReach::of(world.arm(), world.surface_z());
    let step = lattice_step(reach.on_surface);
    let centres = lattice(world, &reach, step);
    let coarse = rank_placements(world, &centres, COARSE_GRID);
    let current_centre = world.table().centre;
    let mut fine: Vec<[Real; 2]> = vec![current_centre];
    fine.extend(coarse.iter().take(FINE_CANDIDATES).map(|p| p.centre));
    let mut full_sweeps = fine.len();
    let ranked = rank_placements(world, &fine, grid);
    let current = ranked
        .iter()
        .find(|p| p.centre == current_centre)
        .cloned()
        .unwrap_or_else(|| ranked[0].clone());
    let mut best = ranked[0].clone();
    if !centres.is_empty() {
        for delta in [step / 2.0, step / 4.0] {
            let around: Vec<[Real; 2]> = neighbours(best.centre, delta)
                .into_iter()
                .filter(|c| keeps_objects(world, *c))
                .collect();
            full_sweeps += around.len();
            let mut candidates = rank_placements(world, &around, grid);
            candidates.retain(|p| p.reachability.reached > best.reachability.reached);
            if let Some(better) = candidates.into_iter().next() {
                best = better;
            }
        }
    }
    PlacementSearch {
        reach,
        step,
        lattice: centres.len(),
        full_sweeps,
        current,
        best,
    }
}

/// An eighth of the disk's radius, rounded to a centimetre (at least one).
fn lattice_step(radius: Real) -> Real {
    ((radius / STEPS_PER_RADIUS * 100.0).round() / 100.0).max(0.01)
}

/// Centres on multiples of `step` whose table lies in front of the base and whose centre
/// lies within the reachable disk, the object starts valid on each.
fn lattice(world: &YumiWorld, reach: &ArmReach, step: Real) -> Vec<[Real; 2]> {
    let half_depth = world.table().depth / 2.0;
    let [sx, sy] = [reach.shoulder[0], reach.shoulder[1]];
    let radius = reach.on_surface;
    let from_x = (half_depth.max(sx - radius) / step).ceil() as i64;
    let to_x = ((sx + radius) / step).floor() as i64;
    let from_y = ((sy - radius) / step).ceil() as i64;
    let to_y = ((sy + radius) / step).floor() as i64;
    let mut centres = Vec::new();
    for i in from_x..=to_x {
        for j in from_y..=to_y {
            let centre = [rounded(i as Real * step), rounded(j as Real * step)];
            let inside = (centre[0] - sx).hypot(centre[1] - sy) <= radius;
            if inside && keeps_objects(world, centre) {
                centres.push(centre);
            }
        }
    }
    centres
}

/// The eight neighbours of `centre` at `delta` along and across the axes.
fn neighbours(centre: [Real; 2], delta: Real) -> Vec<[Real; 2]> {
    let mut around = Vec::with_capacity(8);
    for dx in [-1.0, 0.0, 1.0] {
        for dy in [-1.0, 0.0, 1.0] {
            if dx != 0.0 || dy != 0.0 {
                around.push([
                    rounded(centre[0] + dx * delta),
                    rounded(centre[1] + dy * delta),
                ]);
            }
        }
    }
    around
}

/// Whether the object starts stay valid with the table centred at `centre` (they are in
/// table coordinates, so only a resized table could break them; checked all the same).
fn keeps_objects(world: &YumiWorld, centre: [Real; 2]) -> bool {
    let table = crate::world::table::Table {
        centre,
        ..world.table().clone()
    };
    table.object_start_problem().is_none()
}

/// A coordinate rounded to a tenth of a millimetre, so that it prints as written.
fn rounded(value: Real) -> Real {
    (value * 1e4).round() / 1e4
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::Scenario;

    #[test]
    fn the_reach_of_the_tiny_arm_is_its_two_links() {
        let arm = crate::world::urdf::arm_from_file(
            std::path::Path::new("tests/fixtures/urdf/tiny_arm.urdf"),
            "tool",
            crate::math::Vector3::zeros(),
        )
        .unwrap();
        // Shoulder at 0.3 m, links of 0.2 and 0.15 m: 0.35 m; over z = 0, sqrt(0.35^2 - 0.3^2).
        let reach = ArmReach::of(&arm, 0.0);
        assert_eq!(reach.shoulder, [0.0, 0.0, 0.3]);
        assert!((reach.length - 0.35).abs() < 1e-12, "{reach:?}");
        assert!((reach.on_surface - (0.35f64.powi(2) - 0.09).sqrt()).abs() < 1e-12);
        assert_eq!(ArmReach::of(&arm, -0.1).on_surface, 0.0);
    }

    #[test]
    fn the_yumi_lattice_lies_in_front_of_the_base_within_its_reach() {
        let world = Scenario::embedded_default().build_yumi_world().unwrap();
        let reach = ArmReach::of(world.arm(), world.surface_z());
        assert!(
            reach.on_surface > 0.3 && reach.on_surface < reach.length,
            "{reach:?}"
        );
        let step = lattice_step(reach.on_surface);
        let centres = lattice(&world, &reach, step);
        assert!(!centres.is_empty());
        for c in &centres {
            assert!(c[0] >= world.table().depth / 2.0, "{c:?}");
            let off = (c[0] - reach.shoulder[0]).hypot(c[1] - reach.shoulder[1]);
            assert!(off <= reach.on_surface, "{c:?}");
            assert_eq!(*c, [rounded(c[0]), rounded(c[1])]);
        }
    }

    #[test]
    fn neighbours_surround_the_centre() {
        let around = neighbours([0.35, -0.125], 0.025);
        assert_eq!(around.len(), 8);
        assert!(around.contains(&[0.325, -0.15]) && around.contains(&[0.375, -0.1]));
        assert!(!around.contains(&[0.35, -0.125]));
    }
}
