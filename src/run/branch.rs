//! A branch of a save (issue 10): `sgim resume SAVE --save NEW` continues the saved
//! learner into a new save and a run folder of its own, for "what if" experiments (one
//! learner, two ways of teaching it). SAVE and its run folder are only read, never opened
//! for writing nor locked, so that several branches of one save (every arm of an
//! experiment) may run at the same time; the branch's CSVs start with the saved history,
//! written anew.

use std::path::{Path, PathBuf};

use crate::run::branch_error::BranchError;
use crate::run::path_collision::same_path;
use crate::session::OperatorScript;

/// Where a branch writes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Branch {
    /// The save branched from, only read.
    pub from: PathBuf,
    /// The new save (it does not exist yet).
    pub save: PathBuf,
    /// The branch's run folder.
    pub out: PathBuf,
}

impl Branch {
    /// The branch of `from` into `new`, its outputs in `out` (by default
    /// [`Branch::default_out`]); `None` when `new` names `from` itself, which is a plain
    /// resume. `own` is the run folder of `from`, which the branch must not write into.
    pub fn plan(
        from: &Path,
        new: &Path,
        out: Option<PathBuf>,
        own: &Path,
    ) -> Result<Option<Self>, BranchError> {
        if same_path(new, from) {
            return Ok(None);
        }
        // A dangling link counts too: writing the save would follow it.
        if std::fs::symlink_metadata(new).is_ok() {
            return Err(BranchError::Exists {
                new: new.display().to_string(),
                save: from.display().to_string(),
            });
        }
        let out = out.unwrap_or_else(|| Self::default_out(new));
        if same_path(&out, own) {
            return Err(BranchError::OwnFolder {
                out: out.display().to_string(),
                save: from.display().to_string(),
            });
        }
        Ok(Some(Self {
            from: from.to_path_buf(),
            save: new.to_path_buf(),
            out,
        }))
    }

    /// The run folder of a branch into `new`: `runs/<file stem of new>`.
    pub fn default_out(new: &Path) -> PathBuf {
        let stem = new
            .file_stem()
            .map_or_else(|| "branch".into(), |s| s.to_string_lossy());
        PathBuf::from("runs").join(stem.as_ref())
    }

    /// Checks that `script` (read from `path`) never saves into the save branched from.
    pub fn check_script(&self, script: &OperatorScript, path: &Path) -> Result<(), BranchError> {
        match script
            .save_files()
            .find(|(_, file)| same_path(file, &self.from))
        {
            Some((action, _)) => Err(BranchError::ScriptSavesOver {
                script: path.display().to_string(),
                action,
                save: self.from.display().to_string(),
            }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_branch_into_the_save_itself_is_a_resume_and_one_into_a_file_or_its_folder_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let save = dir.path().join("run.save");
        std::fs::write(&save, "saved").unwrap();
        let own = dir.path().join("run");
        let through_dots = dir.path().join("sub/../run.save");
        assert_eq!(
            Branch::plan(&save, &through_dots, None, &own).unwrap(),
            None
        );

        let new = dir.path().join("what_if.save");
        let branch = Branch::plan(&save, &new, None, &own).unwrap().unwrap();
        assert_eq!(branch.out, Path::new("runs/what_if"));
        assert_eq!(branch.save, new);

        let other = dir.path().join("other.save");
        std::fs::write(&other, "another run's").unwrap();
        let error = Branch::plan(&save, &other, None, &own).unwrap_err();
        assert!(matches!(error, BranchError::Exists { .. }), "{error}");
        assert!(error.to_string().starts_with(&other.display().to_string()));

        let error = Branch::plan(&save, &new, Some(dir.path().join("run/.")), &own).unwrap_err();
        assert!(matches!(error, BranchError::OwnFolder { .. }), "{error}");
    }

    #[test]
    fn a_branch_script_may_not_save_into_the_save_branched_from() {
        let dir = tempfile::tempdir().unwrap();
        let from = dir.path().join("run.save");
        let branch = Branch {
            from: from.clone(),
            save: dir.path().join("new.save"),
            out: dir.path().join("new"),
        };
        let script: OperatorScript = ron::from_str(&format!(
            "(actions: [(episode: 3, action: Save(None)), (episode: 4, action: Save(Some({:?})))])",
            from.display().to_string()
        ))
        .unwrap();
        let error = branch
            .check_script(&script, Path::new("script.ron"))
            .unwrap_err();
        assert!(
            error.to_string().starts_with("script.ron: actions[1].Save"),
            "{error}"
        );
        let fine: OperatorScript =
            ron::from_str("(actions: [(episode: 3, action: Save(Some(\"elsewhere.save\")))])")
                .unwrap();
        assert!(branch.check_script(&fine, Path::new("script.ron")).is_ok());
    }
}
