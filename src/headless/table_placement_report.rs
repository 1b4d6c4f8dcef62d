//! What `sgim check --place-table` prints: the best placement of the table in front of the
//! scenario's arm, with a fragment ready to paste into the scenario.

use std::fmt;

use serde::Serialize;

use crate::headless::check::REACHABILITY_GRID;
use crate::math::Real;
use crate::session::{Scenario, ScenarioError};
use crate::world::placement_search::search_table_placement;
use crate::world::reachability::Placement;
use crate::world::table::Table;

/// One placement as reported: its centre and the full sweep's figure.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlacementFigure {
    /// Table centre in the base frame (x: distance in front of the base, y: lateral
    /// offset), metres.
    pub centre: [Real; 2],
    /// Grid points touched with a collision-free posture.
    pub reached: usize,
    /// Their share of the grid.
    pub share: Real,
}

impl PlacementFigure {
    fn of(placement: &Placement) -> Self {
        Self {
            centre: placement.centre,
            reached: placement.reachability.reached,
            share: placement.reachability.share(),
        }
    }
}

/// The search's report (JSON keys as the field names).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TablePlacementReport {
    /// Scenario name.
    pub scenario: String,
    /// Where it was read from.
    pub source: String,
    /// Grid points per side of every figure.
    pub grid: usize,
    /// Points of the grid.
    pub points: usize,
    /// The arm's reach from its first joint (the kinematic chain's bound), metres.
    pub arm_reach: Real,
    /// Radius of the disk of the work surface within that reach, metres.
    pub reach_on_surface: Real,
    /// The work surface's height in the base frame, metres.
    pub surface_z: Real,
    /// Lattice step, metres.
    pub step: Real,
    /// Placements ranked on the coarse grid.
    pub lattice: usize,
    /// Placements swept on the full grid.
    pub full_sweeps: usize,
    /// The scenario's own placement.
    pub current: PlacementFigure,
    /// The best placement found.
    pub best: PlacementFigure,
    /// The scenario's table at the best placement, as RON for `world: Arm(...)`.
    pub fragment: String,
    /// Wall time of the search, seconds.
    pub seconds: Real,
}

/// Searches the table placement for the scenario's arm (the YuMi world only).
pub fn place_table(scenario: &Scenario) -> Result<TablePlacementReport, ScenarioError> {
    let world = scenario.build_yumi_world()?;
    let started = std::time::Instant::now();
    let found = search_table_placement(&world, REACHABILITY_GRID);
    let seconds = started.elapsed().as_secs_f64();
    let fragment = fragment(&Table {
        centre: found.best.centre,
        ..world.table().clone()
    });
    Ok(TablePlacementReport {
        scenario: scenario.name.clone(),
        source: scenario.source.clone(),
        grid: REACHABILITY_GRID,
        points: REACHABILITY_GRID * REACHABILITY_GRID,
        arm_reach: found.reach.length,
        reach_on_surface: found.reach.on_surface,
        surface_z: world.surface_z(),
        step: found.step,
        lattice: found.lattice,
        full_sweeps: found.full_sweeps,
        current: PlacementFigure::of(&found.current),
        best: PlacementFigure::of(&found.best),
        fragment,
        seconds,
    })
}

/// The table as a RON field of `world: Arm(...)`, every field written so that pasting it
/// keeps the scenario's size and objects (a RON patch resets the fields it omits).
/// Numbers are written with `{:?}`, the shortest form that reads back exactly.
fn fragment(table: &Table) -> String {
    let [[x1, y1], [x2, y2]] = table.object_starts;
    format!(
        "table: (centre: ({:?}, {:?}), width: {:?}, depth: {:?}, object_radius: {:?}, object_starts: (({x1:?}, {y1:?}), ({x2:?}, {y2:?}))),",
        table.centre[0], table.centre[1], table.width, table.depth, table.object_radius
    )
}

impl fmt::Display for TablePlacementReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let figure = |p: &PlacementFigure| {
            format!(
                "centre ({}, {}): {}/{} points ({:.1}%)",
                p.centre[0],
                p.centre[1],
                p.reached,
                self.points,
                p.share * 100.0
            )
        };
        writeln!(
            f,
            "table placement for scenario {} ({}): arm reach {:.3} m from its first joint, {:.3} m over the work surface at z = {} m",
            self.scenario, self.source, self.arm_reach, self.reach_on_surface, self.surface_z
        )?;
        writeln!(
            f,
            "searched {} placements {} m apart on a {c} x {c} grid, then {} on the {g} x {g} grid, in {:.1} s",
            self.lattice,
            self.step,
            self.full_sweeps,
            self.seconds,
            c = crate::world::placement_search::COARSE_GRID,
            g = self.grid
        )?;
        writeln!(f, "current: {}", figure(&self.current))?;
        writeln!(f, "best:    {}", figure(&self.best))?;
        writeln!(f, "to use it, paste into the scenario's world: Arm(...):")?;
        writeln!(f, "    {}", self.fragment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fragment_reads_back_as_the_same_table() {
        let table = Table {
            centre: [0.37, -0.125],
            ..Table::default()
        };
        let text = fragment(&table);
        assert_eq!(
            text,
            "table: (centre: (0.37, -0.125), width: 0.6, depth: 0.4, object_radius: 0.04, object_starts: ((-0.12, 0.0), (0.12, 0.0))),"
        );
        let scenario = format!("(world: Arm({text}))");
        let read = Scenario::from_ron(&scenario, "pasted.ron", std::path::Path::new("."))
            .expect("the fragment parses");
        let crate::session::WorldSettings::Arm(settings) = read.world else {
            panic!("a YuMi world");
        };
        assert_eq!(settings.table, table);
    }
}
