//! What the keys go to (the mode) and which panel has the focus.

use crate::console::form::Form;
use crate::console::load_request::LoadRequest;

/// The panels `Tab` cycles through (the reduced layout shows one of them beside the map).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Panel {
    /// The interest map.
    #[default]
    Interest,
    /// Strategy choices.
    Strategies,
    /// The errors chart.
    Errors,
    /// The event log.
    Log,
}

impl Panel {
    /// The panel after this one.
    pub fn next(self) -> Self {
        match self {
            Self::Interest => Self::Strategies,
            Self::Strategies => Self::Errors,
            Self::Errors => Self::Log,
            Self::Log => Self::Interest,
        }
    }

    /// The panel before this one.
    pub fn previous(self) -> Self {
        match self {
            Self::Interest => Self::Log,
            Self::Strategies => Self::Interest,
            Self::Errors => Self::Strategies,
            Self::Log => Self::Errors,
        }
    }
}

/// A path typed for saving as or loading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathPurpose {
    /// Save as.
    SaveAs,
    /// Load.
    Load,
}

/// What the operator confirms.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Confirm {
    /// Loading this save discards the unsaved episodes.
    Load(LoadRequest),
    /// Quitting (the run is saved on quit; the question is whether to stop).
    Quit,
}

/// What the keys go to.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Mode {
    /// The panels.
    #[default]
    Normal,
    /// The help screen.
    Help,
    /// The answer or injection form.
    Form(Form),
    /// The command line, with the last error.
    CommandLine(String, Option<String>),
    /// A path being typed, with the last error.
    Path(PathPurpose, String, Option<String>),
    /// The menu of request rules `r` opens: nothing changes until one is chosen.
    RuleMenu,
    /// A question waiting for y or n.
    Confirm(Confirm),
}
