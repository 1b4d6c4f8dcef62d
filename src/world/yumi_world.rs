//! The YuMi world: the arm driven by one DMP per joint, each primitive ending in a tap when
//! it reaches the work surface (the crossing bisected, the path retraced, SPEC 1.3), on
//! the interactive table; `execute` turns a complex policy into an outcome in the five
//! spaces, with its robot time.

use crate::math::Real;
use crate::space::OutcomeSpace;
use crate::world::arm::ArmModel;
use crate::world::collision::{BoxObstacle, CollisionModel, CollisionSettings};
use crate::world::dmp::DmpConstants;
use crate::world::kinematics::pose_at;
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

#[path = "yumi_approach.rs"]
mod approach;

#[path = "yumi_scratch.rs"]
mod scratch;
use scratch::Scratch;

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
