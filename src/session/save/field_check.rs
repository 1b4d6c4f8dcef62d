//! The checks every part of a save is made of: a point of an outcome space, a list of the
//! world's length, finite numbers, a strategy of the scenario's algorithm. Each names the
//! save file and the field it looks at, so the part checks only say where to look.

use crate::learner::Strategy;
use crate::math::Real;
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_world::SaveWorld;

/// The largest normalised coordinate of an outcome or goal, in space widths from the
/// space's lower bound: outcomes may fall outside their space, but not a million widths
/// away, and beyond it squared distances overflow.
pub const MAX_UNIT: Real = 1e6;

/// Field checks against one world, for one save file.
pub(crate) struct FieldCheck<'a> {
    /// The save, as messages name it.
    pub file: &'a str,
    /// The world the save must fit.
    pub world: &'a SaveWorld,
}

impl FieldCheck<'_> {
    /// A strategy the world's algorithm uses (with a teacher it has).
    pub fn strategy(&self, field: &str, strategy: Strategy) -> Result<(), SaveCheckError> {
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

    /// A point of space `space`: the space exists, the point has its dimensions, finite
    /// values, and lies within [`MAX_UNIT`] widths of it.
    pub fn space_point(
        &self,
        field: &str,
        space: usize,
        point: &[Real],
    ) -> Result<(), SaveCheckError> {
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

    /// A list of `expected` values.
    pub fn dimension(
        &self,
        field: &str,
        expected: usize,
        found: usize,
    ) -> Result<(), SaveCheckError> {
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

    /// Numbers that are all finite.
    pub fn finite(&self, field: &str, values: &[Real]) -> Result<(), SaveCheckError> {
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
