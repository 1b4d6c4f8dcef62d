//! Serde helpers that refuse out-of-range settings while parsing, so that the RON reader
//! reports the file, line and column of the bad value.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer};

use crate::math::{Real, Vector3};

/// The largest magnitude of any physical quantity of a scenario's world or of a URDF
/// (metres, degrees, radians, the DMP's constants): far beyond any arm or table, small
/// enough that every quantity derived from them (squares, sums, ranges, normalisations)
/// stays finite (issue 21: a table of width 10^155 wrote `inf` into `eval.csv`, joint
/// limits of +-1.7e308 panicked in the collision model).
pub const MAX_MAGNITUDE: Real = 1e6;

/// A number as a message shows it: in exponent form when huge (`1e155`, not 156 digits).
fn shown(value: Real) -> String {
    if value.is_finite() && value.abs() >= 1e7 {
        format!("{value:e}")
    } else {
        value.to_string()
    }
}

/// Whether `value` is a finite number of at most [`MAX_MAGNITUDE`] in magnitude.
pub fn bounded(value: Real) -> bool {
    value.is_finite() && value.abs() <= MAX_MAGNITUDE
}

/// A number greater than zero, at most [`MAX_MAGNITUDE`].
pub fn positive<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if bounded(value) && value > 0.0 {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{} is out of range: expected a number greater than 0 and at most {MAX_MAGNITUDE}",
            shown(value)
        )))
    }
}

/// A number between -[`MAX_MAGNITUDE`] and [`MAX_MAGNITUDE`].
pub fn finite<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if bounded(value) {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{} is out of range: expected a number between -{MAX_MAGNITUDE} and {MAX_MAGNITUDE}",
            shown(value)
        )))
    }
}

/// A finite number, given bare (`surface_z: -0.1`) for an optional setting.
pub fn some_finite<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Real>, D::Error> {
    finite(deserializer).map(Some)
}

/// A boolean, given bare (`left_arm: false`) for an optional setting.
pub fn some_bool<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<bool>, D::Error> {
    bool::deserialize(deserializer).map(Some)
}

/// An optional setting written bare, as it is read (skipped when `None`).
pub fn bare_some<S: serde::Serializer, T: serde::Serialize>(
    value: &Option<T>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    match value {
        Some(value) => value.serialize(serializer),
        None => serializer.serialize_none(),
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

/// The largest mimicry noise a scenario may set: half the normalised range of a parameter,
/// beyond which a repetition keeps nothing of its demonstration.
pub const MAX_MIMICRY_NOISE: Real = 1.0;

/// A mimicry noise: a finite number between 0 and [`MAX_MIMICRY_NOISE`].
pub fn mimicry_noise<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Real, D::Error> {
    let value = Real::deserialize(deserializer)?;
    if value.is_finite() && (0.0..=MAX_MIMICRY_NOISE).contains(&value) {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "mimicry_noise {value} is out of range: expected a noise between 0 and {MAX_MIMICRY_NOISE} (normalised units)"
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
    if value.iter().all(|v| bounded(*v) && *v > 0.0) {
        Ok(Vector3::from(value))
    } else {
        Err(D::Error::custom(format!(
            "{value:?} is out of range: expected three numbers greater than 0 and at most {MAX_MAGNITUDE}"
        )))
    }
}

/// A vector of three finite numbers.
pub fn finite_vector<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vector3, D::Error> {
    let value = <[Real; 3]>::deserialize(deserializer)?;
    if value.iter().all(|v| bounded(*v)) {
        Ok(Vector3::from(value))
    } else {
        Err(D::Error::custom(format!(
            "{value:?} is out of range: expected three numbers between -{MAX_MAGNITUDE} and {MAX_MAGNITUDE}"
        )))
    }
}

/// Values made of numbers, so that one helper can refuse any non-finite one among them.
pub trait Numbers {
    /// Whether every number in the value is finite and at most [`MAX_MAGNITUDE`] in
    /// magnitude.
    fn all_finite(&self) -> bool;
}

impl Numbers for Real {
    fn all_finite(&self) -> bool {
        bounded(*self)
    }
}

impl<T: Numbers, const N: usize> Numbers for [T; N] {
    fn all_finite(&self) -> bool {
        self.iter().all(Numbers::all_finite)
    }
}

impl<T: Numbers> Numbers for Vec<T> {
    fn all_finite(&self) -> bool {
        self.iter().all(Numbers::all_finite)
    }
}

/// Numbers (one, an array, a list, nested) that are all finite.
pub fn all_finite<'de, D, T>(deserializer: D) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de> + Numbers + std::fmt::Debug,
{
    let value = T::deserialize(deserializer)?;
    if value.all_finite() {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value:?} is out of range: expected numbers between -{MAX_MAGNITUDE} and {MAX_MAGNITUDE}"
        )))
    }
}

/// Most primitives a random policy may have: beyond this, an episode's cost explodes for
/// no use (the paper's random policies have 1 to 4).
pub const MAX_RANDOM_PRIMITIVES: usize = 64;

/// The largest episode budget a run may be given (by a scenario, `--episodes`, an operator
/// action or a save): about 300 hours of learning at the default world's pace, far beyond
/// any experiment, and small enough that a budget edited to 2^64 - 1 is refused instead of
/// running for ever.
pub const MAX_EPISODES: usize = 100_000_000;

/// Most box obstacles a scenario may declare: each is tested against every shape of the
/// arm at every step and in each of the collision model's 10,000 set-up postures, so the
/// cost of a run grows with their number (a scenario of 64 MiB holds a million).
pub const MAX_OBSTACLES: usize = 64;

/// Most package folders a scenario may name: each mesh name is looked up in every one.
pub const MAX_PACKAGE_PATHS: usize = 64;

/// A scenario's obstacles, at most [`MAX_OBSTACLES`] of them.
pub fn obstacle_list<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    deserializer: D,
) -> Result<Vec<T>, D::Error> {
    list_at_most(deserializer, MAX_OBSTACLES, "obstacles")
}

/// A scenario's package folders, at most [`MAX_PACKAGE_PATHS`] of them.
pub fn package_path_list<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    deserializer: D,
) -> Result<Vec<T>, D::Error> {
    list_at_most(deserializer, MAX_PACKAGE_PATHS, "package paths")
}

/// A list of at most `most` items (`what` names them in the refusal).
fn list_at_most<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    deserializer: D,
    most: usize,
    what: &str,
) -> Result<Vec<T>, D::Error> {
    let items = Vec::<T>::deserialize(deserializer)?;
    if items.len() <= most {
        Ok(items)
    } else {
        Err(D::Error::custom(format!(
            "{} {what}: a scenario may have at most {most}",
            items.len()
        )))
    }
}

/// A random policy's largest size, between 1 and [`MAX_RANDOM_PRIMITIVES`].
pub fn random_policy_size<'de, D: Deserializer<'de>>(deserializer: D) -> Result<usize, D::Error> {
    let value = usize::deserialize(deserializer)?;
    if (1..=MAX_RANDOM_PRIMITIVES).contains(&value) {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: a random policy has 1 to {MAX_RANDOM_PRIMITIVES} primitives"
        )))
    }
}

/// An episode count between 0 and [`MAX_EPISODES`].
pub fn episode_count<'de, D: Deserializer<'de>>(deserializer: D) -> Result<usize, D::Error> {
    let value = usize::deserialize(deserializer)?;
    if value <= MAX_EPISODES {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "{value} is out of range: expected at most {MAX_EPISODES} episodes"
        )))
    }
}

/// Most benchmark points an `exec` evaluation re-executes per space
/// (`evaluation.exec_sample`): every one is a whole policy run in the simulator, at every
/// evaluation, so the sample sets the cost of each. 10,000 is the largest space of the
/// built-in benchmark (`omega3`'s 10^4 cells), so it can still be executed whole; the cap
/// was 1,000,000, which with a 200,000-point `--benchmark` let one evaluation run
/// 200,000 policies (the episodes of a long run).
pub const MAX_EXEC_SAMPLE: usize = 10_000;

/// Benchmark points re-executed per space, between 1 and [`MAX_EXEC_SAMPLE`].
pub fn sample_size<'de, D: Deserializer<'de>>(deserializer: D) -> Result<usize, D::Error> {
    let value = usize::deserialize(deserializer)?;
    if (1..=MAX_EXEC_SAMPLE).contains(&value) {
        Ok(value)
    } else {
        Err(D::Error::custom(format!(
            "evaluation.exec_sample {value} is out of range: expected 1 to {MAX_EXEC_SAMPLE} points per space (each re-executed at every exec evaluation)"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    struct Settings {
        #[serde(deserialize_with = "all_finite")]
        centre: [Real; 2],
        #[serde(deserialize_with = "all_finite")]
        starts: [[Real; 2]; 2],
        #[serde(deserialize_with = "all_finite")]
        posture: Vec<Real>,
    }

    fn parse(text: &str) -> Result<Settings, String> {
        ron::from_str::<Settings>(text).map_err(|e| e.to_string())
    }

    #[test]
    fn any_non_finite_or_huge_number_in_an_array_or_list_is_refused() {
        let good = "(centre: (0.1, 0.2), starts: ((0.0, 0.0), (1.0, 1.0)), posture: [0.0, 1.0])";
        let parsed = parse(good).unwrap();
        assert_eq!(parsed.centre, [0.1, 0.2]);
        assert_eq!(parsed.starts[1], [1.0, 1.0]);
        assert_eq!(parsed.posture, vec![0.0, 1.0]);
        for bad in [
            "(centre: (NaN, 0.2), starts: ((0.0, 0.0), (1.0, 1.0)), posture: [0.0])",
            "(centre: (0.1, 0.2), starts: ((0.0, inf), (1.0, 1.0)), posture: [0.0])",
            "(centre: (0.1, 0.2), starts: ((0.0, 0.0), (1.0, 1.0)), posture: [0.0, -inf])",
            "(centre: (0.1, 2e6), starts: ((0.0, 0.0), (1.0, 1.0)), posture: [0.0])",
        ] {
            let error = parse(bad).unwrap_err();
            assert!(
                error.contains("expected numbers between -1000000 and 1000000"),
                "{error}"
            );
        }
    }
}
