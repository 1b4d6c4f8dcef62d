//! Checks of a save's interest model: its (space, strategy) pairs are those of the
//! scenario's algorithm, one region tree each, and every tree keeps the invariants its walk
//! relies on. An edited algorithm shows here as itself (exploration indexed the teachers
//! with it); a split to a region before its parent made `add` loop for ever.

use crate::session::save::field_check::FieldCheck;
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_record::SaveRecord;
use crate::space::OutcomeSpace;

/// The interest model's pairs and region trees fit the world's algorithm and spaces.
pub(crate) fn check_interest(
    check: &FieldCheck<'_>,
    record: &SaveRecord,
) -> Result<(), SaveCheckError> {
    let interest = &record.state.interest;
    let expected = check.world.interest_pairs();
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
            file: check.file.to_string(),
            algorithm: check.world.algorithm.name().to_string(),
            reason,
        });
    }
    let trees = interest.trees();
    if trees.len() != expected.len() {
        return Err(SaveCheckError::Dimension {
            file: check.file.to_string(),
            field: "state.interest.trees".to_string(),
            expected: expected.len(),
            found: trees.len(),
        });
    }
    for (tree, ((space, _), regions)) in expected.iter().zip(trees).enumerate() {
        let dims = check.world.spaces.get(*space).map_or(0, OutcomeSpace::dims);
        regions
            .check(dims)
            .map_err(|fault| SaveCheckError::RegionTree {
                file: check.file.to_string(),
                tree,
                region: fault.region,
                reason: fault.reason,
            })?;
    }
    Ok(())
}
