//! Serde helpers that refuse out-of-range settings while parsing, so that the RON reader
//! reports the file, line and column of the bad value.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer};

use crate::math::{Real, Vector3};

/// A finite number greater than zero.
pub fn positive<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: expected a number greater than 0"
        )))
    }
}

/// A finite number.
pub fn finite<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: expected a finite number"
        )))
    }
}

/// A finite number at least zero.
pub fn non_negative<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: expected a number of at least 0"
        )))
    }
}

/// A step count between 1 and 10,000.
pub fn step_count<'de, D: Deserializer<'de>>(deserializer: D) -> Result<usize, D::Error> {
    let value = usize::deserialize(deserializer)?;
    if (1..=10_000).contains(&value) {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: expected between 1 and 10000 steps"
        )))
    }
}

/// A vector of three finite numbers greater than zero.
pub fn positive_vector<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vector3, D::Error> {
    let value = <[Real; 3]>::deserialize(deserializer)?;
    if value.iter().all(|v| v.is_finite() && *v > 0.0) {
        Ok(Vector3::from(value))
    } else {
        Err(D::Error::custom(format!(
            "{value:?} is out of range: expected three numbers greater than 0"
        )))
    }
}

/// A vector of three finite numbers.
pub fn finite_vector<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vector3, D::Error> {
    let value = <[Real; 3]>::deserialize(deserializer)?;
    if value.iter().all(|v| v.is_finite()) {
        Ok(Vector3::from(value))
    } else {
        Err(D::Error::custom(format!(
            "{value:?} is out of range: expected three finite numbers"
        )))
    }
}
