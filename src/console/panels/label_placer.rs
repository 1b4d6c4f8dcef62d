//! Places the table map's text labels so that none hides another: a label whose cells are
//! taken moves one cell right, then to the rows below and above, until it finds free
//! cells (or, after a few tries, prints where it was asked).

use std::collections::HashSet;

use crate::math::Real;

/// The cells taken so far on one canvas.
#[derive(Clone, Debug)]
pub struct LabelPlacer {
    /// Canvas units per cell, across and up.
    cell: [Real; 2],
    /// The canvas's lower corner.
    origin: [Real; 2],
    taken: HashSet<(i64, i64)>,
}

/// Shifts tried, in cells: along the row first, then the rows below and above.
const SHIFTS: [(i64, i64); 9] = [
    (0, 0),
    (1, 0),
    (2, 0),
    (0, -1),
    (1, -1),
    (0, 1),
    (1, 1),
    (-1, 0),
    (3, 0),
];

impl LabelPlacer {
    /// A placer for a canvas of `columns` x `rows` cells over `[lower, upper]`.
    pub fn new(lower: [Real; 2], upper: [Real; 2], columns: u16, rows: u16) -> Self {
        let cell = [
            (upper[0] - lower[0]) / Real::from(columns.max(1)),
            (upper[1] - lower[1]) / Real::from(rows.max(1)),
        ];
        Self {
            cell,
            origin: lower,
            taken: HashSet::new(),
        }
    }

    /// Where to print a label of `width` cells asked at `(x, y)`: the first free shift.
    pub fn place(&mut self, x: Real, y: Real, width: usize) -> (Real, Real) {
        #[allow(clippy::cast_possible_truncation)] // cells of a terminal
        let cell_of = |v: Real, origin: Real, size: Real| ((v - origin) / size).floor() as i64;
        let (column, row) = (
            cell_of(x, self.origin[0], self.cell[0]),
            cell_of(y, self.origin[1], self.cell[1]),
        );
        let width = i64::try_from(width.max(1)).unwrap_or(1);
        let free = |taken: &HashSet<(i64, i64)>, c: i64, r: i64| {
            (c..c + width).all(|k| !taken.contains(&(k, r)))
        };
        let (dc, dr) = SHIFTS
            .iter()
            .copied()
            .find(|(dc, dr)| free(&self.taken, column + dc, row + dr))
            .unwrap_or((0, 0));
        for k in 0..width {
            self.taken.insert((column + dc + k, row + dr));
        }
        #[allow(clippy::cast_precision_loss)] // a few cells
        (x + dc as Real * self.cell[0], y + dr as Real * self.cell[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_on_taken_cells_moves_and_one_on_free_cells_stays() {
        let mut placer = LabelPlacer::new([0.0, 0.0], [10.0, 10.0], 10, 10);
        assert_eq!(placer.place(4.5, 4.5, 2), (4.5, 4.5));
        // The same cells: moved two cells right (one cell right still overlaps).
        assert_eq!(placer.place(4.5, 4.5, 2), (6.5, 4.5));
        assert_eq!(placer.place(0.5, 0.5, 1), (0.5, 0.5));
    }
}
