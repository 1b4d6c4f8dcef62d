//! Turning table points into a complex policy: the way a person points at the table. The
//! arm goes above the near middle of the table, then for each point hops 8 cm above the
//! surface towards it in four steps and taps it, aiming 3 mm below the surface (the tap
//! stops at the surface and brings the arm back above the point, SPEC 1.3). Each
//! posture comes from inverse kinematics seeded with the one before, so neighbouring
//! primitives stay close in joint space (a joint-space line straight from the start posture
//! sweeps the hand down into the surface or the torso).
//!
//! The policies are long (5 primitives per point and one to start): they are a reliable
//! way to reach given points, for tests and for the operator's pointing, not short
//! demonstrations.

use crate::math::{Point3, Real};
use crate::world::inverse_kinematics::{IkSettings, solve_tip};
use crate::world::{ComplexPolicy, Primitive, RaggedPolicy, World, YumiWorld};

/// A complex policy being built touch by touch.
pub struct TouchScript<'w> {
    world: &'w YumiWorld,
    posture: Vec<Real>,
    at: [Real; 2],
    policy: ComplexPolicy,
}

impl<'w> TouchScript<'w> {
    /// Height of the hops between touches, metres above the surface.
    pub const HOP: Real = 0.08;
    /// How far below the surface a touch aims, metres (the guarded motion stops at it).
    pub const DEPTH: Real = 0.003;
    /// Where the script may start above the table (table coordinates) and how high, in
    /// order: the first whose primitive from the start posture does not collide is used
    /// (a joint-space line from the start posture can sweep the hand into the torso).
    const ENTRIES: [([Real; 2], Real); 6] = [
        ([0.0, -0.15], 0.15),
        ([0.15, 0.0], 0.15),
        ([0.2, -0.1], 0.12),
        ([0.1, 0.05], 0.2),
        ([0.2, 0.0], 0.25),
        ([0.25, 0.1], 0.15),
    ];

    /// Starts from the world's start posture; `None` if no entry point can be reached
    /// without a collision.
    pub fn new(world: &'w YumiWorld) -> Option<Self> {
        Self::ENTRIES.iter().find_map(|&(point, height)| {
            let mut script = Self {
                world,
                posture: world.start_posture().to_vec(),
                at: point,
                policy: ComplexPolicy::default(),
            };
            script.go(point, height)?;
            world
                .execute(&script.policy)
                .cancelled
                .is_none()
                .then_some(script)
        })
    }

    /// The policy touching `points` in order, or `None` if one cannot be reached.
    pub fn through(world: &'w YumiWorld, points: &[[Real; 2]]) -> Option<ComplexPolicy> {
        let mut script = Self::new(world)?;
        for point in points {
            script = script.touch(*point)?;
        }
        Some(script.into_policy())
    }

    /// Adds one primitive moving the tip to `height` above the table point `point`.
    pub fn go(&mut self, point: [Real; 2], height: Real) -> Option<()> {
        let [x, y] = self.world.table().to_robot(point);
        let target = Point3::new(x, y, self.world.surface_z() + height);
        let upright = IkSettings::default();
        // Tilted where the tool cannot point down (the far side of the table), as in the
        // reachability sweep.
        let tilted = upright.tilted();
        let start = self.world.start_posture();
        self.posture = [upright, tilted].iter().find_map(|settings| {
            solve_tip(self.world, &target, &self.posture, settings)
                .or_else(|| solve_tip(self.world, &target, start, settings))
        })?;
        // Every primitive comes from the world's `primitive_to`: one size throughout.
        self.policy
            .push(&self.world.primitive_to(&self.posture).0)
            .ok()?;
        self.at = point;
        Some(())
    }

    /// Hops above `point` and taps it; the tap brings the arm back above it.
    pub fn touch(mut self, point: [Real; 2]) -> Option<Self> {
        let from = self.at;
        for k in 1..=4 {
            let t = k as Real / 4.0;
            let via = [
                from[0] + (point[0] - from[0]) * t,
                from[1] + (point[1] - from[1]) * t,
            ];
            self.go(via, Self::HOP)?;
        }
        let above = self.posture.clone();
        self.go(point, -Self::DEPTH)?;
        // The tap retraces its path: the next primitive starts from the hop above.
        self.posture = above;
        Some(self)
    }

    /// The posture the script ends in.
    pub fn posture(&self) -> &[Real] {
        &self.posture
    }

    /// Appends a primitive; an error if its size is not the world's.
    pub fn push(&mut self, primitive: Primitive) -> Result<(), RaggedPolicy> {
        self.policy.push(&primitive.0)
    }

    /// Number of primitives so far.
    pub fn len(&self) -> usize {
        self.policy.len()
    }

    /// Whether no primitive has been added.
    pub fn is_empty(&self) -> bool {
        self.policy.is_empty()
    }

    /// The policy built.
    pub fn into_policy(self) -> ComplexPolicy {
        self.policy
    }
}
