//! The YuMi world: the arm driven by one DMP per joint, each primitive ending in a tap when
//! it reaches the work surface (the crossing bisected, the path retraced, SPEC 1.3), on
//! the interactive table; `execute` turns a complex policy into an outcome in the five
//! spaces, with its robot time.

use crate::math::{Point3, Real};
use crate::space::OutcomeSpace;
use crate::world::arm::ArmModel;
use crate::world::collision::{
    BoxObstacle, CollisionModel, CollisionScratch, CollisionSettings, Contact,
};
use crate::world::dmp::{DmpConstants, DmpRollout};
use crate::world::kinematics::{ArmPose, forward_kinematics, pose_at};
use crate::world::table::Table;
use crate::world::table_state::{TableState, TouchEffect};
use crate::world::trace::{ExecutionTrace, PrimitiveTrace, SurfaceTouch};
use crate::world::world_error::WorldError;
use crate::world::{Cancellation, ComplexPolicy, Outcome, Primitive, World};

/// Names of the five outcome spaces, in [`Outcome::points`] order.
pub const YUMI_SPACE_NAMES: [&str; 5] = ["omega0", "omega1", "omega2", "omega3", "omega4"];

/// How close below the surface (metres) the bisected crossing must be: the recorded touch
/// point is where the tip is, on the surface within this distance.
pub const CROSSING_TOLERANCE: Real = 1e-5;
/// Most bisection steps for a crossing (2^-40 of a step is far below the tolerance).
const CROSSING_ITERATIONS: usize = 40;

/// Buffers one execution reuses between steps, so that the hot loop allocates nothing.
struct Scratch {
    pose: ArmPose,
    collision: CollisionScratch,
    rollout: DmpRollout,
    goal: Vec<Real>,
    weight: Vec<Real>,
    previous: Vec<Real>,
    /// Each joint's largest change in one step of the current primitive.
    largest_step: Vec<Real>,
    crossing: Vec<Real>,
    end: Vec<Real>,
    /// Where the current primitive starts (`YumiWorld::run_in`).
    posture: Vec<Real>,
}

impl Scratch {
    fn new(dof: usize) -> Self {
        let zeros = vec![0.0; dof];
        Self {
            pose: ArmPose::new(dof),
            collision: CollisionScratch::default(),
            rollout: DmpRollout::default(),
            goal: Vec::with_capacity(dof),
            weight: Vec::with_capacity(dof),
            previous: zeros.clone(),
            largest_step: zeros.clone(),
            crossing: zeros.clone(),
            end: zeros.clone(),
            posture: zeros,
        }
    }

    /// A spare from this thread's last execution when there is one of the right size, or
    /// new buffers. What a spare holds is overwritten before it is read, so reusing one
    /// changes no result; it saves a dozen allocations per execution.
    fn take(dof: usize) -> Self {
        SPARE_SCRATCH
            .with_borrow_mut(Option::take)
            .filter(|spare| spare.previous.len() == dof)
            .unwrap_or_else(|| Self::new(dof))
    }

    /// Leaves these buffers for this thread's next execution.
    fn give_back(self) {
        SPARE_SCRATCH.with_borrow_mut(|spare| *spare = Some(self));
    }
}

thread_local! {
    /// The buffers of this thread's last execution ([`Scratch::take`]).
    static SPARE_SCRATCH: std::cell::RefCell<Option<Scratch>> = const { std::cell::RefCell::new(None) };
}

/// How one primitive's approach ended.
struct Approach {
    /// Where the tip reached the surface, if it did without colliding (base frame).
    touch: Option<Point3>,
    /// What it hit, if it collided.
    contact: Option<Contact>,
    /// Robot time of the primitive, seconds (SPEC 1.3).
    duration: Real,
}

/// The YuMi arm on its work surface, with the interactive table.
pub struct YumiWorld {
    arm: ArmModel,
    collisions: CollisionModel,
    start_posture: Vec<Real>,
    table: Table,
    dmp: DmpConstants,
    lower: Vec<Real>,
    upper: Vec<Real>,
    spaces: Vec<OutcomeSpace>,
}

impl YumiWorld {
    /// Builds the world; `start_posture` is in radians, chain order.
    pub fn new(
        arm: ArmModel,
        start_posture: Vec<Real>,
        table: Table,
        dmp: DmpConstants,
        collision: CollisionSettings,
        obstacles: &[BoxObstacle],
    ) -> Result<Self, WorldError> {
        if start_posture.len() != arm.dof() {
            return Err(WorldError::StartPostureLength {
                source_name: arm.source.clone(),
                expected: arm.dof(),
                found: start_posture.len(),
            });
        }
        if let Some(j) = arm.first_out_of_limits(&start_posture) {
            let joint = &arm.joints[j];
            return Err(WorldError::StartPostureOutOfLimits {
                joint: joint.name.clone(),
                degrees: start_posture[j].to_degrees(),
                lower: joint.lower.to_degrees(),
                upper: joint.upper.to_degrees(),
            });
        }
        let collisions =
            CollisionModel::new(&arm, &start_posture, &collision, obstacles).map_err(|start| {
                WorldError::StartPostureCollides {
                    link: start.0.link,
                    with: start.0.with,
                }
            })?;
        let start_pose = pose_at(&arm, &start_posture);
        if let Some(contact) = collisions.first_contact(&start_pose) {
            return Err(WorldError::StartPostureCollides {
                link: contact.link,
                with: contact.with,
            });
        }
        if start_pose.tip.z <= collision.surface_z {
            return Err(WorldError::StartTipOnSurface {
                z: start_pose.tip.z,
                surface_z: collision.surface_z,
            });
        }
        let lower = arm.joints.iter().map(|j| j.lower).collect();
        let upper = arm.joints.iter().map(|j| j.upper).collect();
        let spaces = yumi_spaces(&table);
        Ok(Self {
            arm,
            collisions,
            start_posture,
            table,
            dmp,
            lower,
            upper,
            spaces,
        })
    }

    /// The arm.
    pub fn arm(&self) -> &ArmModel {
        &self.arm
    }

    /// The table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// The DMP constants.
    pub fn dmp(&self) -> &DmpConstants {
        &self.dmp
    }

    /// The start posture, radians.
    pub fn start_posture(&self) -> &[Real] {
        &self.start_posture
    }

    /// The height of the work surface in the base frame, metres.
    pub fn surface_z(&self) -> Real {
        self.collisions.surface_z()
    }

    /// The collision model (for reachability checks and inverse kinematics).
    pub fn collisions(&self) -> &CollisionModel {
        &self.collisions
    }

    /// The DMP goals (radians) and weights of a primitive's normalised parameters
    /// `[g1, w1, g2, w2, ...]`, each clipped to `[-1, 1]` first.
    pub fn dmp_parameters(&self, parameters: &[Real]) -> (Vec<Real>, Vec<Real>) {
        let mut goal = Vec::with_capacity(self.arm.dof());
        let mut weight = Vec::with_capacity(self.arm.dof());
        self.dmp_parameters_into(parameters, &mut goal, &mut weight);
        (goal, weight)
    }

    /// [`YumiWorld::dmp_parameters`] into the caller's buffers.
    fn dmp_parameters_into(
        &self,
        parameters: &[Real],
        goal: &mut Vec<Real>,
        weight: &mut Vec<Real>,
    ) {
        goal.clear();
        weight.clear();
        for (j, pair) in parameters.chunks_exact(2).enumerate() {
            let (g, w) = (pair[0].clamp(-1.0, 1.0), pair[1].clamp(-1.0, 1.0));
            goal.push(self.lower[j] + (g + 1.0) / 2.0 * (self.upper[j] - self.lower[j]));
            weight.push(w * self.dmp.stiffness);
        }
    }

    /// The primitive whose DMPs go straight to `posture` (radians) with no forcing term: the
    /// inverse of [`YumiWorld::dmp_parameters`] at zero weights. Demonstrations and tests
    /// build policies from postures with it.
    pub fn primitive_to(&self, posture: &[Real]) -> Primitive {
        let mut parameters = Vec::with_capacity(2 * posture.len());
        for (j, angle) in posture.iter().enumerate() {
            let span = self.upper[j] - self.lower[j];
            parameters.push((2.0 * (angle - self.lower[j]) / span - 1.0).clamp(-1.0, 1.0));
            parameters.push(0.0);
        }
        Primitive(parameters)
    }

    /// Executes `policy` and also returns what it did step by step.
    pub fn execute_traced(
        &self,
        policy: &ComplexPolicy,
        mut trace: ExecutionTrace,
    ) -> (Outcome, ExecutionTrace) {
        let outcome = self.run(policy, Some(&mut trace));
        trace.cancelled = outcome.cancelled.clone();
        (outcome, trace)
    }

    fn run(&self, policy: &ComplexPolicy, trace: Option<&mut ExecutionTrace>) -> Outcome {
        let mut scratch = Scratch::take(self.arm.dof());
        // Taken out for the run, so that `approach` can borrow the rest of the scratch.
        let mut posture = std::mem::take(&mut scratch.posture);
        posture.clone_from(&self.start_posture);
        let outcome = self.run_in(policy, trace, &mut scratch, &mut posture);
        scratch.posture = posture;
        scratch.give_back();
        outcome
    }

    fn run_in(
        &self,
        policy: &ComplexPolicy,
        mut trace: Option<&mut ExecutionTrace>,
        scratch: &mut Scratch,
        posture: &mut [Real],
    ) -> Outcome {
        let spaces = self.spaces.len();
        let mut state = TableState::reset(&self.table);
        // Where the current primitive starts: the start posture, then wherever a primitive
        // that did not touch ended, or the start of one that tapped (it retraces its path).
        let mut duration = 0.0;
        for (index, primitive) in policy.primitives().enumerate() {
            if primitive.len() != self.primitive_dims() {
                return Outcome::cancelled(
                    spaces,
                    Cancellation::MalformedPrimitive {
                        primitive: index,
                        expected: self.primitive_dims(),
                        found: primitive.len(),
                    },
                );
            }
            let keep_postures = trace.as_ref().is_some_and(|t| t.keep_postures);
            let mut record = trace.as_ref().map(|_| PrimitiveTrace::default());
            let approach =
                self.approach(posture, primitive, scratch, record.as_mut(), keep_postures);
            duration += approach.duration;
            let push = |trace: &mut Option<&mut ExecutionTrace>, record: Option<PrimitiveTrace>| {
                if let (Some(trace), Some(record)) = (trace.as_deref_mut(), record) {
                    trace.primitives.push(record);
                }
            };
            if let Some(contact) = approach.contact {
                push(&mut trace, record);
                let mut outcome = Outcome::cancelled(
                    spaces,
                    Cancellation::Collision {
                        primitive: index,
                        link: contact.link,
                        with: contact.with,
                    },
                );
                outcome.duration_s = Some(duration);
                return outcome;
            }
            let Some(at) = approach.touch else {
                // No contact: the arm stays where the primitive ended.
                posture.copy_from_slice(&scratch.end);
                push(&mut trace, record);
                continue;
            };
            // A tap: the arm retraces its path to where the primitive started, so
            // `posture` is unchanged.
            let point = self.table.to_table(at.x, at.y);
            let mut surface_touch = SurfaceTouch {
                at,
                on_table: None,
                effect: None,
            };
            let mut blocked = false;
            if self.table.contains(point) {
                let effect = state.touch(&self.table, point);
                surface_touch.on_table = Some(point);
                surface_touch.effect = Some(effect);
                blocked = effect == TouchEffect::Blocked;
            }
            if let Some(record) = record.as_mut() {
                record.touch = Some(surface_touch);
            }
            push(&mut trace, record);
            if blocked {
                let mut outcome =
                    Outcome::cancelled(spaces, Cancellation::TableBlocked { primitive: index });
                outcome.duration_s = Some(duration);
                return outcome;
            }
        }
        state.end_policy();
        let mut outcome = self.outcome_of(&state);
        outcome.duration_s = Some(duration);
        outcome
    }

    /// Integrates one primitive from `from` until it ends, collides or reaches the surface
    /// (the crossing found by bisection, SPEC 1.3). The posture it ends in (when it does not
    /// touch) is left in `scratch.end`.
    fn approach(
        &self,
        from: &[Real],
        primitive: &[Real],
        scratch: &mut Scratch,
        mut record: Option<&mut PrimitiveTrace>,
        keep_postures: bool,
    ) -> Approach {
        self.dmp_parameters_into(primitive, &mut scratch.goal, &mut scratch.weight);
        // Taken out of `scratch` for the loop (an empty rollout allocates nothing), so that
        // the crossing's bisection can borrow the rest.
        let mut rollout = std::mem::take(&mut scratch.rollout);
        rollout.restart(from, &scratch.goal, &scratch.weight);
        let surface = self.collisions.surface_z();
        scratch.previous.copy_from_slice(from);
        scratch.largest_step.clear();
        scratch.largest_step.resize(from.len(), 0.0);
        let mut steps_taken = 0.0;
        let mut touch = None;
        let mut contact = None;
        for _ in 0..self.dmp.steps {
            rollout.step(&self.lower, &self.upper);
            let next = rollout.position();
            forward_kinematics(&self.arm, next, &mut scratch.pose);
            for ((largest, angle), previous) in scratch
                .largest_step
                .iter_mut()
                .zip(next)
                .zip(&scratch.previous)
            {
                *largest = largest.max((angle - previous).abs());
            }
            let mut fraction = 1.0;
            let reached_surface = scratch.pose.tip.z <= surface;
            if reached_surface {
                // Every primitive starts above the surface (the start posture is, a tap
                // returns to where its primitive started, and a primitive that does not
                // touch stayed above): the crossing lies within this step.
                fraction = self.crossing(next, scratch);
                touch = Some(Point3::new(scratch.pose.tip.x, scratch.pose.tip.y, surface));
            }
            steps_taken += fraction;
            if let Some(record) = record.as_deref_mut() {
                record.tip_path.push(scratch.pose.tip);
                if keep_postures {
                    let angles = if reached_surface {
                        &scratch.crossing[..]
                    } else {
                        next
                    };
                    record.postures.push(angles.to_vec());
                }
            }
            if let Some(found) = self
                .collisions
                .first_contact_in(&scratch.pose, &mut scratch.collision)
            {
                contact = Some(found);
                touch = None;
                break;
            }
            if reached_surface {
                break;
            }
            scratch.previous.copy_from_slice(next);
        }
        scratch.end.copy_from_slice(rollout.position());
        scratch.rollout = rollout;
        // Robot time: the simulated path, slowed (tau stretched) until the fastest joint
        // keeps within its velocity limit; a tap follows the same path back.
        // Each joint's fastest step, divided once: division by a positive number is
        // monotonic, so this is the largest of the per-step speeds, to the bit.
        let fastest =
            self.arm.joints.iter().zip(&scratch.largest_step).fold(
                0.0,
                |fastest: Real, (joint, largest)| {
                    fastest.max(largest / self.dmp.dt / joint.max_speed)
                },
            );
        let stretch = fastest.max(1.0);
        let taps = if touch.is_some() { 2.0 } else { 1.0 };
        Approach {
            touch,
            contact,
            duration: stretch * steps_taken * self.dmp.dt * taps,
        }
    }

    /// Bisects the joint-space step from `scratch.previous` (tip above the surface) to
    /// `next` (tip on or below it) for the posture whose tip is on the surface within
    /// [`CROSSING_TOLERANCE`] (on or just below it); leaves that posture in
    /// `scratch.crossing` and its pose in `scratch.pose`, and returns the share of the step
    /// taken.
    fn crossing(&self, next: &[Real], scratch: &mut Scratch) -> Real {
        let surface = self.collisions.surface_z();
        let (mut above, mut below) = (0.0, 1.0);
        // The tip's height at the `below` end, which is the end kept.
        let mut below_z = scratch.pose.tip.z;
        scratch.crossing.copy_from_slice(next);
        for _ in 0..CROSSING_ITERATIONS {
            if below_z >= surface - CROSSING_TOLERANCE {
                break;
            }
            let middle = 0.5 * (above + below);
            for (angle, (a, b)) in scratch
                .crossing
                .iter_mut()
                .zip(scratch.previous.iter().zip(next))
            {
                *angle = a + (b - a) * middle;
            }
            forward_kinematics(&self.arm, &scratch.crossing, &mut scratch.pose);
            if scratch.pose.tip.z > surface {
                above = middle;
            } else {
                below = middle;
                below_z = scratch.pose.tip.z;
            }
        }
        // Leave the pose at the accepted (on or below) end of the interval.
        for (angle, (a, b)) in scratch
            .crossing
            .iter_mut()
            .zip(scratch.previous.iter().zip(next))
        {
            *angle = a + (b - a) * below;
        }
        forward_kinematics(&self.arm, &scratch.crossing, &mut scratch.pose);
        below
    }

    fn outcome_of(&self, state: &TableState) -> Outcome {
        let mut points = vec![None; self.spaces.len()];
        points[0] = state.last_touch().map(|p| p.to_vec());
        for object in 0..2 {
            if state.moved(object) {
                points[1 + object] = Some(state.position(object).to_vec());
            }
        }
        if state.moved(0) && state.moved(1) {
            let (first, second) = (state.position(0), state.position(1));
            points[3] = Some(vec![first[0], first[1], second[0], second[1]]);
            points[4] = Some(self.table.sound(first, second).to_vec());
        }
        Outcome {
            points,
            cancelled: None,
            duration_s: None,
        }
    }
}

impl World for YumiWorld {
    fn spaces(&self) -> &[OutcomeSpace] {
        &self.spaces
    }

    fn primitive_dims(&self) -> usize {
        2 * self.arm.dof()
    }

    fn execute(&self, policy: &ComplexPolicy) -> Outcome {
        self.run(policy, None)
    }
}

/// The five outcome spaces of SPEC 1.4 for a table.
pub fn yumi_spaces(table: &Table) -> Vec<OutcomeSpace> {
    let [hx, hy] = table.half_extents();
    let (lo, hi) = (vec![-hx, -hy], vec![hx, hy]);
    vec![
        OutcomeSpace::new(YUMI_SPACE_NAMES[0], lo.clone(), hi.clone()),
        OutcomeSpace::new(YUMI_SPACE_NAMES[1], lo.clone(), hi.clone()),
        OutcomeSpace::new(YUMI_SPACE_NAMES[2], lo.clone(), hi.clone()),
        OutcomeSpace::new(
            YUMI_SPACE_NAMES[3],
            [lo.clone(), lo].concat(),
            [hi.clone(), hi].concat(),
        ),
        OutcomeSpace::new(
            YUMI_SPACE_NAMES[4],
            vec![-1.0, -1.0, 0.05],
            vec![1.0, 1.0, 1.0],
        ),
    ]
}
