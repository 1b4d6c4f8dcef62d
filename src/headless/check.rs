//! `sgim check`: validates a scenario and prints the world's facts, with the reachability
//! figure of the table.

use std::fmt;

use crate::eval::benchmark::Benchmark;
use crate::math::Real;
use crate::session::yumi_settings::YumiSettings;
use crate::session::{Scenario, ScenarioError, WorldSettings};
use crate::world::kinematics::pose_at;
use crate::world::reachability::{Reachability, sweep};
use crate::world::table::Table;
use crate::world::{AnyWorld, World, YumiWorld};

/// Grid points per side of the reachability sweep.
pub const REACHABILITY_GRID: usize = 40;
/// The least share of the default table the arm must be able to touch.
pub const REACHABILITY_GOAL: Real = 0.90;

/// What `sgim check` found.
pub struct CheckReport {
    lines: Vec<String>,
    /// Warnings for standard error (the table below [`REACHABILITY_GOAL`]).
    pub warnings: Vec<String>,
    /// The reachability sweep (the YuMi world only).
    pub reachability: Option<Reachability>,
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for line in &self.lines {
            writeln!(f, "{line}")?;
        }
        Ok(())
    }
}

/// Builds the scenario's world and describes it.
pub fn check(scenario: &Scenario) -> Result<CheckReport, ScenarioError> {
    let header = format!(
        "scenario {} ({}): valid; algorithm {}, {} episodes, seed {}",
        scenario.name,
        scenario.source,
        scenario.algorithm.name(),
        scenario.episodes,
        scenario.seed
    );
    let world = scenario.build_world()?;
    // The benchmark is read as a run reads it, so that `check` finds what a run would.
    let benchmark = match &scenario.evaluation.benchmark {
        None => None,
        Some(path) => {
            let points = Benchmark::from_csv(path, world.spaces())
                .map_err(|source| ScenarioError::Benchmark {
                    file: scenario.source.clone(),
                    source: Box::new(source),
                })?
                .len();
            Some(format!(
                "benchmark: {points} points from {}",
                path.display()
            ))
        }
    };
    let mut report = match world {
        AnyWorld::Yumi(world) => check_yumi(header, scenario, &world),
        AnyWorld::PlanarArm(world) => {
            let settings = world.settings();
            let lines = vec![
                header,
                format!(
                    "planar arm: {} joints within +-{:.4} rad, link ratio {}, hand noise {}",
                    settings.joints, settings.joint_limit, settings.length_ratio, settings.noise
                ),
                spaces_line(&world),
            ];
            CheckReport {
                lines,
                warnings: Vec::new(),
                reachability: None,
            }
        }
    };
    report.lines.extend(benchmark);
    Ok(report)
}

/// How many pairs the collision model tests, by kind (docs/world.md: MoveIt's rules).
fn pairs_line(world: &YumiWorld) -> String {
    let pairs = world.collisions().tested_pairs();
    let count = |with: &dyn Fn(&str) -> bool| pairs.iter().filter(|(_, w)| with(w)).count();
    let torso = count(&|w| w == "torso");
    let left = count(&|w| w == "left arm");
    let obstacles = count(&|w| w.starts_with("obstacle"));
    let own = pairs.len() - torso - left - obstacles;
    format!(
        "collision pairs tested: {own} of the arm's own, {torso} with the torso, {left} with the left arm, {obstacles} with obstacles; work surface at z = {} m",
        world.surface_z()
    )
}

/// What stands in the arm's way and why: the work surface, the mirrored left arm (the
/// embedded YuMi's by default, off by default for an arm of the scenario's own URDF) and
/// the scenario's boxes.
fn obstacles_line(settings: &YumiSettings, world: &YumiWorld) -> String {
    let own = settings.urdf.is_some();
    let origin = |set: bool| match (set, own) {
        (true, _) => "set by the scenario",
        (false, false) => "the embedded YuMi's default",
        (false, true) => "the default for an arm of its own URDF",
    };
    format!(
        "obstacles on: work surface at z = {} m ({}); mirrored left arm {} ({}); {} boxes of the scenario",
        world.surface_z(),
        origin(settings.surface_z.is_some()),
        if settings.mirrored_arm() { "on" } else { "off" },
        origin(settings.left_arm.is_some()),
        settings.obstacles.len()
    )
}

fn spaces_line<W: World>(world: &W) -> String {
    let spaces: Vec<String> = world
        .spaces()
        .iter()
        .map(|s| format!("{} ({}d)", s.name, s.dims()))
        .collect();
    format!("outcome spaces: {}", spaces.join(", "))
}

/// How many shapes came from meshes and the size of their hulls, which sets the cost of a
/// step (collision::MAX_HULL_VERTICES bounds it).
fn hulls_line(arm: &crate::world::arm::ArmModel) -> String {
    let sizes: Vec<usize> = arm
        .link_shapes
        .iter()
        .chain(&arm.base_shapes)
        .filter_map(|shape| match &shape.geometry {
            crate::world::arm::ShapeGeometry::Hull { points } => Some(points.len()),
            _ => None,
        })
        .collect();
    match sizes.iter().max() {
        None => "mesh hulls: none (every shape is a box, capsule or ball)".to_string(),
        Some(largest) => format!(
            "mesh hulls: {} (convex hulls of the collision meshes), {} to {largest} vertices, at most {} kept",
            sizes.len(),
            sizes.iter().min().unwrap_or(largest),
            crate::world::collision::MAX_HULL_VERTICES
        ),
    }
}

/// The table's size and where it stands in the base frame.
fn table_line(table: &Table) -> String {
    let [hx, hy] = table.half_extents();
    let [cx, cy] = table.centre;
    format!(
        "table: {:.2} m wide x {:.2} m deep, centre ({cx:.3}, {cy:.3}) in the base frame, x in [{:.3}, {:.3}], y in [{:.3}, {:.3}]",
        table.width,
        table.depth,
        cx - hy,
        cx + hy,
        cy - hx,
        cy + hx
    )
}

/// The disks' radius and start positions.
fn objects_line(table: &Table) -> String {
    format!(
        "objects: radius {:.3} m; object 1 at ({:.3}, {:.3}), object 2 at ({:.3}, {:.3}) (table coordinates); diagonal {:.4} m",
        table.object_radius,
        table.object_starts[0][0],
        table.object_starts[0][1],
        table.object_starts[1][0],
        table.object_starts[1][1],
        table.diagonal()
    )
}

/// The movement primitives' constants.
fn dmp_line(world: &YumiWorld) -> String {
    let dmp = world.dmp();
    format!(
        "dmp: K {}, D {}, alpha_s {}, tau {} s, {} steps of {} s",
        dmp.stiffness, dmp.damping, dmp.alpha_s, dmp.tau, dmp.steps, dmp.dt
    )
}

fn check_yumi(header: String, scenario: &Scenario, world: &YumiWorld) -> CheckReport {
    let arm = world.arm();
    let table = world.table();
    let start = pose_at(arm, world.start_posture());
    // A YuMi world is built from Arm settings; the defaults stand in for any other.
    let defaults = YumiSettings::default();
    let settings = match &scenario.world {
        WorldSettings::Arm(settings) => settings.as_ref(),
        WorldSettings::PlanarArm(_) => &defaults,
    };
    let mut lines = vec![
        header,
        format!(
            "arm: {} joints from {}, tip {} on link {}",
            arm.dof(),
            arm.source,
            fmt_point(&start.tip.coords.into()),
            arm.tip_link
        ),
        format!(
            "collision shapes: {} on the arm, {} on the base (torso), {} obstacles",
            arm.link_shapes.len(),
            arm.base_shapes.len(),
            settings.obstacles.len()
        ),
        hulls_line(arm),
        pairs_line(world),
        obstacles_line(settings, world),
        table_line(table),
        objects_line(table),
        dmp_line(world),
    ];
    lines.push(spaces_line(world));
    let reachability = sweep(world, REACHABILITY_GRID);
    lines.push(format!(
        "reachability: {}/{} points of a {g} x {g} table grid touched with a collision-free posture ({:.1}%)",
        reachability.reached,
        REACHABILITY_GRID * REACHABILITY_GRID,
        reachability.share() * 100.0,
        g = REACHABILITY_GRID
    ));
    let mut warnings = Vec::new();
    if reachability.share() < REACHABILITY_GOAL {
        warnings.push(format!(
            "warning: scenario {} ({}): {:.1}% of the table's grid is reachable, below {:.0}%; `sgim check --place-table{}` searches a better placement",
            scenario.name,
            scenario.source,
            reachability.share() * 100.0,
            REACHABILITY_GOAL * 100.0,
            if scenario.source.starts_with("embedded:") {
                String::new()
            } else {
                format!(" {}", scenario.source)
            }
        ));
    }
    CheckReport {
        lines,
        warnings,
        reachability: Some(reachability),
    }
}

fn fmt_point(p: &[Real; 3]) -> String {
    format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])
}
