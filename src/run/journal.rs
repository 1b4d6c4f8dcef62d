//! The operator journal of a console session (SPEC 3): every action applied, with the
//! episode count it was applied at, in the operator-script format, rewritten atomically
//! after each action, so `sgim run SCENARIO --operator operator_journal.ron` replays the
//! session exactly, even one that crashed.

use std::path::{Path, PathBuf};

use crate::run::output_error::OutputError;
use crate::session::operator_action::{AnswerRule, TimedAction};
use crate::session::operator_script::OperatorScript;
use crate::session::save::atomic_write::{WriteTarget, write_atomically};

/// The journal's file name in the run folder.
pub const JOURNAL_FILE: &str = "operator_journal.ron";

/// A journal being written.
#[derive(Clone, Debug)]
pub struct Journal {
    path: PathBuf,
    script: OperatorScript,
}

impl Journal {
    /// A journal in `folder` starting from `rule`, written at once (so a session that
    /// journals nothing still leaves its replayable script). An operator's journal is never
    /// replaced: when `folder` holds one (a run overwritten), this one goes beside it,
    /// `operator_journal.2.ron` and so on.
    pub fn start(folder: &Path, rule: AnswerRule) -> Result<Self, OutputError> {
        let journal = Self {
            path: free_journal_path(folder),
            script: OperatorScript::new(rule, Vec::new()),
        };
        journal.write()?;
        Ok(journal)
    }

    /// The journal of a run resumed in its own folder: the one already there, cut back to
    /// the actions at or before `episodes` (those after belong to a future the save never
    /// saw), so it still replays the whole run; a fresh one when there is none. One that is
    /// there but cannot be read is refused, naming it, and left as it is: it holds a
    /// person's teaching, which a fresh journal would hide (issue 21).
    pub fn resume(folder: &Path, rule: AnswerRule, episodes: usize) -> Result<Self, OutputError> {
        let path = latest_journal_path(folder);
        let script = match OperatorScript::from_file(&path) {
            Ok(script) => {
                let actions = script
                    .actions
                    .into_iter()
                    .filter(|a| a.episode <= episodes)
                    .collect();
                OperatorScript::new(script.answer, actions)
            }
            Err(_) if !path.exists() => return Self::start(folder, rule),
            Err(error) => {
                return Err(OutputError::UnreadableJournal {
                    path: path.display().to_string(),
                    reason: error.to_string(),
                });
            }
        };
        let journal = Self { path, script };
        journal.write()?;
        Ok(journal)
    }

    /// The journal's file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What it holds so far.
    pub fn script(&self) -> &OperatorScript {
        &self.script
    }

    /// Appends an action and rewrites the file.
    pub fn record(&mut self, action: TimedAction) -> Result<(), OutputError> {
        self.script.actions.push(action);
        self.write()
    }

    fn write(&self) -> Result<(), OutputError> {
        let text = ron::ser::to_string_pretty(&self.script, ron::ser::PrettyConfig::default())
            .map_err(|error| OutputError::Io {
                path: self.path.display().to_string(),
                source: std::io::Error::other(error),
            })?;
        let body = format!(
            "// The operator journal of a console session: replay it with\n// `sgim run SCENARIO --operator {JOURNAL_FILE}`.\n{text}\n"
        );
        let target = WriteTarget::check(&self.path).map_err(|source| OutputError::Write {
            path: self.path.display().to_string(),
            source,
        })?;
        write_atomically(&target, &[body.as_bytes()], false)
            .map(drop)
            .map_err(|source| OutputError::Write {
                path: self.path.display().to_string(),
                source,
            })
    }
}

/// Whether `name` is one of the journal files of [`journal_paths`]: what no save may
/// replace and no link may stand for.
pub(crate) fn is_journal_name(name: &str) -> bool {
    let stem = JOURNAL_FILE.trim_end_matches(".ron");
    let Some(middle) = name
        .strip_prefix(stem)
        .and_then(|rest| rest.strip_suffix(".ron"))
    else {
        return false;
    };
    middle.is_empty()
        || middle
            .strip_prefix('.')
            .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
}

/// The journals a folder may hold, in the order sessions start them:
/// `operator_journal.ron`, then `operator_journal.K.ron` for K from 2.
fn journal_paths(folder: &Path) -> impl Iterator<Item = PathBuf> + '_ {
    let stem = JOURNAL_FILE.trim_end_matches(".ron");
    std::iter::once(folder.join(JOURNAL_FILE))
        .chain((2..).map(move |k| folder.join(format!("{stem}.{k}.ron"))))
}

/// Where a new session's journal goes: the first of the folder's journal names free.
fn free_journal_path(folder: &Path) -> PathBuf {
    journal_paths(folder)
        .find(|path| !path.exists())
        .unwrap_or_else(|| folder.join(JOURNAL_FILE))
}

/// The journal of the run in the folder: the last one started (the one before the first
/// free name), so a run that replaced an older one never resumes into the older journal.
fn latest_journal_path(folder: &Path) -> PathBuf {
    let mut latest = folder.join(JOURNAL_FILE);
    for path in journal_paths(folder) {
        if !path.exists() {
            break;
        }
        latest = path;
    }
    latest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_session_journals_beside_an_old_journal_and_a_resume_takes_the_newest() {
        let dir = tempfile::tempdir().unwrap();
        let folder = dir.path();
        let first = Journal::start(folder, AnswerRule::Decline).unwrap();
        assert_eq!(first.path(), folder.join(JOURNAL_FILE));
        let old = std::fs::read(first.path()).unwrap();
        let second = Journal::start(folder, AnswerRule::Ask).unwrap();
        assert_eq!(second.path(), folder.join("operator_journal.2.ron"));
        assert_eq!(
            std::fs::read(first.path()).unwrap(),
            old,
            "the old journal kept"
        );
        let resumed = Journal::resume(folder, AnswerRule::Ask, 10).unwrap();
        assert_eq!(resumed.path(), second.path());
        assert_eq!(std::fs::read(first.path()).unwrap(), old);
    }
}

#[cfg(test)]
mod unreadable_tests {
    use super::*;

    #[test]
    fn a_journal_that_cannot_be_read_is_refused_naming_it_and_left_as_it_is() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(JOURNAL_FILE);
        let text =
            "(answer: Ask, actions: [(episode: 3, action: Inject(Pointing([(0.1, oops)])))])";
        std::fs::write(&path, text).unwrap();
        let error = Journal::resume(dir.path(), AnswerRule::Ask, 10)
            .map(|_| ())
            .unwrap_err()
            .to_string();
        assert!(
            error.starts_with(&format!(
                "{}: the operator's journal cannot be read, so the session is not resumed and the file is left as it is: ",
                path.display()
            )) && error.ends_with("; repair it or move it aside, then resume again"),
            "{error}"
        );
        assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
        assert!(!dir.path().join("operator_journal.2.ron").exists());
        // No journal at all: a fresh one.
        let empty = tempfile::tempdir().unwrap();
        let journal = Journal::resume(empty.path(), AnswerRule::Ask, 10).unwrap();
        assert_eq!(journal.path(), empty.path().join(JOURNAL_FILE));
    }
}
