//! An episode as the console's table map draws it, seen from above: the tip's path, the
//! arm's links, the touches and where the disks ended. Made by replaying the episode's
//! policy, which the YuMi world executes deterministically, so nothing is stored per
//! episode for drawing.

use crate::learner::{Goal, Learner};
use crate::math::Real;
use crate::world::YumiWorld;
use crate::world::kinematics::pose_at;
use crate::world::table::TablePoint;
use crate::world::table_state::TouchEffect;
use crate::world::trace::ExecutionTrace;

/// What the map shows of one episode, in table coordinates (metres).
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeView {
    /// The episode's number.
    pub number: usize,
    /// The tip's path over every primitive, in order.
    pub tip_path: Vec<TablePoint>,
    /// The arm's frames from the base to the tip at the end of the last primitive.
    pub arm: Vec<TablePoint>,
    /// Where each touch met the work surface.
    pub touches: Vec<TablePoint>,
    /// Where the two disks ended.
    pub disks: [TablePoint; 2],
    /// The episode's goal, if it had one.
    pub goal: Option<Goal>,
    /// Primitives executed.
    pub primitives: usize,
    /// The disks' moves, in order: a disk follows the tip from its pick to its place.
    pub carries: Vec<Carry>,
}

/// A disk carried: picked when the tip reached `picked_at` of the tip's path, put down
/// where the path reached `placed_at` (`None`: still held when the policy ended).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Carry {
    /// Which disk.
    pub object: usize,
    /// Index into the tip's path of the pick.
    pub picked_at: usize,
    /// Index into the tip's path of the place.
    pub placed_at: Option<usize>,
}

impl EpisodeView {
    /// Replays episode `number` of the learner's memory in `world`; `None` past the end.
    pub fn of(number: usize, learner: &Learner, world: &YumiWorld) -> Option<Self> {
        let episode = learner.memory().episodes().get(number)?;
        let table = world.table();
        let (_, trace) = world.execute_traced(&episode.policy, ExecutionTrace::with_postures());
        let project = |x: Real, y: Real| table.to_table(x, y);
        let tip_path = trace
            .primitives
            .iter()
            .flat_map(|p| p.tip_path.iter().map(|tip| project(tip.x, tip.y)))
            .collect();
        let carries = carries(&trace);
        let touches = trace
            .primitives
            .iter()
            .filter_map(|p| p.touch.as_ref())
            .map(|touch| project(touch.at.x, touch.at.y))
            .collect();
        let last_posture = trace
            .primitives
            .iter()
            .rev()
            .find_map(|p| p.postures.last())
            .map_or_else(|| world.start_posture().to_vec(), Clone::clone);
        let pose = pose_at(world.arm(), &last_posture);
        let mut arm: Vec<TablePoint> = pose
            .frames
            .iter()
            .map(|frame| {
                let at = frame.translation.vector;
                project(at.x, at.y)
            })
            .collect();
        arm.push(project(pose.tip.x, pose.tip.y));
        let outcome = &episode.outcome;
        let disk = |object: usize| -> TablePoint {
            match outcome.point(1 + object) {
                Some([x, y]) => [*x, *y],
                _ => table.object_starts[object],
            }
        };
        Some(Self {
            number,
            tip_path,
            arm,
            touches,
            disks: [disk(0), disk(1)],
            goal: episode.goal.as_ref().map(|g| g.goal.clone()),
            primitives: trace.primitives.len(),
            carries,
        })
    }

    /// Where the disks are once the tip has gone `steps` points along its path, from
    /// `starts` (the reset table); past the path's end, where the episode left them.
    pub fn disks_at(&self, steps: usize, starts: [TablePoint; 2]) -> [TablePoint; 2] {
        if steps >= self.tip_path.len() {
            return self.disks;
        }
        let mut disks = starts;
        for carry in self.carries.iter().filter(|c| c.picked_at <= steps) {
            let at = match carry.placed_at {
                Some(placed) if placed <= steps => placed,
                _ => steps,
            };
            if let (Some(disk), Some(point)) = (disks.get_mut(carry.object), self.tip_path.get(at))
            {
                *disk = *point;
            }
        }
        disks
    }
}

/// The picks and places of a trace, as indices into its flattened tip path (a touch ends
/// its primitive, so it happens at that primitive's last point).
fn carries(trace: &ExecutionTrace) -> Vec<Carry> {
    let mut carries: Vec<Carry> = Vec::new();
    let mut steps = 0;
    for primitive in &trace.primitives {
        steps += primitive.tip_path.len();
        let at = steps.saturating_sub(1);
        match primitive.touch.as_ref().and_then(|t| t.effect) {
            Some(TouchEffect::Picked(object)) => carries.push(Carry {
                object,
                picked_at: at,
                placed_at: None,
            }),
            Some(TouchEffect::Placed(object)) => {
                if let Some(carry) = carries
                    .iter_mut()
                    .rev()
                    .find(|c| c.object == object && c.placed_at.is_none())
                {
                    carry.placed_at = Some(at);
                }
            }
            _ => {}
        }
    }
    carries
}
