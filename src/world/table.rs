//! The interactive table: its placement on the work surface, table coordinates, the two
//! disks' size and starts, and the sound formula (SPEC 1.3).

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::range;

/// A point in table coordinates (metres): origin at the table's centre, x to the right and
/// y away from the robot, as seen from behind the robot.
pub type TablePoint = [Real; 2];

/// Placement and size of the table and of its two objects.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Table {
    /// The table centre in the robot's base frame (x, y), metres.
    #[serde(deserialize_with = "range::all_finite")]
    pub centre: [Real; 2],
    /// Extent along the robot's y (table x), metres.
    #[serde(deserialize_with = "range::positive")]
    pub width: Real,
    /// Extent along the robot's x (table y), metres.
    #[serde(deserialize_with = "range::positive")]
    pub depth: Real,
    /// Radius R of both disks, metres.
    #[serde(deserialize_with = "range::positive")]
    pub object_radius: Real,
    /// Start positions of object 1 (blue) and object 2 (green), table coordinates.
    #[serde(deserialize_with = "range::all_finite")]
    pub object_starts: [TablePoint; 2],
}

impl Default for Table {
    fn default() -> Self {
        Self {
            // The first placement of SPEC 1.3 (x in [0.15, 0.55], y in [-0.45, 0.15]) moved
            // 2.5 cm to the robot's left: the best of a 5 x 5 search of 2.5 cm steps around
            // it (92.2% of the grid reachable against 91.7%; docs/world.md).
            centre: [0.35, -0.125],
            width: 0.60,
            depth: 0.40,
            object_radius: 0.04,
            object_starts: [[-0.12, 0.0], [0.12, 0.0]],
        }
    }
}

impl Table {
    /// Table coordinates of a point of the surface given in the base frame.
    pub fn to_table(&self, robot_x: Real, robot_y: Real) -> TablePoint {
        [-(robot_y - self.centre[1]), robot_x - self.centre[0]]
    }

    /// Base-frame (x, y) of a table point.
    pub fn to_robot(&self, point: TablePoint) -> [Real; 2] {
        [self.centre[0] + point[1], self.centre[1] - point[0]]
    }

    /// Half the width and half the depth: the table spans `[-hx, hx] x [-hy, hy]`.
    pub fn half_extents(&self) -> [Real; 2] {
        [self.width / 2.0, self.depth / 2.0]
    }

    /// Whether a table point lies on the table (edges included).
    pub fn contains(&self, point: TablePoint) -> bool {
        let [hx, hy] = self.half_extents();
        point[0].abs() <= hx && point[1].abs() <= hy
    }

    /// The diagonal D.
    pub fn diagonal(&self) -> Real {
        self.width.hypot(self.depth)
    }

    /// Why the objects cannot start where they are, if they cannot: each must lie on the
    /// table, and they must start more than R apart so that no touch reaches both.
    pub fn object_start_problem(&self) -> Option<String> {
        for (index, start) in self.object_starts.iter().enumerate() {
            if !self.contains(*start) {
                let [hx, hy] = self.half_extents();
                return Some(format!(
                    "object_starts[{index}] = ({}, {}) lies off the table (x in [{}, {}], y in [{}, {}])",
                    start[0], start[1], -hx, hx, -hy, hy
                ));
            }
        }
        let [a, b] = self.object_starts;
        let apart = (a[0] - b[0]).hypot(a[1] - b[1]);
        if apart <= 2.0 * self.object_radius {
            return Some(format!(
                "object_starts are {apart:.3} m apart; they must be more than 2 x object_radius = {:.3} m apart",
                2.0 * self.object_radius
            ));
        }
        None
    }

    /// The four corners, table coordinates.
    pub fn corners(&self) -> [TablePoint; 4] {
        let [hx, hy] = self.half_extents();
        [[hx, -hy], [hx, hy], [-hx, hy], [-hx, -hy]]
    }

    /// The sound (f, l, b) the table makes for object 1 at `first` and object 2 at `second`
    /// (SPEC 1.3): f from object 1's distance to the nearest corner, l from the objects'
    /// distance on a log scale, b from object 2's bearing around object 1.
    pub fn sound(&self, first: TablePoint, second: TablePoint) -> [Real; 3] {
        let diagonal = self.diagonal();
        let d_min = self
            .corners()
            .iter()
            .map(|c| (first[0] - c[0]).hypot(first[1] - c[1]))
            .fold(Real::INFINITY, Real::min);
        let f = ((diagonal / 4.0 - d_min) * 4.0 / diagonal).clamp(-1.0, 1.0);
        let r_min = 2.0 * self.object_radius;
        let dx = second[0] - first[0];
        let dy = second[1] - first[1];
        let r = dx.hypot(dy).clamp(r_min, diagonal);
        let l = 1.0 - 2.0 * (r.ln() - r_min.ln()) / (diagonal.ln() - r_min.ln());
        let phi = dy.atan2(dx);
        let b = phi.abs() / std::f64::consts::PI * 0.95 + 0.05;
        [f, l, b]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_table_spans_the_specified_rectangle() {
        let table = Table::default();
        // Bottom-right corner of the table, seen from behind the robot: robot (0.15, -0.425).
        let [tx, ty] = table.to_table(0.15, -0.425);
        assert!((tx - 0.30).abs() < 1e-15 && (ty + 0.20).abs() < 1e-15);
        let [x, y] = table.to_robot([0.30, -0.20]);
        assert!((x - 0.15).abs() < 1e-15 && (y + 0.425).abs() < 1e-15);
        assert!(table.contains(table.to_table(0.54, 0.17)));
        assert!(!table.contains(table.to_table(0.56, 0.0)));
    }

    #[test]
    fn object_one_at_a_corner_gives_f_one_and_at_the_centre_f_minus_one() {
        let table = Table::default();
        assert_eq!(table.sound([0.30, -0.20], [0.0, 0.0])[0], 1.0);
        assert_eq!(table.sound([0.0, 0.0], [0.10, 0.0])[0], -1.0);
    }

    #[test]
    fn object_two_at_twice_the_radius_gives_l_one() {
        let table = Table::default();
        assert_eq!(table.sound([0.0, 0.0], [0.08, 0.0])[1], 1.0);
        // Closer than 2R is clamped to 2R; a full diagonal away gives -1.
        assert_eq!(table.sound([0.0, 0.0], [0.05, 0.0])[1], 1.0);
        let far = table.sound([-0.30, -0.20], [0.30, 0.20])[1];
        assert!((far + 1.0).abs() < 1e-12, "{far}");
    }

    #[test]
    fn object_two_straight_to_the_right_gives_b_005_and_behind_gives_one() {
        let table = Table::default();
        assert_eq!(table.sound([0.0, 0.0], [0.10, 0.0])[2], 0.05);
        assert_eq!(table.sound([0.0, 0.0], [-0.10, 0.0])[2], 1.0);
        let above = table.sound([0.0, 0.0], [0.0, 0.10])[2];
        assert!((above - (0.5 * 0.95 + 0.05)).abs() < 1e-15);
    }
}
