//! Mouse hit-testing on the table map: which table point lies under a terminal cell, given
//! where the map was last drawn (the view returns that area; the model keeps it).

use ratatui::layout::Rect;

use crate::console::snapshot::MapGeometry;
use crate::math::Real;
use crate::world::table::TablePoint;

/// The table coordinates under the cell (`column`, `row`) of a map drawn in `area`, if the
/// cell is on the map and over the table.
pub fn table_point(area: Rect, map: &MapGeometry, column: u16, row: u16) -> Option<TablePoint> {
    if !(area.x..area.x + area.width).contains(&column)
        || !(area.y..area.y + area.height).contains(&row)
    {
        return None;
    }
    let (lower, upper) = map.bounds();
    let fx = (Real::from(column - area.x) + 0.5) / Real::from(area.width.max(1));
    let fy = (Real::from(row - area.y) + 0.5) / Real::from(area.height.max(1));
    let x = lower[0] + fx * (upper[0] - lower[0]);
    let y = upper[1] - fy * (upper[1] - lower[1]);
    let [hx, hy] = map.table.half_extents();
    (x.abs() <= hx && y.abs() <= hy).then_some([x, y])
}
