//! Demonstration sets of the policy teachers: complex policies with the outcomes they
//! actually reach, generated once by `sgim demos` and stored under `assets/demos/`.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::world::ComplexPolicy;

/// One demonstration: a complex policy and what it reaches, per outcome space (in the
/// world's space order; `None` where the space is not reached).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Demo {
    /// The demonstrated policy.
    pub policy: ComplexPolicy,
    /// What executing it reaches, per space.
    pub outcome: Vec<Option<Vec<Real>>>,
}

/// A policy teacher's fixed set of demonstrations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DemoSet {
    /// Teacher name, e.g. `PolicyTeacher0`.
    pub teacher: String,
    /// Names of the spaces the teacher is expert of, e.g. `["omega3", "omega4"]`.
    pub spaces: Vec<String>,
    /// The demonstrations.
    pub demos: Vec<Demo>,
}
