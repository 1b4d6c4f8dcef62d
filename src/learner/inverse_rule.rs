//! Which entries the inverse model L compares (SPEC 2.1): a scenario option, written
//! `inverse: WholeMemory` (the default) or `inverse: Nearest(k: 10)`.
//!
//! The default is SPEC 2.1's allowed departure, chosen on the corrected world by measure
//! (`docs/learner.md`, three seeds of 25,000 SGIM-PB episodes): with `WholeMemory` policy
//! sizes level off (6.0-6.2 primitives on average over the last 5,000 episodes, against
//! 6.9-9.5 and still growing with `Nearest(k: 10)`) and L's Omega0 policies are of 1-2
//! primitives for 81-87% of the benchmark (54-61%); final nn errors are the same
//! (0.0375 against 0.0380). `Nearest` keeps L local: its exec errors on Omega0-Omega2 are
//! 9-16% lower.

use serde::{Deserialize, Serialize};

/// The k of SPEC 2.1's rule, `Nearest(k: 10)`.
pub const DEFAULT_NEAREST: usize = 10;

/// The entries among which L(w) takes the one of lowest performance max(d, 0.01) * gamma^n.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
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
    /// The exact minimum over every entry of w's space, however far (module docs): the
    /// default.
    #[default]
    WholeMemory,
}

impl InverseRule {
    /// What is wrong with the rule's value, for a scenario's message; `None` if usable.
    pub fn problem(&self) -> Option<String> {
        match self {
            Self::Nearest { k: 0 } => Some(
                "Nearest(k: 0) is out of range: L compares at least 1 nearest entry; write \
                 Nearest(k: 10) or WholeMemory (the default)"
                    .to_string(),
            ),
            _ => None,
        }
    }
}
