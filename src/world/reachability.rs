//! How much of the table the arm can touch: the share of a regular grid of table points
//! that the tip reaches with a collision-free posture (`sgim check`).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::math::{Point3, Real};
use crate::world::YumiWorld;
use crate::world::inverse_kinematics::{IkSettings, touch_posture};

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
    let table = world.table();
    let [hx, hy] = table.half_extents();
    let settings = IkSettings::default();
    let mut rng = ChaCha8Rng::seed_from_u64(0x5e1f);
    let fixed: Vec<Vec<Real>> = (0..8)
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
            match touch_posture(world, &Point3::new(x, y, 0.0), &seeds, &settings) {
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
