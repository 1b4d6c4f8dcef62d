//! A name that is neither evaluation mode.

use thiserror::Error;

/// The name given, which is neither `nn` nor `exec`.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("unknown evaluation mode `{0}`; expected nn or exec")]
pub struct UnknownEvaluationModeError(pub String);
