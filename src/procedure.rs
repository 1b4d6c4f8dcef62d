//! Procedures: sequences of outcomes, each in its own space (SPEC 2.2). Below the learner
//! and the teachers alike: procedural teachers make them, the learner adapts them.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::space::OutcomeSpace;

/// One step of a procedure: an outcome to reach, in space `space`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProcedureStep {
    /// Index of the outcome space.
    pub space: usize,
    /// The outcome, in the space's own units.
    pub point: Vec<Real>,
}

/// A procedure w_1 (+) w_2 (+) ...: any number of steps (exploration builds size 2).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Procedure(pub Vec<ProcedureStep>);

impl Procedure {
    /// A size-2 procedure.
    pub fn pair(first: (usize, Vec<Real>), second: (usize, Vec<Real>)) -> Self {
        Self(vec![
            ProcedureStep {
                space: first.0,
                point: first.1,
            },
            ProcedureStep {
                space: second.0,
                point: second.1,
            },
        ])
    }

    /// The spaces of its steps (its procedure space).
    pub fn spaces(&self) -> Vec<usize> {
        self.0.iter().map(|s| s.space).collect()
    }

    /// All steps' points normalised and concatenated (the regression's coordinates).
    pub fn normalised(&self, spaces: &[OutcomeSpace]) -> Vec<Real> {
        self.0
            .iter()
            .flat_map(|s| spaces[s.space].normalise(&s.point))
            .collect()
    }

    /// The procedure of the given spaces from concatenated normalised coordinates, clipped
    /// to the spaces' bounds.
    pub fn from_normalised(spaces: &[OutcomeSpace], kinds: &[usize], unit: &[Real]) -> Self {
        let mut offset = 0;
        let steps = kinds
            .iter()
            .map(|&space| {
                let dims = spaces[space].dims();
                let clipped: Vec<Real> = unit[offset..offset + dims]
                    .iter()
                    .map(|u| u.clamp(0.0, 1.0))
                    .collect();
                offset += dims;
                ProcedureStep {
                    space,
                    point: spaces[space].denormalise(&clipped).into_vec(),
                }
            })
            .collect();
        Self(steps)
    }

    /// `space:coords|space:coords`, as `episodes.csv` writes it.
    pub fn to_field(&self, spaces: &[OutcomeSpace]) -> String {
        self.0
            .iter()
            .map(|s| {
                format!(
                    "{}:{}",
                    spaces[s.space].name,
                    crate::space::format_point(&s.point)
                )
            })
            .collect::<Vec<_>>()
            .join("|")
    }
}
