//! One dynamic movement primitive per joint, in the original form of Pastor et al. (2009)
//! with a single normalised basis function (SPEC 1.2), integrated by explicit Euler.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::range;

/// The DMP constants shared by every joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DmpConstants {
    /// Spring constant K; weights range over `[-K, K]`.
    #[serde(deserialize_with = "range::positive")]
    pub stiffness: Real,
    /// Damping D.
    #[serde(deserialize_with = "range::non_negative")]
    pub damping: Real,
    /// Decay of the canonical phase, alpha_s.
    #[serde(deserialize_with = "range::positive")]
    pub alpha_s: Real,
    /// Time constant tau (seconds).
    #[serde(deserialize_with = "range::positive")]
    pub tau: Real,
    /// Integration step (seconds).
    #[serde(deserialize_with = "range::positive")]
    pub dt: Real,
    /// Steps per primitive.
    #[serde(deserialize_with = "range::step_count")]
    pub steps: usize,
}

impl Default for DmpConstants {
    fn default() -> Self {
        Self {
            stiffness: 156.25,
            damping: 25.0,
            alpha_s: 4.0,
            tau: 1.0,
            dt: 0.01,
            steps: 100,
        }
    }
}

/// The state of one primitive being integrated: per joint start, goal, weight, angle and
/// velocity, and the shared phase `s`.
#[derive(Clone, Debug, Default)]
pub struct DmpRollout {
    constants: DmpConstants,
    start: Vec<Real>,
    goal: Vec<Real>,
    weight: Vec<Real>,
    position: Vec<Real>,
    velocity: Vec<Real>,
    phase: Real,
}

impl DmpRollout {
    /// Starts a primitive at `start` (v = 0, s = 1) towards `goal` with forcing weights
    /// `weight`.
    pub fn new(constants: DmpConstants, start: &[Real], goal: &[Real], weight: &[Real]) -> Self {
        debug_assert!(start.len() == goal.len() && goal.len() == weight.len());
        Self {
            constants,
            start: start.to_vec(),
            goal: goal.to_vec(),
            weight: weight.to_vec(),
            position: start.to_vec(),
            velocity: vec![0.0; start.len()],
            phase: 1.0,
        }
    }

    /// Starts a new primitive in this rollout's buffers, as [`DmpRollout::new`] does, so that
    /// a world executing many primitives allocates once.
    pub fn restart(&mut self, start: &[Real], goal: &[Real], weight: &[Real]) {
        debug_assert!(start.len() == goal.len() && goal.len() == weight.len());
        for (buffer, values) in [
            (&mut self.start, start),
            (&mut self.goal, goal),
            (&mut self.weight, weight),
            (&mut self.position, start),
        ] {
            buffer.clear();
            buffer.extend_from_slice(values);
        }
        self.velocity.clear();
        self.velocity.resize(start.len(), 0.0);
        self.phase = 1.0;
    }

    /// One Euler step, derivatives taken at the old state, then each angle clamped to
    /// `[lower[j], upper[j]]`.
    pub fn step(&mut self, lower: &[Real], upper: &[Real]) {
        let c = &self.constants;
        let inv_tau = 1.0 / c.tau;
        let forcing_phase = self.phase;
        for j in 0..self.position.len() {
            let x = self.position[j];
            let v = self.velocity[j];
            let g = self.goal[j];
            let forcing = (g - self.start[j]) * self.weight[j] * forcing_phase;
            let acceleration = (c.stiffness * (g - x) - c.damping * v + forcing) * inv_tau;
            self.position[j] = (x + c.dt * v * inv_tau).clamp(lower[j], upper[j]);
            self.velocity[j] = v + c.dt * acceleration;
        }
        self.phase -= c.dt * c.alpha_s * self.phase * inv_tau;
    }

    /// The joint angles now.
    pub fn position(&self) -> &[Real] {
        &self.position
    }

    /// The canonical phase s now.
    pub fn phase(&self) -> Real {
        self.phase
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x after `steps` steps of a one-joint DMP from 0 to 1 with weight `weight`.
    fn position_after(steps: usize, weight: Real) -> Real {
        let mut dmp = DmpRollout::new(DmpConstants::default(), &[0.0], &[1.0], &[weight]);
        for _ in 0..steps {
            dmp.step(&[-10.0], &[10.0]);
        }
        dmp.position()[0]
    }

    fn round4(x: Real) -> Real {
        (x * 1e4).round() / 1e4
    }

    #[test]
    fn a_restarted_rollout_is_a_new_one() {
        let mut reused = DmpRollout::new(
            DmpConstants::default(),
            &[0.3, 0.1],
            &[1.0, 0.0],
            &[5.0, 0.0],
        );
        for _ in 0..40 {
            reused.step(&[-10.0; 2], &[10.0; 2]);
        }
        reused.restart(&[0.0], &[1.0], &[50.0]);
        let mut fresh = DmpRollout::new(DmpConstants::default(), &[0.0], &[1.0], &[50.0]);
        for _ in 0..100 {
            reused.step(&[-10.0], &[10.0]);
            fresh.step(&[-10.0], &[10.0]);
            assert_eq!(reused.position(), fresh.position());
            assert_eq!(reused.phase(), fresh.phase());
        }
    }

    #[test]
    fn integrator_matches_the_worked_values_without_forcing() {
        assert_eq!(round4(position_after(10, 0.0)), 0.3611);
        assert_eq!(round4(position_after(25, 0.0)), 0.8377);
        assert_eq!(round4(position_after(50, 0.0)), 0.9897);
        assert_eq!(round4(position_after(100, 0.0)), 1.0000);
    }

    #[test]
    fn integrator_matches_the_worked_values_with_forcing() {
        assert_eq!(round4(position_after(10, 50.0)), 0.4623);
        assert_eq!(round4(position_after(50, 50.0)), 1.0745);
        assert_eq!(round4(position_after(50, -50.0)), 0.9050);
    }

    #[test]
    fn phase_decays_by_point_nine_six_per_step() {
        let mut dmp = DmpRollout::new(DmpConstants::default(), &[0.0], &[1.0], &[0.0]);
        for _ in 0..10 {
            dmp.step(&[-10.0], &[10.0]);
        }
        assert!((dmp.phase() - 0.96_f64.powi(10)).abs() < 1e-15);
    }

    #[test]
    fn angles_are_clamped_to_the_limits_every_step() {
        let mut dmp = DmpRollout::new(DmpConstants::default(), &[0.0], &[1.0], &[50.0]);
        for _ in 0..100 {
            dmp.step(&[-1.0], &[0.5]);
            assert!(dmp.position()[0] <= 0.5);
        }
        assert_eq!(dmp.position()[0], 0.5);
    }
}
