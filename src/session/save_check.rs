//! A save is checked against its world before anything is built from it (issue 7: loaded
//! data checked, never trusted). Its text parsing and checksums say the file is what was
//! written; these checks say that what was written can be used: every outcome, goal,
//! procedure step and primitive has the world's dimensions and finite values, every space
//! and teacher index is in range, the region trees are the algorithm's and walk to a leaf,
//! the evaluations and the open request fit the memory. The memory's indices, the region
//! trees and the strategies index with these values unchecked, so each check here closes a
//! panic or a hang that a one-token edit of a save once caused.

use crate::eval::evaluation::Evaluation;
use crate::learner::{Episode, OperatorRequest, Strategy};
use crate::math::Real;
use crate::session::save_check_error::SaveCheckError;
use crate::session::save_record::SaveRecord;
use crate::session::save_world::SaveWorld;
use crate::session::scenario::Scenario;
use crate::space::OutcomeSpace;

/// The largest normalised coordinate of an outcome or goal, in space widths from the
/// space's lower bound: outcomes may fall outside their space, but not a million widths
/// away, and beyond it squared distances overflow.
pub const MAX_UNIT: Real = 1e6;

/// Re-runs the checks a scenario file passes on the scenario a save holds.
pub fn check_settings(scenario: &Scenario, file: &str) -> Result<(), SaveCheckError> {
    match scenario.problem() {
        Some(problem) => Err(SaveCheckError::Settings {
            file: file.to_string(),
            field: problem.field,
            message: problem.message,
        }),
        None => Ok(()),
    }
}

/// Checks a save's state and evaluations against the world of its scenario.
pub fn check_save(
    record: &SaveRecord,
    world: &SaveWorld,
    file: &str,
) -> Result<(), SaveCheckError> {
    let check = Checker { file, world };
    check.spaces(&record.state.memory.spaces)?;
    // The trees first: an edited algorithm shows there as itself, in the episodes only as
    // a strategy out of place.
    check.interest(record)?;
    for (number, episode) in record.state.memory.episodes.iter().enumerate() {
        check.episode(number, episode)?;
    }
    if let Some(request) = &record.state.pending {
        check.pending(request)?;
    }
    let episodes = record.state.memory.episodes.len();
    let mut previous = 0;
    for (index, evaluation) in record.evaluations.iter().enumerate() {
        check.evaluation(index, evaluation, episodes, previous)?;
        previous = evaluation.episode;
    }
    Ok(())
}

struct Checker<'a> {
    file: &'a str,
    world: &'a SaveWorld,
}

impl Checker<'_> {
    fn spaces(&self, saved: &[OutcomeSpace]) -> Result<(), SaveCheckError> {
        let world = &self.world.spaces;
        let reason = if saved.len() != world.len() {
            format!("{} spaces where the world has {}", saved.len(), world.len())
        } else if let Some((index, (s, w))) = saved
            .iter()
            .zip(world)
            .enumerate()
            .find(|(_, (s, w))| s != w)
        {
            format!(
                "space {index} is {} {:?} to {:?} where the world's {} is {:?} to {:?}",
                s.name, s.lower, s.upper, w.name, w.lower, w.upper
            )
        } else {
            return Ok(());
        };
        Err(SaveCheckError::Spaces {
            file: self.file.to_string(),
            reason,
        })
    }

    fn episode(&self, number: usize, episode: &Episode) -> Result<(), SaveCheckError> {
        let at = format!("state.memory.episodes[{number}]");
        self.strategy(&format!("{at}.strategy"), episode.strategy)?;
        if let Some(goal) = &episode.goal {
            let field = format!("{at}.goal.goal");
            self.space_point(&field, goal.goal.space, &goal.goal.point)?;
        }
        if let Some(procedure) = &episode.procedure {
            for (step, part) in procedure.0.iter().enumerate() {
                let field = format!("{at}.procedure[{step}]");
                self.space_point(&field, part.space, &part.point)?;
            }
        }
        for (index, primitive) in episode.policy.primitives().iter().enumerate() {
            let field = format!("{at}.policy[{index}]");
            self.dimension(&field, self.world.primitive_dims, primitive.0.len())?;
            self.finite(&field, &primitive.0)?;
        }
        let outcome = &episode.outcome;
        let points = format!("{at}.outcome.points");
        self.dimension(&points, self.world.spaces.len(), outcome.points.len())?;
        for (space, point) in outcome.points.iter().enumerate() {
            if let Some(point) = point {
                self.space_point(&format!("{points}[{space}]"), space, point)?;
            }
        }
        if let Some(seconds) = outcome.duration_s {
            self.finite(&format!("{at}.outcome.duration_s"), &[seconds])?;
        }
        Ok(())
    }

    fn strategy(&self, field: &str, strategy: Strategy) -> Result<(), SaveCheckError> {
        if self.world.allows(strategy) {
            return Ok(());
        }
        Err(SaveCheckError::Strategy {
            file: self.file.to_string(),
            field: field.to_string(),
            strategy: format!("{strategy:?}"),
            algorithm: self.world.algorithm.name().to_string(),
        })
    }

    fn interest(&self, record: &SaveRecord) -> Result<(), SaveCheckError> {
        let interest = &record.state.interest;
        let expected = self.world.interest_pairs();
        let found = interest.pairs();
        let reason = if found.len() != expected.len() {
            Some(format!(
                "{} (space, strategy) pairs where {} are expected",
                found.len(),
                expected.len()
            ))
        } else {
            found
                .iter()
                .zip(&expected)
                .position(|(f, e)| f != e)
                .map(|i| {
                    format!(
                        "pair {i} is {:?} where {:?} is expected",
                        found[i], expected[i]
                    )
                })
        };
        if let Some(reason) = reason {
            return Err(SaveCheckError::Algorithm {
                file: self.file.to_string(),
                algorithm: self.world.algorithm.name().to_string(),
                reason,
            });
        }
        let trees = interest.trees();
        if trees.len() != expected.len() {
            return Err(SaveCheckError::Dimension {
                file: self.file.to_string(),
                field: "state.interest.trees".to_string(),
                expected: expected.len(),
                found: trees.len(),
            });
        }
        for (tree, ((space, _), regions)) in expected.iter().zip(trees).enumerate() {
            let dims = self.world.spaces.get(*space).map_or(0, OutcomeSpace::dims);
            regions
                .check(dims)
                .map_err(|fault| SaveCheckError::RegionTree {
                    file: self.file.to_string(),
                    tree,
                    region: fault.region,
                    reason: fault.reason,
                })?;
        }
        Ok(())
    }

    fn pending(&self, request: &OperatorRequest) -> Result<(), SaveCheckError> {
        let operator = matches!(
            request.strategy,
            Strategy::OperatorPolicy | Strategy::OperatorProcedure
        );
        if !operator || !self.world.strategies.contains(&request.strategy) {
            return Err(SaveCheckError::Pending {
                file: self.file.to_string(),
                reason: format!(
                    "a request of {:?}, which {} does not ask here (operator strategies: {})",
                    request.strategy,
                    self.world.algorithm.name(),
                    if self.world.strategies.contains(&Strategy::OperatorPolicy) {
                        "on"
                    } else {
                        "off"
                    }
                ),
            });
        }
        self.space_point(
            "state.pending.goal",
            request.goal.space,
            &request.goal.point,
        )
    }

    fn evaluation(
        &self,
        index: usize,
        evaluation: &Evaluation,
        episodes: usize,
        previous: usize,
    ) -> Result<(), SaveCheckError> {
        let fault = |reason: String| {
            Err(SaveCheckError::Evaluation {
                file: self.file.to_string(),
                index,
                reason,
            })
        };
        if evaluation.episode > episodes {
            return fault(format!(
                "made at episode {} of a memory of {episodes}",
                evaluation.episode
            ));
        }
        if evaluation.episode < previous {
            return fault(format!(
                "made at episode {}, before the one before it ({previous})",
                evaluation.episode
            ));
        }
        let field = format!("evaluations[{index}]");
        let spaces = self.world.spaces.len();
        self.dimension(
            &format!("{field}.per_space"),
            spaces,
            evaluation.per_space.len(),
        )?;
        self.dimension(
            &format!("{field}.per_space_raw"),
            spaces,
            evaluation.per_space_raw.len(),
        )?;
        self.finite(&format!("{field}.global"), &[evaluation.global])?;
        // A space's error is NaN when the benchmark has no point of it (not evaluated,
        // `eval::evaluation::NOT_EVALUATED`); an infinite error is never made.
        let evaluated = |values: &[Real]| -> Vec<Real> {
            values.iter().copied().filter(|v| !v.is_nan()).collect()
        };
        self.finite(
            &format!("{field}.per_space"),
            &evaluated(&evaluation.per_space),
        )?;
        self.finite(
            &format!("{field}.per_space_raw"),
            &evaluated(&evaluation.per_space_raw),
        )
    }

    /// A point of space `space`: the space exists, the point has its dimensions, finite
    /// values, and lies within [`MAX_UNIT`] widths of it.
    fn space_point(&self, field: &str, space: usize, point: &[Real]) -> Result<(), SaveCheckError> {
        let Some(spec) = self.world.spaces.get(space) else {
            return Err(SaveCheckError::SpaceIndex {
                file: self.file.to_string(),
                field: field.to_string(),
                index: space,
                count: self.world.spaces.len(),
            });
        };
        self.dimension(field, spec.dims(), point.len())?;
        self.finite(field, point)?;
        let unit = spec.normalise(point);
        if let Some((value, _)) = point
            .iter()
            .zip(&unit)
            .find(|(_, u)| u.is_nan() || u.abs() > MAX_UNIT)
        {
            return Err(SaveCheckError::OutOfRange {
                file: self.file.to_string(),
                field: field.to_string(),
                value: *value,
                range: format!("within {MAX_UNIT:e} widths of {}", spec.name),
            });
        }
        Ok(())
    }

    fn dimension(&self, field: &str, expected: usize, found: usize) -> Result<(), SaveCheckError> {
        if expected == found {
            return Ok(());
        }
        Err(SaveCheckError::Dimension {
            file: self.file.to_string(),
            field: field.to_string(),
            expected,
            found,
        })
    }

    fn finite(&self, field: &str, values: &[Real]) -> Result<(), SaveCheckError> {
        match values.iter().find(|x| !x.is_finite()) {
            Some(value) => Err(SaveCheckError::NotFinite {
                file: self.file.to_string(),
                field: field.to_string(),
                value: *value,
            }),
            None => Ok(()),
        }
    }
}
