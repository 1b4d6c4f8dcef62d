//! What the table knows during one complex policy: where the disks are, which has been
//! moved, which is held, and the last touch (SPEC 1.3).

use crate::world::table::{Table, TablePoint};

/// What one touch on the table did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TouchEffect {
    /// A touch that neither picked nor placed anything.
    Touched,
    /// Object `0` or `1` was picked up.
    Picked(usize),
    /// The held object was placed at the touch point.
    Placed(usize),
    /// The touch fell within reach of both objects, or of the other object while one was
    /// held: the policy is cancelled.
    Blocked,
}

/// The table's state during one complex policy; reset before each.
#[derive(Clone, Debug, PartialEq)]
pub struct TableState {
    positions: [TablePoint; 2],
    moved: [bool; 2],
    held: Option<usize>,
    last_touch: Option<TablePoint>,
}

impl TableState {
    /// The table as it starts every episode: disks at their starts, nothing held.
    pub fn reset(table: &Table) -> Self {
        Self {
            positions: table.object_starts,
            moved: [false; 2],
            held: None,
            last_touch: None,
        }
    }

    /// Registers a touch at `point` (on the table) and applies pick and place.
    pub fn touch(&mut self, table: &Table, point: TablePoint) -> TouchEffect {
        self.last_touch = Some(point);
        let reach = table.object_radius;
        let within = |object: usize| {
            let [x, y] = self.positions[object];
            (point[0] - x).hypot(point[1] - y) <= reach
        };
        match self.held {
            None => match (within(0), within(1)) {
                (true, true) => TouchEffect::Blocked,
                (true, false) => {
                    self.held = Some(0);
                    TouchEffect::Picked(0)
                }
                (false, true) => {
                    self.held = Some(1);
                    TouchEffect::Picked(1)
                }
                (false, false) => TouchEffect::Touched,
            },
            Some(held) => {
                if within(1 - held) {
                    return TouchEffect::Blocked;
                }
                self.positions[held] = point;
                self.moved[held] = true;
                self.held = None;
                TouchEffect::Placed(held)
            }
        }
    }

    /// Ends the policy: an object still held goes back unmoved (it never left its place).
    pub fn end_policy(&mut self) {
        self.held = None;
    }

    /// Position of object `0` or `1`.
    pub fn position(&self, object: usize) -> TablePoint {
        self.positions[object]
    }

    /// Whether object `0` or `1` has been placed during this policy.
    pub fn moved(&self, object: usize) -> bool {
        self.moved[object]
    }

    /// The object held, if any.
    pub fn held(&self) -> Option<usize> {
        self.held
    }

    /// The last touch on the table, if any.
    pub fn last_touch(&self) -> Option<TablePoint> {
        self.last_touch
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fresh() -> (Table, TableState) {
        let table = Table::default();
        let state = TableState::reset(&table);
        (table, state)
    }

    #[test]
    fn a_touch_on_an_object_picks_it_and_the_next_touch_places_it() {
        let (table, mut state) = fresh();
        assert_eq!(state.touch(&table, [-0.11, 0.01]), TouchEffect::Picked(0));
        assert_eq!(state.held(), Some(0));
        assert_eq!(state.touch(&table, [0.2, 0.15]), TouchEffect::Placed(0));
        assert_eq!(state.position(0), [0.2, 0.15]);
        assert!(state.moved(0) && !state.moved(1));
        assert_eq!(state.last_touch(), Some([0.2, 0.15]));
    }

    #[test]
    fn a_touch_away_from_the_objects_only_touches() {
        let (table, mut state) = fresh();
        assert_eq!(state.touch(&table, [0.0, 0.15]), TouchEffect::Touched);
        assert_eq!(state.held(), None);
        assert_eq!(state.position(0), [-0.12, 0.0]);
    }

    #[test]
    fn placing_within_reach_of_the_other_object_blocks() {
        let (table, mut state) = fresh();
        state.touch(&table, [-0.12, 0.0]);
        assert_eq!(state.touch(&table, [0.10, 0.01]), TouchEffect::Blocked);
    }

    #[test]
    fn a_pick_touch_within_reach_of_both_objects_blocks() {
        let table = Table {
            object_starts: [[-0.03, 0.0], [0.03, 0.0]],
            ..Table::default()
        };
        let mut state = TableState::reset(&table);
        assert_eq!(state.touch(&table, [0.0, 0.0]), TouchEffect::Blocked);
    }

    #[test]
    fn an_object_held_at_the_end_goes_back_unmoved() {
        let (table, mut state) = fresh();
        state.touch(&table, [0.12, 0.0]);
        state.end_policy();
        assert_eq!(state.held(), None);
        assert_eq!(state.position(1), [0.12, 0.0]);
        assert!(!state.moved(1));
    }

    #[test]
    fn a_moved_object_picked_again_and_held_at_the_end_stays_where_it_was_placed() {
        let (table, mut state) = fresh();
        state.touch(&table, [0.12, 0.0]);
        state.touch(&table, [0.25, 0.1]);
        state.touch(&table, [0.25, 0.1]);
        state.end_policy();
        assert_eq!(state.position(1), [0.25, 0.1]);
        assert!(state.moved(1));
    }
}
