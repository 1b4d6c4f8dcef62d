//! The YuMi world: the arm driven by one DMP per joint, stopped by guarded touches, on the
//! interactive table; `execute` turns a complex policy into an outcome in the five spaces.

use thiserror::Error;

use crate::math::{Point3, Real};
use crate::space::OutcomeSpace;
use crate::world::arm::ArmModel;
use crate::world::collision::{BoxObstacle, CollisionModel};
use crate::world::dmp::{DmpConstants, DmpRollout};
use crate::world::kinematics::{ArmPose, forward_kinematics, pose_at};
use crate::world::table::Table;
use crate::world::table_state::{TableState, TouchEffect};
use crate::world::trace::{ExecutionTrace, PrimitiveTrace, SurfaceTouch};
use crate::world::{Cancellation, ComplexPolicy, Outcome, Primitive, World};

/// Names of the five outcome spaces, in [`Outcome::points`] order.
pub const YUMI_SPACE_NAMES: [&str; 5] = ["omega0", "omega1", "omega2", "omega3", "omega4"];

/// A world that cannot be built from its settings.
#[derive(Debug, Error, PartialEq)]
pub enum WorldError {
    /// The start posture does not have one angle per joint.
    #[error(
        "start_posture_deg has {found} angles but the arm `{source_name}` has {expected} joints"
    )]
    StartPostureLength {
        /// The URDF.
        source_name: String,
        /// Joints of the arm.
        expected: usize,
        /// Angles given.
        found: usize,
    },
    /// A start angle lies outside its joint's limits.
    #[error(
        "start_posture: {joint} = {degrees:.2} degrees lies outside its limits [{lower:.2}, {upper:.2}] degrees"
    )]
    StartPostureOutOfLimits {
        /// The joint.
        joint: String,
        /// The angle given.
        degrees: Real,
        /// Lower limit, degrees.
        lower: Real,
        /// Upper limit, degrees.
        upper: Real,
    },
    /// The start posture already collides.
    #[error(
        "start_posture_deg: link {link} collides with the {with}; every policy would be cancelled"
    )]
    StartPostureCollides {
        /// The link.
        link: String,
        /// What it hits.
        with: String,
    },
    /// The start posture has the tip on or below the surface.
    #[error("start_posture_deg: the tool tip is at z = {z:.4} m, on or below the work surface")]
    StartTipOnSurface {
        /// Tip height.
        z: Real,
    },
}

/// The YuMi arm on its work surface, with the interactive table.
pub struct YumiWorld {
    arm: ArmModel,
    collisions: CollisionModel,
    start_posture: Vec<Real>,
    start_tip: Point3,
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
        let collisions = CollisionModel::new(&arm, obstacles);
        let start_pose = pose_at(&arm, &start_posture);
        if let Some(contact) = collisions.first_contact(&start_pose) {
            return Err(WorldError::StartPostureCollides {
                link: contact.link,
                with: contact.with,
            });
        }
        if start_pose.tip.z <= 0.0 {
            return Err(WorldError::StartTipOnSurface {
                z: start_pose.tip.z,
            });
        }
        let lower = arm.joints.iter().map(|j| j.lower).collect();
        let upper = arm.joints.iter().map(|j| j.upper).collect();
        let spaces = yumi_spaces(&table);
        Ok(Self {
            arm,
            collisions,
            start_posture,
            start_tip: start_pose.tip,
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

    /// The collision model (for reachability checks and inverse kinematics).
    pub fn collisions(&self) -> &CollisionModel {
        &self.collisions
    }

    /// The DMP goals (radians) and weights of a primitive's normalised parameters
    /// `[g1, w1, g2, w2, ...]`, each clipped to `[-1, 1]` first.
    pub fn dmp_parameters(&self, parameters: &[Real]) -> (Vec<Real>, Vec<Real>) {
        let mut goal = Vec::with_capacity(self.arm.dof());
        let mut weight = Vec::with_capacity(self.arm.dof());
        for (j, pair) in parameters.chunks_exact(2).enumerate() {
            let (g, w) = (pair[0].clamp(-1.0, 1.0), pair[1].clamp(-1.0, 1.0));
            goal.push(self.lower[j] + (g + 1.0) / 2.0 * (self.upper[j] - self.lower[j]));
            weight.push(w * self.dmp.stiffness);
        }
        (goal, weight)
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

    fn run(&self, policy: &ComplexPolicy, mut trace: Option<&mut ExecutionTrace>) -> Outcome {
        let spaces = self.spaces.len();
        let mut state = TableState::reset(&self.table);
        let mut posture = self.start_posture.clone();
        let mut previous_tip = self.start_tip;
        let mut pose = ArmPose::new(self.arm.dof());
        for (index, primitive) in policy.primitives().iter().enumerate() {
            if primitive.0.len() != self.primitive_dims() {
                return Outcome::cancelled(
                    spaces,
                    Cancellation::MalformedPrimitive {
                        primitive: index,
                        expected: self.primitive_dims(),
                        found: primitive.0.len(),
                    },
                );
            }
            let mut record = trace.as_ref().map(|_| PrimitiveTrace::default());
            let (goal, weight) = self.dmp_parameters(&primitive.0);
            let mut rollout = DmpRollout::new(self.dmp, &posture, &goal, &weight);
            let mut touch = None;
            for _ in 0..self.dmp.steps {
                rollout.step(&self.lower, &self.upper);
                forward_kinematics(&self.arm, rollout.position(), &mut pose);
                // Guarded motion: stop where the tip crossed the surface, interpolated
                // between the two steps; a primitive that starts on the surface touches at
                // its first step that lowers the tip (the first Euler step never moves,
                // v being 0), and may leave the surface by moving up.
                if pose.tip.z <= 0.0 && (previous_tip.z > 0.0 || pose.tip.z < previous_tip.z) {
                    let t = if previous_tip.z > 0.0 {
                        previous_tip.z / (previous_tip.z - pose.tip.z)
                    } else {
                        0.0
                    };
                    let crossing = previous_tip + (pose.tip - previous_tip) * t;
                    for (angle, next) in posture.iter_mut().zip(rollout.position()) {
                        *angle += (next - *angle) * t;
                    }
                    forward_kinematics(&self.arm, &posture, &mut pose);
                    touch = Some(Point3::new(crossing.x, crossing.y, 0.0));
                }
                if let Some(record) = record.as_mut() {
                    record.tip_path.push(touch.unwrap_or(pose.tip));
                    if trace.as_ref().is_some_and(|t| t.keep_postures) {
                        let angles = if touch.is_some() {
                            &posture[..]
                        } else {
                            rollout.position()
                        };
                        record.postures.push(angles.to_vec());
                    }
                }
                if let Some(contact) = self.collisions.first_contact(&pose) {
                    if let (Some(trace), Some(record)) = (trace.as_deref_mut(), record) {
                        trace.primitives.push(record);
                    }
                    return Outcome::cancelled(
                        spaces,
                        Cancellation::Collision {
                            primitive: index,
                            link: contact.link,
                            with: contact.with,
                        },
                    );
                }
                if touch.is_some() {
                    break;
                }
                posture.copy_from_slice(rollout.position());
                previous_tip = pose.tip;
            }
            previous_tip = pose.tip;
            let mut surface_touch = touch.map(|at| SurfaceTouch {
                at,
                on_table: None,
                effect: None,
            });
            if let Some(at) = touch {
                let point = self.table.to_table(at.x, at.y);
                if self.table.contains(point) {
                    let effect = state.touch(&self.table, point);
                    if let Some(surface) = surface_touch.as_mut() {
                        surface.on_table = Some(point);
                        surface.effect = Some(effect);
                    }
                    if effect == TouchEffect::Blocked {
                        if let (Some(trace), Some(mut record)) = (trace.as_deref_mut(), record) {
                            record.touch = surface_touch;
                            trace.primitives.push(record);
                        }
                        return Outcome::cancelled(
                            spaces,
                            Cancellation::TableBlocked { primitive: index },
                        );
                    }
                }
            }
            if let (Some(trace), Some(mut record)) = (trace.as_deref_mut(), record) {
                record.touch = surface_touch;
                trace.primitives.push(record);
            }
        }
        state.end_policy();
        self.outcome_of(&state)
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
