//! A save path that would overwrite one of the run's own inputs or outputs, found before
//! any work: `--save scenarios/quick.ron` must not replace the scenario with a save.

use std::path::{Component, Path, PathBuf};

use thiserror::Error;

use crate::run::journal::is_journal_name;
use crate::run::run_outputs::OUTPUT_FILES;

/// The save would replace a file the run reads or writes.
#[derive(Debug, Error)]
#[error("{save}: the save would replace {what} {other}; name another save file")]
pub struct PathCollision {
    /// The save as given.
    pub save: String,
    /// "the scenario", "the benchmark", "the output"...
    pub what: &'static str,
    /// That file as given.
    pub other: String,
}

impl PathCollision {
    /// Checks `save` against the run's inputs (each with what it is) and the files it
    /// writes in `out`. Paths are compared with symbolic links and `..` resolved.
    pub fn check(
        save: &Path,
        inputs: &[(&'static str, &Path)],
        out: &Path,
    ) -> Result<(), PathCollision> {
        let target = resolved(save);
        let collision = |what, other: &Path| PathCollision {
            save: save.display().to_string(),
            what,
            other: other.display().to_string(),
        };
        for (what, input) in inputs {
            if resolved(input) == target {
                return Err(collision(what, input));
            }
        }
        for name in OUTPUT_FILES {
            let output = out.join(name);
            if resolved(&output) == target {
                return Err(collision("the run's output", &output));
            }
        }
        // The operator's journals (`operator_journal.ron`, `operator_journal.K.ron`), which
        // a person's session made and no save may replace.
        let folder = resolved(out);
        if target.parent() == Some(folder.as_path())
            && target
                .file_name()
                .and_then(|n| n.to_str())
                .is_some_and(is_journal_name)
        {
            return Err(collision("the operator's journal", save));
        }
        Ok(())
    }
}

/// [`PathCollision::check`] for the save `--save` names and for every `Save(Some(FILE))`
/// of the operator script, before any work (the driver checks the same again for a target
/// named while the run goes).
pub fn check_save_targets(
    save: &Path,
    script: Option<&crate::session::operator_script::OperatorScript>,
    inputs: &[(&'static str, &Path)],
    out: &Path,
) -> Result<(), PathCollision> {
    PathCollision::check(save, inputs, out)?;
    for (_, file) in script.into_iter().flat_map(|s| s.save_files()) {
        PathCollision::check(file, inputs, out)?;
    }
    Ok(())
}

/// Whether two paths name the same file (or the same place for one not made yet), with
/// symbolic links and `..` resolved.
pub fn same_path(one: &Path, other: &Path) -> bool {
    resolved(one) == resolved(other)
}

/// `path` absolute, with the part that exists canonicalised (links and `..` resolved) and
/// the rest appended as it is.
fn resolved(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut existing = absolute.clone();
    let mut rest = Vec::new();
    loop {
        if let Ok(canonical) = existing.canonicalize() {
            let mut full = canonical;
            for part in rest.iter().rev() {
                full.push(part);
            }
            return full;
        }
        match (existing.file_name(), existing.parent()) {
            (Some(name), Some(parent)) => {
                rest.push(name.to_os_string());
                existing = parent.to_path_buf();
            }
            _ => return lexical(&absolute),
        }
    }
}

/// `..` and `.` removed without the file system.
fn lexical(path: &Path) -> PathBuf {
    let mut clean = PathBuf::new();
    for component in path.components() {
        match component {
            Component::ParentDir => {
                clean.pop();
            }
            Component::CurDir => {}
            other => clean.push(other),
        }
    }
    clean
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_save_onto_an_operator_journal_is_refused_and_a_name_like_it_is_not() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("run");
        for name in [
            "operator_journal.ron",
            "operator_journal.2.ron",
            "operator_journal.17.ron",
        ] {
            let error = PathCollision::check(&out.join(name), &[], &out).unwrap_err();
            assert_eq!(error.what, "the operator's journal", "{name}");
        }
        for name in [
            "operator_journal.x.ron",
            "operator_journal.2.save",
            "journal.ron",
        ] {
            assert!(
                PathCollision::check(&out.join(name), &[], &out).is_ok(),
                "{name}"
            );
        }
        assert!(PathCollision::check(&dir.path().join("operator_journal.ron"), &[], &out).is_ok());
    }

    #[test]
    fn a_save_onto_an_input_or_an_output_is_refused_through_links_and_dots() {
        let dir = tempfile::tempdir().unwrap();
        let scenario = dir.path().join("quick.ron");
        std::fs::write(&scenario, "()").unwrap();
        let out = dir.path().join("run");
        let error = PathCollision::check(
            &dir.path().join("sub/../quick.ron"),
            &[("the scenario", &scenario)],
            &out,
        )
        .unwrap_err();
        assert_eq!(error.what, "the scenario");
        let link = dir.path().join("link.ron");
        std::os::unix::fs::symlink(&scenario, &link).unwrap();
        assert!(PathCollision::check(&link, &[("the scenario", &scenario)], &out).is_err());
        let error = PathCollision::check(&out.join("eval.csv"), &[], &out).unwrap_err();
        assert_eq!(error.what, "the run's output");
        assert!(
            PathCollision::check(&out.join("run.save"), &[("the scenario", &scenario)], &out)
                .is_ok()
        );
    }
}
