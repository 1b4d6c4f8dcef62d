//! Generation of the policy teachers' demonstration sets (SPEC 2.4), by IK-seeded
//! optimisation in the simulator.
//!
//! A demonstration is a list of aims (table points with an accepted distance): one touch
//! for PolicyTeacher0, pick and place for PolicyTeacher1 and 2, pick, place, pick, place for
//! PolicyTeacher34. Its policy is built primitive by primitive: primitive k is searched by
//! [`super::touch_search::touch_primitive`] with primitives 0..k fixed, so that it starts where they stopped
//! (on the surface, after a touch) and its touch is exactly the one the world executes.
//! Inverse kinematics alone is not enough: a zero-weight primitive from the start posture
//! touches early near the robot, and one that starts on the surface touches at once, so
//! the DMP goals and weights are optimised (see [`super::touch_search`]).
//!
//! A pick is accepted within [`PICK_TOLERANCE`] of the object's centre (a pick needs R);
//! touches and places within [`PLACE_TOLERANCE`] of their target. Each teacher tries an
//! ordered list of candidate demonstrations, longer than it needs, and keeps the first that
//! can be built and reach the teacher's spaces; every candidate draws from its own seeded
//! generator, so a seed gives the same sets on every run.
//!
//! Targets: PolicyTeacher0 touches the cell centres of a 4 x 3 grid over the table (one
//! left out); PolicyTeacher1 and 2 place their object at fixed points spread over the
//! table, away from the other object; PolicyTeacher34 draws sounds (f, l, b) from a Halton
//! sequence and places the objects by teacher 4's rule generalised to the four corners:
//! object 1 at d_min = D (1 - f) / 4 from a corner, towards the centre (turned by up to
//! +-20 degrees), object 2 at distance r(l) and bearing +-phi(b) around it. Placements off
//! the table, out of the arm's reach or where a touch would block the table are skipped.

use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::math::{Point3, Real};
use crate::teacher::touch_search::{SearchSettings, distance, search_touch};
use crate::teacher::{Demo, DemoSet};
use crate::world::inverse_kinematics::{IkSettings, touch_posture};
use crate::world::table::{Table, TablePoint};
use crate::world::yumi_world::YUMI_SPACE_NAMES;
use crate::world::{ComplexPolicy, World, YumiWorld};

/// Accepted distance (metres) between a pick touch and the object's centre.
pub const PICK_TOLERANCE: Real = 0.02;
/// Accepted distance (metres) between a touch or a place and its target.
pub const PLACE_TOLERANCE: Real = 0.01;
/// Share of an aim's tolerance at which its search stops early.
const GOOD_ENOUGH: Real = 0.25;
/// Margin (metres) kept between targets and the table's edges.
const EDGE_MARGIN: Real = 0.025;
/// Least distance (metres) between a place and the other object's centre.
const CLEARANCE: Real = 0.09;
/// Candidates tried per demonstration needed before a teacher gives up.
const CANDIDATES_PER_DEMO: usize = 20;

/// A policy teacher's name, its file under `assets/demos/`, its spaces and its number of
/// demonstrations (SPEC 2.4).
pub const POLICY_TEACHERS: [(&str, &str, &[&str], usize); 4] = [
    ("PolicyTeacher0", "policy_teacher_0.ron", &["omega0"], 11),
    ("PolicyTeacher1", "policy_teacher_1.ron", &["omega1"], 10),
    ("PolicyTeacher2", "policy_teacher_2.ron", &["omega2"], 8),
    (
        "PolicyTeacher34",
        "policy_teacher_34.ron",
        &["omega3", "omega4"],
        73,
    ),
];

/// A touch a demonstration must make: its target on the table and the accepted distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aim {
    /// Target, table coordinates.
    pub target: TablePoint,
    /// Accepted distance, metres.
    pub tolerance: Real,
}

/// A candidate demonstration that could not be built.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The teacher.
    pub teacher: String,
    /// The candidate's aims.
    pub aims: Vec<Aim>,
    /// The aim no primitive reached (`aims.len()` if all were reached but the outcome
    /// missed a space).
    pub step: usize,
    /// The best distance the search reached for that aim, if it touched the table at all.
    pub best: Option<Real>,
}

/// How the generation went: the distance from target to touch of every accepted touch, and
/// the candidates that could not be built.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GenerationReport {
    /// Distances (metres) of the single touches and the places.
    pub touch_errors: Vec<Real>,
    /// Distances (metres) of the picks to the object's centre.
    pub pick_errors: Vec<Real>,
    /// Candidates given up.
    pub failed: Vec<Failure>,
    /// Demonstrations each teacher is short of its count.
    pub missing: Vec<(String, usize)>,
    /// Primitives evaluated by all the searches.
    pub evaluations: usize,
}

/// The four policy teachers' sets, in [`POLICY_TEACHERS`] order, generated from `seed`.
pub fn generate_demo_sets(world: &YumiWorld, seed: u64) -> Vec<DemoSet> {
    generate_demo_sets_reported(world, seed).0
}

/// [`generate_demo_sets`], with the report of how it went.
pub fn generate_demo_sets_reported(
    world: &YumiWorld,
    seed: u64,
) -> (Vec<DemoSet>, GenerationReport) {
    let table = world.table();
    let mut report = GenerationReport::default();
    let candidates: [Vec<Vec<Aim>>; 4] = [
        single_touches(table),
        moves(table, 0),
        moves(table, 1),
        double_moves(world, POLICY_TEACHERS[3].3 * CANDIDATES_PER_DEMO),
    ];
    let sets = POLICY_TEACHERS
        .iter()
        .zip(candidates)
        .enumerate()
        .map(|(index, (&(name, _, spaces, count), candidates))| {
            let tag = seed ^ ((index as u64 + 1) << 48);
            let demos = fill(world, name, spaces, count, &candidates, tag, &mut report);
            DemoSet {
                teacher: name.to_string(),
                spaces: spaces.iter().map(|s| s.to_string()).collect(),
                demos,
            }
        })
        .collect();
    (sets, report)
}

/// Writes each set as pretty RON to its [`POLICY_TEACHERS`] file name in `folder`
/// (created if needed); a set of another teacher goes to `<teacher>.ron`.
pub fn write_demo_sets(sets: &[DemoSet], folder: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(folder)?;
    for set in sets {
        let file = POLICY_TEACHERS
            .iter()
            .find(|t| t.0 == set.teacher)
            .map(|t| t.1.to_string())
            .unwrap_or_else(|| format!("{}.ron", set.teacher));
        let text = ron::ser::to_string_pretty(set, ron::ser::PrettyConfig::default())
            .map_err(std::io::Error::other)?;
        std::fs::write(folder.join(file), text)?;
    }
    Ok(())
}

/// Builds the policy making `aims` in order, primitive by primitive; on failure, the
/// index of the aim not reached and the best distance found for it. Accepted distances are
/// added to `report`.
pub fn demo_policy(
    world: &YumiWorld,
    aims: &[Aim],
    rng: &mut ChaCha8Rng,
    report: &mut GenerationReport,
) -> Result<ComplexPolicy, (usize, Option<Real>)> {
    let mut policy = ComplexPolicy::default();
    let mut errors = Vec::with_capacity(aims.len());
    for (step, aim) in aims.iter().enumerate() {
        let settings = SearchSettings {
            good_enough: aim.tolerance * GOOD_ENOUGH,
            ..SearchSettings::default()
        };
        let found = search_touch(world, &policy, aim.target, &settings, rng);
        report.evaluations += found
            .as_ref()
            .map_or(settings.evaluations, |t| t.evaluations);
        let touch = match found {
            Some(touch) if touch.error <= aim.tolerance => touch,
            other => return Err((step, other.map(|t| t.error))),
        };
        errors.push((aim.tolerance, touch.error));
        policy.0.push(touch.primitive);
    }
    for (tolerance, error) in errors {
        match tolerance >= PICK_TOLERANCE {
            true => report.pick_errors.push(error),
            false => report.touch_errors.push(error),
        }
    }
    Ok(policy)
}

/// The first `count` candidates that can be built and reach every space of `spaces`.
fn fill(
    world: &YumiWorld,
    teacher: &str,
    spaces: &[&str],
    count: usize,
    candidates: &[Vec<Aim>],
    tag: u64,
    report: &mut GenerationReport,
) -> Vec<Demo> {
    let wanted: Vec<usize> = spaces
        .iter()
        .filter_map(|s| YUMI_SPACE_NAMES.iter().position(|n| n == s))
        .collect();
    let mut demos = Vec::with_capacity(count);
    for (index, aims) in candidates.iter().enumerate() {
        if demos.len() == count {
            break;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(tag.wrapping_add(index as u64));
        let mut trial = GenerationReport::default();
        let built = demo_policy(world, aims, &mut rng, &mut trial).and_then(|policy| {
            let outcome = world.execute(&policy).points;
            match wanted.iter().all(|&s| outcome[s].is_some()) {
                true => Ok(Demo { policy, outcome }),
                false => Err((aims.len(), None)),
            }
        });
        report.evaluations += trial.evaluations;
        match built {
            Ok(demo) => {
                report.touch_errors.extend(trial.touch_errors);
                report.pick_errors.extend(trial.pick_errors);
                demos.push(demo);
            }
            Err((step, best)) => report.failed.push(Failure {
                teacher: teacher.to_string(),
                aims: aims.clone(),
                step,
                best,
            }),
        }
    }
    if demos.len() < count {
        report
            .missing
            .push((teacher.to_string(), count - demos.len()));
    }
    demos
}

fn touch(target: TablePoint) -> Aim {
    Aim {
        target,
        tolerance: PLACE_TOLERANCE,
    }
}

fn pick(target: TablePoint) -> Aim {
    Aim {
        target,
        tolerance: PICK_TOLERANCE,
    }
}

/// PolicyTeacher0's candidates: the cell centres of a 4 x 3 grid over the table, then
/// spare points between them.
fn single_touches(table: &Table) -> Vec<Vec<Aim>> {
    let [hx, hy] = table.half_extents();
    let mut points = Vec::new();
    for row in 0..3 {
        for column in 0..4 {
            let x = -hx + (column as Real + 0.5) * hx / 2.0;
            let y = -hy + (row as Real + 0.5) * 2.0 * hy / 3.0;
            points.push([x, y]);
        }
    }
    points.extend([[0.0, 0.0], [-hx / 2.0, hy / 3.0], [hx / 2.0, -hy / 3.0]]);
    points.into_iter().map(|p| vec![touch(p)]).collect()
}

/// PolicyTeacher1 (`object` 0) and 2 (`object` 1) candidates: pick the object, place it at
/// points spread over the table (as fractions of the half extents), away from the other.
fn moves(table: &Table, object: usize) -> Vec<Vec<Aim>> {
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
        .map(|place| vec![pick(start), touch(place)])
        .collect()
}

/// PolicyTeacher34's candidates: up to `limit` feasible placements of both objects from a
/// Halton sequence of sounds (module docs).
fn double_moves(world: &YumiWorld, limit: usize) -> Vec<Vec<Aim>> {
    let table = world.table();
    let starts = table.object_starts;
    let mut candidates = Vec::new();
    for index in 1..=50 * limit {
        if candidates.len() == limit {
            break;
        }
        let u = [2, 3, 5, 7].map(|base| halton(index, base));
        let sound = [2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0, 0.05 + 0.95 * u[2]];
        let turn = (u[3] - 0.5) * 40.0_f64.to_radians();
        let placement = (0..8).find_map(|k| {
            let corner = (index + k / 2) % 4;
            let sign = if (index + k) % 2 == 0 { 1.0 } else { -1.0 };
            let (first, second) = placement(table, sound, corner, turn, sign);
            feasible(world, first, second).then_some((first, second))
        });
        if let Some((first, second)) = placement {
            candidates.push(vec![
                pick(starts[0]),
                touch(first),
                pick(starts[1]),
                touch(second),
            ]);
        }
    }
    candidates
}

/// Object 1 at `D (1 - f) / 4` from `corner` towards the centre turned by `turn`, object 2
/// at `r(l)` and bearing `sign * phi(b)` around it (SPEC 2.4, teacher 4's rule).
fn placement(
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

/// Whether a collision-free posture puts the tip on the table point.
fn reachable(world: &YumiWorld, point: TablePoint) -> bool {
    let [x, y] = world.table().to_robot(point);
    let seeds = [world.start_posture().to_vec()];
    touch_posture(
        world,
        &Point3::new(x, y, 0.0),
        &seeds,
        &IkSettings::default(),
    )
    .is_some()
}

/// The `index`-th element of the Halton sequence of `base`, in (0, 1).
fn halton(mut index: usize, base: usize) -> Real {
    let (mut value, mut scale) = (0.0, 1.0);
    while index > 0 {
        scale /= base as Real;
        value += scale * (index % base) as Real;
        index /= base;
    }
    value
}
