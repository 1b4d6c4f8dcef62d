//! What an execution did, step by step, for drawing and for tests: the tip's path, the
//! touches and what they did to the objects.

use crate::math::{Point3, Real};
use crate::world::Cancellation;
use crate::world::table::TablePoint;
use crate::world::table_state::TouchEffect;

/// A touch of the work surface that ended a primitive.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceTouch {
    /// Where the tip reached the work surface (bisected to within 0.01 mm), base frame.
    pub at: Point3,
    /// The same point in table coordinates, when it lies on the table.
    pub on_table: Option<TablePoint>,
    /// What the touch did, when it lay on the table.
    pub effect: Option<TouchEffect>,
}

/// One primitive of an execution.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PrimitiveTrace {
    /// The tip after each simulated step of the approach (the last point is the crossing
    /// point when the primitive ended in a tap; the way back retraces this path).
    pub tip_path: Vec<Point3>,
    /// Joint angles after each step, kept only when the trace asked for them.
    pub postures: Vec<Vec<Real>>,
    /// The touch that ended the primitive, if any.
    pub touch: Option<SurfaceTouch>,
}

/// The trace of a whole complex policy.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExecutionTrace {
    /// Whether to keep every step's joint angles (the benchmark replays them).
    pub keep_postures: bool,
    /// One entry per primitive started.
    pub primitives: Vec<PrimitiveTrace>,
    /// Why the policy was cancelled, if it was.
    pub cancelled: Option<Cancellation>,
}

impl ExecutionTrace {
    /// A trace that also keeps every step's joint angles.
    pub fn with_postures() -> Self {
        Self {
            keep_postures: true,
            ..Self::default()
        }
    }

    /// Steps simulated over all primitives.
    pub fn steps(&self) -> usize {
        self.primitives.iter().map(|p| p.tip_path.len()).sum()
    }

    /// Whether some primitive touched the table itself.
    pub fn touched_table(&self) -> bool {
        self.touches().any(|t| t.on_table.is_some())
    }

    /// Whether some touch picked an object up.
    pub fn picked(&self) -> bool {
        self.touches()
            .any(|t| matches!(t.effect, Some(TouchEffect::Picked(_))))
    }

    fn touches(&self) -> impl Iterator<Item = &SurfaceTouch> {
        self.primitives.iter().filter_map(|p| p.touch.as_ref())
    }
}
