//! Where the policy teachers' demonstrations touch: the ordered candidate lists of aims
//! that [`super::demo_generation`] turns into policies.
//!
//! - PolicyTeacher0: the cell centres of a 4 x 3 grid over the table, but the near left
//!   cell (the edge of the arm's workspace beside the torso, which the search reaches
//!   worst), then spares.
//! - PolicyTeacher1 and 2: pick the object at its start, place it at fixed points spread
//!   over the table (corners, edge middles, inner points), those nearer than
//!   [`CLEARANCE`] to the other object left out (a place within R of it blocks the table).
//! - PolicyTeacher34: pick object 1, place it, pick object 2, place it. The places come
//!   from sounds (f, l, b) drawn from a Halton sequence, placed by teacher 4's rule
//!   generalised to the four corners: object 1 at d_min = D (1 - f) / 4 from a corner,
//!   towards the centre turned by up to +-20 degrees; object 2 at r = r_min
//!   (D / r_min)^((1 - l) / 2) and bearing +-pi (b - 0.05) / 0.95 around it. The first
//!   corner and sign tried rotate with the index, so the placements spread over the table;
//!   a sound no corner and sign can place on the table, clear of object 2's start and in
//!   the arm's reach, is skipped. Object 2 is at least r_min = 2R from object 1, so its
//!   place never blocks.

use crate::math::{Point3, Real};
use crate::teacher::touch_search::distance;
use crate::world::YumiWorld;
use crate::world::inverse_kinematics::{IkSettings, touch_posture};
use crate::world::table::{Table, TablePoint};

/// Accepted distance (metres) between a pick touch and the object's centre (a pick needs
/// R; half of it leaves room for the noise of mimicry).
pub const PICK_TOLERANCE: Real = 0.02;
/// Accepted distance (metres) between a touch or a place and its target.
pub const PLACE_TOLERANCE: Real = 0.01;
/// Least distance (metres) between a place and the other object's centre: R, plus the
/// pick tolerance (object 2 is picked after object 1 is placed), plus a margin.
pub const CLEARANCE: Real = 0.09;
/// Margin (metres) kept between PolicyTeacher34's places and the table's edges.
const EDGE_MARGIN: Real = 0.025;
/// Largest turn of object 1's direction from the corner's diagonal, degrees.
const TURN_DEGREES: Real = 20.0;

/// A touch a demonstration must make: its target on the table and the accepted distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aim {
    /// Target, table coordinates.
    pub target: TablePoint,
    /// Accepted distance, metres.
    pub tolerance: Real,
}

impl Aim {
    /// A touch or a place at `target`, within [`PLACE_TOLERANCE`].
    pub fn touch(target: TablePoint) -> Self {
        Self {
            target,
            tolerance: PLACE_TOLERANCE,
        }
    }

    /// A pick of the object centred at `target`, within [`PICK_TOLERANCE`].
    pub fn pick(target: TablePoint) -> Self {
        Self {
            target,
            tolerance: PICK_TOLERANCE,
        }
    }

    /// Whether the aim is a pick (by its tolerance).
    pub fn is_pick(&self) -> bool {
        self.tolerance >= PICK_TOLERANCE
    }
}

/// PolicyTeacher0's candidates, one touch each (module docs).
pub fn single_touches(table: &Table) -> Vec<Vec<Aim>> {
    let [hx, hy] = table.half_extents();
    let cell = |column: usize, row: usize| {
        [
            -hx + (column as Real + 0.5) * hx / 2.0,
            -hy + (row as Real + 0.5) * 2.0 * hy / 3.0,
        ]
    };
    let mut points: Vec<TablePoint> = (0..12)
        .map(|k| (k % 4, k / 4))
        .filter(|&cell| cell != (0, 0))
        .map(|(column, row)| cell(column, row))
        .collect();
    points.extend([
        cell(0, 0),
        [0.0, 0.0],
        [-hx / 2.0, hy / 3.0],
        [hx / 2.0, -hy / 3.0],
    ]);
    points.into_iter().map(|p| vec![Aim::touch(p)]).collect()
}

/// PolicyTeacher1 (`object` 0) or PolicyTeacher2 (`object` 1) candidates: pick, place
/// (module docs).
pub fn moves(table: &Table, object: usize) -> Vec<Vec<Aim>> {
    /// Places as fractions of the table's half extents.
    const PLACES: [[Real; 2]; 16] = [
        [-0.8, -0.7],
        [0.8, 0.7],
        [-0.8, 0.7],
        [0.8, -0.7],
        [0.0, 0.75],
        [0.0, -0.75],
        [-0.45, 0.0],
        [0.45, 0.0],
        [-0.4, -0.4],
        [0.4, 0.4],
        [-0.4, 0.45],
        [0.4, -0.45],
        [-0.9, 0.0],
        [0.9, 0.0],
        [0.2, 0.3],
        [-0.2, -0.3],
    ];
    let [hx, hy] = table.half_extents();
    let start = table.object_starts[object];
    let other = table.object_starts[1 - object];
    PLACES
        .iter()
        .map(|f| [f[0] * hx, f[1] * hy])
        .filter(|p| distance(*p, other) >= CLEARANCE)
        .map(|place| vec![Aim::pick(start), Aim::touch(place)])
        .collect()
}

/// PolicyTeacher34's candidates: up to `limit` feasible placements of both objects, from
/// the first `50 * limit` Halton sounds (module docs).
pub fn double_moves(world: &YumiWorld, limit: usize) -> Vec<Vec<Aim>> {
    let starts = world.table().object_starts;
    let mut candidates = Vec::new();
    for index in 1..=50 * limit {
        if candidates.len() == limit {
            break;
        }
        let u = [2, 3, 5, 7].map(|base| halton(index, base));
        let sound = [2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0, 0.05 + 0.95 * u[2]];
        let turn = (2.0 * u[3] - 1.0) * TURN_DEGREES.to_radians();
        if let Some((first, second)) = place_sound(world, sound, turn, index) {
            candidates.push(vec![
                Aim::pick(starts[0]),
                Aim::touch(first),
                Aim::pick(starts[1]),
                Aim::touch(second),
            ]);
        }
    }
    candidates
}

/// The first feasible placement of `sound` over the four corners and both signs of the
/// bearing, starting from corner `index % 4` and sign `(-1)^index`.
fn place_sound(
    world: &YumiWorld,
    sound: [Real; 3],
    turn: Real,
    index: usize,
) -> Option<(TablePoint, TablePoint)> {
    (0..8).find_map(|k| {
        let corner = (index + k / 2) % 4;
        let sign = if (index + k).is_multiple_of(2) {
            1.0
        } else {
            -1.0
        };
        let (first, second) = placement(world.table(), sound, corner, turn, sign);
        feasible(world, first, second).then_some((first, second))
    })
}

/// Object 1 at `D (1 - f) / 4` from `corner` towards the centre turned by `turn`, object 2
/// at `r(l)` and bearing `sign * phi(b)` around it (SPEC 2.4, teacher 4's rule).
pub fn placement(
    table: &Table,
    sound: [Real; 3],
    corner: usize,
    turn: Real,
    sign: Real,
) -> (TablePoint, TablePoint) {
    let [f, l, b] = sound;
    let diagonal = table.diagonal();
    let r_min = 2.0 * table.object_radius;
    let c = table.corners()[corner];
    let heading = (-c[1]).atan2(-c[0]) + turn;
    let d_min = diagonal * (1.0 - f) / 4.0;
    let first = [c[0] + d_min * heading.cos(), c[1] + d_min * heading.sin()];
    let r = r_min * (diagonal / r_min).powf((1.0 - l) / 2.0);
    let phi = sign * std::f64::consts::PI * (b - 0.05) / 0.95;
    let second = [first[0] + r * phi.cos(), first[1] + r * phi.sin()];
    (first, second)
}

/// Whether both places lie on the table within the margin, clear of object 2's start (so
/// that neither placing object 1 nor picking object 2 blocks), and within the arm's reach.
fn feasible(world: &YumiWorld, first: TablePoint, second: TablePoint) -> bool {
    let table = world.table();
    let [hx, hy] = table.half_extents();
    let inside = |p: TablePoint| p[0].abs() <= hx - EDGE_MARGIN && p[1].abs() <= hy - EDGE_MARGIN;
    inside(first)
        && inside(second)
        && distance(first, table.object_starts[1]) >= CLEARANCE
        && reachable(world, first)
        && reachable(world, second)
}

/// Whether a collision-free posture solved from the start posture puts the tip on the
/// table point.
pub fn reachable(world: &YumiWorld, point: TablePoint) -> bool {
    let [x, y] = world.table().to_robot(point);
    let seeds = [world.start_posture().to_vec()];
    touch_posture(
        world,
        &Point3::new(x, y, world.surface_z()),
        &seeds,
        &IkSettings::default(),
    )
    .is_some()
}

/// The `index`-th element of the Halton sequence of `base`, in (0, 1).
pub fn halton(mut index: usize, base: usize) -> Real {
    let (mut value, mut scale) = (0.0, 1.0);
    while index > 0 {
        scale /= base as Real;
        value += scale * (index % base) as Real;
        index /= base;
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_halton_sequence_of_base_two_halves_the_unit_interval() {
        let values: Vec<Real> = (1..=4).map(|i| halton(i, 2)).collect();
        assert_eq!(values, [0.5, 0.25, 0.75, 0.125]);
    }

    #[test]
    fn a_placement_makes_the_sound_it_was_built_from() {
        let table = Table::default();
        let sound = [0.2, 0.1, 0.6];
        let (first, second) = placement(&table, sound, 0, 0.0, 1.0);
        let made = table.sound(first, second);
        for (a, b) in made.iter().zip(sound) {
            assert!((a - b).abs() < 1e-9, "{made:?} against {sound:?}");
        }
    }
}
