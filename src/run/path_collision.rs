//! A save path that would overwrite one of the run's own inputs or outputs, found before
//! any work: `--save scenarios/quick.ron` must not replace the scenario with a save.

use std::path::{Component, Path, PathBuf};

use thiserror::Error;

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
        Ok(())
    }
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
