//! `sgim check`: validates a scenario and prints the world's facts, with the reachability
//! figure of the table.

use std::fmt;

use crate::math::Real;
use crate::session::{Scenario, ScenarioError};
use crate::world::World;
use crate::world::kinematics::pose_at;
use crate::world::reachability::{Reachability, sweep};

/// Grid points per side of the reachability sweep.
pub const REACHABILITY_GRID: usize = 40;
/// The least share of the default table the arm must be able to touch.
pub const REACHABILITY_GOAL: Real = 0.90;

/// What `sgim check` found.
pub struct CheckReport {
    lines: Vec<String>,
    /// The reachability sweep.
    pub reachability: Reachability,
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
    let world = scenario.build_world()?;
    let arm = world.arm();
    let table = world.table();
    let start = pose_at(arm, world.start_posture());
    let [hx, hy] = table.half_extents();
    let [cx, cy] = table.centre;
    let mut lines = vec![
        format!("scenario {} ({}): valid", scenario.name, scenario.source),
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
            match &scenario.world {
                crate::session::WorldSettings::Yumi(s) => s.obstacles.len(),
            }
        ),
        format!(
            "table: {:.2} m wide x {:.2} m deep, centre ({cx:.3}, {cy:.3}) in the base frame, x in [{:.3}, {:.3}], y in [{:.3}, {:.3}]",
            table.width,
            table.depth,
            cx - hy,
            cx + hy,
            cy - hx,
            cy + hx
        ),
        format!(
            "objects: radius {:.3} m; object 1 at ({:.3}, {:.3}), object 2 at ({:.3}, {:.3}) (table coordinates); diagonal {:.4} m",
            table.object_radius,
            table.object_starts[0][0],
            table.object_starts[0][1],
            table.object_starts[1][0],
            table.object_starts[1][1],
            table.diagonal()
        ),
        format!(
            "dmp: K {}, D {}, alpha_s {}, tau {} s, {} steps of {} s",
            world.dmp().stiffness,
            world.dmp().damping,
            world.dmp().alpha_s,
            world.dmp().tau,
            world.dmp().steps,
            world.dmp().dt
        ),
    ];
    let spaces: Vec<String> = world
        .spaces()
        .iter()
        .map(|s| format!("{} ({}d)", s.name, s.dims()))
        .collect();
    lines.push(format!("outcome spaces: {}", spaces.join(", ")));
    let reachability = sweep(&world, REACHABILITY_GRID);
    lines.push(format!(
        "reachability: {}/{} points of a {g} x {g} table grid touched with a collision-free posture ({:.1}%)",
        reachability.reached,
        REACHABILITY_GRID * REACHABILITY_GRID,
        reachability.share() * 100.0,
        g = REACHABILITY_GRID
    ));
    if reachability.share() < REACHABILITY_GOAL {
        lines.push(format!(
            "warning: less than {:.0}% of the table is reachable; move the table closer",
            REACHABILITY_GOAL * 100.0
        ));
    }
    Ok(CheckReport {
        lines,
        reachability,
    })
}

fn fmt_point(p: &[Real; 3]) -> String {
    format!("({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])
}
