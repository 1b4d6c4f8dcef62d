//! What an executed policy reached: a point per outcome space, or a cancellation.

use serde::{Deserialize, Serialize};

use crate::math::Real;

/// Why a complex policy was cancelled; a cancelled policy reaches no outcome (SPEC 1.3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Cancellation {
    /// A link's collision shape went below the work surface or into the torso or an obstacle
    /// during primitive `primitive` (0-based).
    Collision {
        /// Index of the primitive during which it happened.
        primitive: usize,
        /// The link whose shape collided.
        link: String,
        /// What it hit: `work surface`, `torso` or `obstacle N`.
        with: String,
    },
    /// A touch fell within reach of two objects at once, or of the other object while one
    /// was held: the table blocks.
    TableBlocked {
        /// Index of the primitive whose touch blocked the table.
        primitive: usize,
    },
    /// A primitive did not have the number of parameters the world expects.
    MalformedPrimitive {
        /// Index of the offending primitive.
        primitive: usize,
        /// Parameters the world expects.
        expected: usize,
        /// Parameters it had.
        found: usize,
    },
}

impl std::fmt::Display for Cancellation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Collision {
                primitive,
                link,
                with,
            } => write!(f, "primitive {primitive}: {link} collided with the {with}"),
            Self::TableBlocked { primitive } => {
                write!(f, "primitive {primitive}: the table blocked")
            }
            Self::MalformedPrimitive {
                primitive,
                expected,
                found,
            } => write!(
                f,
                "primitive {primitive}: {found} parameters where the world takes {expected}"
            ),
        }
    }
}

/// The result of executing a complex policy: per outcome space (in the world's order) the
/// point reached, if any, and the cancellation, if there was one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// One entry per outcome space; `None` where the space was not reached.
    pub points: Vec<Option<Vec<Real>>>,
    /// Set when the policy was cancelled; then every point is `None`.
    pub cancelled: Option<Cancellation>,
    /// Robot time of what was executed, seconds, in worlds that know it (SPEC 1.3: the
    /// time the real arm needs within its joint velocity limits); information for the
    /// operator, not a learning cost.
    #[serde(default)]
    pub duration_s: Option<Real>,
}

impl Outcome {
    /// An outcome that reached nothing because the policy was cancelled.
    pub fn cancelled(space_count: usize, why: Cancellation) -> Self {
        Self {
            points: vec![None; space_count],
            cancelled: Some(why),
            duration_s: None,
        }
    }

    /// The point reached in space `space`, if any.
    pub fn point(&self, space: usize) -> Option<&[Real]> {
        self.points.get(space).and_then(|p| p.as_deref())
    }

    /// The spaces this outcome reached, each with its point.
    pub fn reached_points(&self) -> impl Iterator<Item = (usize, &[Real])> + '_ {
        self.points
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.as_deref().map(|point| (i, point)))
    }

    /// Indices of the spaces this outcome reached.
    pub fn reached_spaces(&self) -> impl Iterator<Item = usize> + '_ {
        self.points
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.as_ref().map(|_| i))
    }
}
