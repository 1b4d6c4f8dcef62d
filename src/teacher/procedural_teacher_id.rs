//! Which procedural teacher (SPEC 2.4): one of the four, by number. Scripts, journals and
//! the console name a teacher to answer requests (`Teacher("ProceduralTeacher3")`); the
//! name is checked once, when it is read, so nothing downstream handles a teacher that does
//! not exist.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::teacher::unknown_teacher_error::UnknownTeacherError;

/// How many procedural teachers there are.
pub const PROCEDURAL_TEACHER_COUNT: usize = 4;

/// One of `ProceduralTeacher1` to `ProceduralTeacher4`; written and read as its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct ProceduralTeacherId(usize);

impl ProceduralTeacherId {
    /// The teacher numbered `number` (1 to 4), if there is one.
    pub fn new(number: usize) -> Option<Self> {
        (1..=PROCEDURAL_TEACHER_COUNT)
            .contains(&number)
            .then_some(Self(number))
    }

    /// The teacher whose rule serves the space of this index (1 to 4: `omega1` to
    /// `omega4`), as the paper pairs them.
    pub fn for_space(space: usize) -> Option<Self> {
        Self::new(space)
    }

    /// All four, in order.
    pub fn all() -> impl Iterator<Item = Self> {
        (1..=PROCEDURAL_TEACHER_COUNT).map(Self)
    }

    /// Its number, 1 to 4.
    pub fn number(self) -> usize {
        self.0
    }

    /// Its index among the teachers, 0 to 3.
    pub fn index(self) -> usize {
        self.0 - 1
    }

    /// The next teacher, none after the fourth.
    pub fn next(self) -> Option<Self> {
        Self::new(self.0 + 1)
    }
}

impl fmt::Display for ProceduralTeacherId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "ProceduralTeacher{}", self.0)
    }
}

impl FromStr for ProceduralTeacherId {
    type Err = UnknownTeacherError;

    /// `ProceduralTeacher1` to `ProceduralTeacher4`.
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        name.strip_prefix("ProceduralTeacher")
            .filter(|digits| digits.len() == 1)
            .and_then(|digits| digits.parse().ok())
            .and_then(Self::new)
            .ok_or_else(|| UnknownTeacherError(name.to_string()))
    }
}

impl TryFrom<String> for ProceduralTeacherId {
    type Error = UnknownTeacherError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        name.parse()
    }
}

impl From<ProceduralTeacherId> for String {
    fn from(id: ProceduralTeacherId) -> Self {
        id.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back_as_the_same_teacher_and_nothing_else_reads() {
        for id in ProceduralTeacherId::all() {
            assert_eq!(id.to_string().parse::<ProceduralTeacherId>(), Ok(id));
        }
        for bad in [
            "ProceduralTeacher0",
            "ProceduralTeacher5",
            "ProceduralTeacher12",
            "Nobody",
            "",
        ] {
            assert_eq!(
                bad.parse::<ProceduralTeacherId>(),
                Err(UnknownTeacherError(bad.to_string()))
            );
        }
    }

    #[test]
    fn a_script_names_a_teacher_as_before_and_an_unknown_one_is_refused_when_read() {
        let id: ProceduralTeacherId = ron::from_str("\"ProceduralTeacher3\"").unwrap();
        assert_eq!(id.number(), 3);
        assert_eq!(ron::to_string(&id).unwrap(), "\"ProceduralTeacher3\"");
        let error = ron::from_str::<ProceduralTeacherId>("\"Nobody\"").unwrap_err();
        assert!(
            error
                .to_string()
                .contains("no procedural teacher is named \"Nobody\""),
            "{error}"
        );
    }
}
