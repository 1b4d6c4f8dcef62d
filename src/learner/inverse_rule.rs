//! Which entries the inverse model L compares (SPEC 2.1): a scenario option, written
//! `inverse: Nearest(k: 10)` (the default) or `inverse: WholeMemory`.

use serde::{Deserialize, Serialize};

/// How many nearest entries [`InverseRule::Nearest`] compares by default (SPEC 2.1).
pub const DEFAULT_NEAREST: usize = 10;

/// The entries among which L(w) takes the one of lowest performance max(d, 0.01) * gamma^n.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum InverseRule {
    /// SPEC 2.1's rule: the entries (episodes) whose outcomes are the `k` nearest to w in
    /// w's space. An outcome reached by several episodes counts once per episode, and the
    /// episodes of the outcome that completes the count are all compared (they are equally
    /// near), so ties at the k-th distance are never broken by age.
    Nearest {
        /// At least 1.
        k: usize,
    },
    /// The exact minimum over every entry of w's space, however far: the rule this code
    /// used until SPEC 2.1 was corrected, kept to measure against it (`docs/learner.md`).
    WholeMemory,
}

impl Default for InverseRule {
    fn default() -> Self {
        Self::Nearest { k: DEFAULT_NEAREST }
    }
}

impl InverseRule {
    /// What is wrong with the rule's value, for a scenario's message; `None` if usable.
    pub fn problem(&self) -> Option<String> {
        match self {
            Self::Nearest { k: 0 } => Some(
                "Nearest(k: 0) is out of range: L compares at least 1 nearest entry; write \
                 Nearest(k: 10) (the default) or WholeMemory"
                    .to_string(),
            ),
            _ => None,
        }
    }
}
