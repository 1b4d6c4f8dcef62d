//! How much of the table the arm can touch: the share of a regular grid of table points
//! that the tip reaches with a collision-free posture (`sgim check`).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::math::{Point3, Real};
use crate::world::YumiWorld;
use crate::world::inverse_kinematics::{IkSettings, touch_posture};
use crate::world::table::Table;

/// Fixed random postures each point is also solved from.
pub const FIXED_SEEDS: usize = 8;

/// The result of a reachability sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Reachability {
    /// Grid points per side.
    pub grid: usize,
    /// Points touched with a collision-free posture.
    pub reached: usize,
    /// Table points (table coordinates) that were not reached.
    pub missed: Vec<[Real; 2]>,
}

impl Reachability {
    /// Share of the grid reached, in `[0, 1]`.
    pub fn share(&self) -> Real {
        self.reached as Real / (self.grid * self.grid) as Real
    }
}

/// Sweeps a `grid x grid` lattice of cell centres over the table. Each point is solved from
/// the previous point's posture, then from the start posture, then from eight fixed seeded
/// postures, so the figure is the same on every run.
pub fn sweep(world: &YumiWorld, grid: usize) -> Reachability {
    sweep_table(world, world.table(), grid)
}

/// [`sweep`] over another placement of the table before the same arm.
pub fn sweep_table(world: &YumiWorld, table: &Table, grid: usize) -> Reachability {
    let [hx, hy] = table.half_extents();
    let settings = IkSettings::default();
    let tilted = settings.tilted();
    let mut rng = ChaCha8Rng::seed_from_u64(0x5e1f);
    let fixed: Vec<Vec<Real>> = (0..FIXED_SEEDS)
        .map(|_| {
            world
                .arm()
                .joints
                .iter()
                .map(|j| rng.random_range(j.lower..j.upper))
                .collect()
        })
        .collect();
    let mut previous: Option<Vec<Real>> = None;
    let mut reached = 0;
    let mut missed = Vec::new();
    for row in 0..grid {
        for column in 0..grid {
            let point = [
                -hx + (column as Real + 0.5) * 2.0 * hx / grid as Real,
                -hy + (row as Real + 0.5) * 2.0 * hy / grid as Real,
            ];
            let [x, y] = table.to_robot(point);
            let mut seeds = Vec::with_capacity(10);
            seeds.extend(previous.clone());
            seeds.push(world.start_posture().to_vec());
            seeds.extend(fixed.iter().cloned());
            let target = Point3::new(x, y, world.surface_z());
            // The tool pointing down first; then tilted, for points beside the torso where
            // the forearm cannot come down upright.
            let found = touch_posture(world, &target, &seeds, &settings)
                .or_else(|| touch_posture(world, &target, &seeds, &tilted));
            match found {
                Some(posture) => {
                    reached += 1;
                    previous = Some(posture);
                }
                None => missed.push(point),
            }
        }
    }
    Reachability {
        grid,
        reached,
        missed,
    }
}

/// A table placement and the share of its grid the arm reaches.
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// The table centre in the base frame (x, y), metres.
    pub centre: [Real; 2],
    /// Its reachability sweep.
    pub reachability: Reachability,
}

/// Tries the table's placements on a lattice of `step`-metre offsets of its centre, up to
/// `reach` metres along each axis of the surface, and returns every one, best first (most
/// points reached; ties: the nearest to the current placement). The first placement of
/// SPEC 1.3 is re-chosen this way when the arm or the surface changes; `sgim check
/// --place-table` searches a lattice derived from the arm instead
/// ([`super::placement_search`]).
pub fn search_placements(
    world: &YumiWorld,
    grid: usize,
    step: Real,
    reach: Real,
) -> Vec<Placement> {
    let steps = (reach / step).round() as i64;
    let base = world.table().centre;
    let centres: Vec<[Real; 2]> = (-steps..=steps)
        .flat_map(|dx| {
            (-steps..=steps)
                .map(move |dy| [base[0] + dx as Real * step, base[1] + dy as Real * step])
        })
        .collect();
    rank_placements(world, &centres, grid)
}

/// Sweeps the table centred at each of `centres` (its size and objects unchanged) on a
/// `grid x grid` lattice and returns them best first: most points reached, ties the
/// nearest to the world's current placement, then the earlier in `centres`.
pub fn rank_placements(world: &YumiWorld, centres: &[[Real; 2]], grid: usize) -> Vec<Placement> {
    let base = world.table().clone();
    let mut placements: Vec<Placement> = centres
        .iter()
        .map(|&centre| {
            let table = Table {
                centre,
                ..base.clone()
            };
            Placement {
                centre,
                reachability: sweep_table(world, &table, grid),
            }
        })
        .collect();
    let moved = |p: &Placement| (p.centre[0] - base.centre[0]).hypot(p.centre[1] - base.centre[1]);
    placements.sort_by(|a, b| {
        b.reachability
            .reached
            .cmp(&a.reachability.reached)
            .then(moved(a).total_cmp(&moved(b)))
    });
    placements
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::Scenario;

    #[test]
    fn placements_are_searched_around_the_table_best_first() {
        let world = Scenario::embedded_default().build_yumi_world().unwrap();
        let placements = search_placements(&world, 8, 0.025, 0.025);
        assert_eq!(placements.len(), 9);
        let reached: Vec<usize> = placements.iter().map(|p| p.reachability.reached).collect();
        assert!(reached.windows(2).all(|w| w[0] >= w[1]), "{reached:?}");
        // The current placement is among them, swept exactly as `sweep` does.
        let current = placements
            .iter()
            .find(|p| p.centre == world.table().centre)
            .expect("the current placement");
        assert_eq!(current.reachability, sweep(&world, 8));
    }
}
