//! A name that is none of the procedural teachers.

use thiserror::Error;

/// The name given, which names no procedural teacher.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error(
    "no procedural teacher is named {0:?}; the teachers are ProceduralTeacher1, ProceduralTeacher2, ProceduralTeacher3, ProceduralTeacher4"
)]
pub struct UnknownTeacherError(pub String);
