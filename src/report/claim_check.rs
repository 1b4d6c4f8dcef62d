//! A claim of the paper checked against the runs: holds, partly, does not hold, or cannot
//! be checked (the runs it needs are missing), with the numbers it rests on.

use std::fmt;

/// How a claim fares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every part holds.
    Holds,
    /// Some parts hold, some do not.
    Partly,
    /// No part holds.
    DoesNotHold,
    /// The runs it needs are not in the report.
    CannotCheck,
}

impl Verdict {
    /// The verdict of a claim made of parts that each hold or not.
    pub fn of_parts(parts: &[bool]) -> Self {
        match parts.iter().filter(|&&p| p).count() {
            _ if parts.is_empty() => Self::CannotCheck,
            n if n == parts.len() => Self::Holds,
            0 => Self::DoesNotHold,
            _ => Self::Partly,
        }
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Holds => "holds",
            Self::Partly => "holds in part",
            Self::DoesNotHold => "does not hold",
            Self::CannotCheck => "cannot be checked",
        })
    }
}

/// One part of a claim: the paper's words it tests, what was tested with its numbers, and
/// whether it holds.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimPart {
    /// The paper's words (section IV) the part tests, quoted in the report.
    pub words: &'static str,
    /// What the part tests and the numbers measured.
    pub text: String,
    /// Whether it holds.
    pub holds: bool,
}

impl ClaimPart {
    /// A part testing the paper's `words`.
    pub fn new(words: &'static str, text: String, holds: bool) -> Self {
        Self { words, text, holds }
    }
}

/// A claim checked.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimCheck {
    /// Its number in `docs/results/paper-claims.md` (1 to 5).
    pub number: usize,
    /// The claim, as the paper makes it.
    pub claim: &'static str,
    /// How it fares.
    pub verdict: Verdict,
    pub parts: Vec<ClaimPart>,
    /// Why it cannot be checked, or figures that explain a difference (diagnostics).
    pub notes: Vec<String>,
}

impl ClaimCheck {
    /// A claim whose runs are missing.
    pub fn cannot(number: usize, claim: &'static str, why: String) -> Self {
        Self {
            number,
            claim,
            verdict: Verdict::CannotCheck,
            parts: Vec::new(),
            notes: vec![why],
        }
    }

    /// A claim made of `parts`.
    pub fn of(
        number: usize,
        claim: &'static str,
        parts: Vec<ClaimPart>,
        notes: Vec<String>,
    ) -> Self {
        let holds: Vec<bool> = parts.iter().map(|p| p.holds).collect();
        Self {
            number,
            claim,
            verdict: Verdict::of_parts(&holds),
            parts,
            notes,
        }
    }
}
