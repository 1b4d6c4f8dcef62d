//! A folder of demonstration sets made by `sgim demos --scenario FILE --out DIR`: the four
//! policy teachers' files, read and checked against the arm they are used with.
//!
//! A set made for one arm replays nonsense on another (its primitives drive other joints),
//! so every primitive must have the arm's parameter count and every recorded outcome the
//! world's spaces; a mismatch is refused naming the file, rather than learned from.

use std::path::{Path, PathBuf};

use crate::teacher::demo_folder_error::DemoFolderError;
use crate::teacher::demo_set::DemoSet;
use crate::teacher::policy_teacher::POLICY_TEACHERS;

/// A scenario's demonstration folder (`world.demos`).
#[derive(Clone, Debug, PartialEq)]
pub struct DemoFolder {
    /// The folder, as the scenario resolved it.
    pub path: PathBuf,
}

impl DemoFolder {
    /// The folder at `path`.
    pub fn new(path: &Path) -> Self {
        Self {
            path: path.to_path_buf(),
        }
    }

    /// The four files [`DemoFolder::load`] reads, in `POLICY_TEACHERS` order.
    pub fn files(&self) -> Vec<PathBuf> {
        POLICY_TEACHERS
            .iter()
            .map(|(_, file, _, _)| self.path.join(file))
            .collect()
    }

    /// Reads the four sets, in `POLICY_TEACHERS` order, checking each against an arm whose
    /// primitives have `primitive_dims` parameters in a world of `spaces` outcome spaces.
    pub fn load(
        &self,
        primitive_dims: usize,
        spaces: usize,
    ) -> Result<Vec<DemoSet>, DemoFolderError> {
        if !self.path.is_dir() {
            return Err(DemoFolderError::MissingFolder {
                folder: self.path.display().to_string(),
            });
        }
        POLICY_TEACHERS
            .iter()
            .zip(self.files())
            .map(|((teacher, _, _, _), path)| {
                let set = read_set(&path)?;
                check_set(
                    &set,
                    teacher,
                    &path.display().to_string(),
                    primitive_dims,
                    spaces,
                )?;
                Ok(set)
            })
            .collect()
    }
}

fn read_set(path: &Path) -> Result<DemoSet, DemoFolderError> {
    let file = path.display().to_string();
    // Read like every user's file: a regular file under the cap, so a FIFO does not hang
    // the run and a huge file does not fill the memory (issue 21).
    let text =
        crate::input_file::read_text(path, crate::input_file::MAX_TEXT_BYTES).map_err(|cause| {
            DemoFolderError::Read {
                file: file.clone(),
                cause,
            }
        })?;
    ron::from_str(&text).map_err(|error| DemoFolderError::Parse {
        file,
        line: error.span.start.line,
        column: error.span.start.col,
        message: error.code.to_string(),
    })
}

/// Most demonstrations a set may hold: the committed sets have 8 to 73, `sgim demos`
/// makes a few dozen; a 64 MiB file holds about a hundred thousand, each replayed by the
/// `teachers` reference (its budget is their count) and checked here.
pub const MAX_DEMONSTRATIONS: usize = 10_000;

/// Refuses a set of another teacher, an empty set, one of more than
/// [`MAX_DEMONSTRATIONS`] (counted before any is checked), or one made for another arm or
/// world.
fn check_set(
    set: &DemoSet,
    teacher: &str,
    file: &str,
    primitive_dims: usize,
    spaces: usize,
) -> Result<(), DemoFolderError> {
    let file = file.to_string();
    if set.teacher != teacher {
        return Err(DemoFolderError::WrongTeacher {
            file,
            found: set.teacher.clone(),
            expected: teacher.to_string(),
        });
    }
    if set.demos.is_empty() {
        return Err(DemoFolderError::Empty { file });
    }
    if set.demos.len() > MAX_DEMONSTRATIONS {
        return Err(DemoFolderError::TooMany {
            file,
            count: set.demos.len(),
            limit: MAX_DEMONSTRATIONS,
        });
    }
    for (index, demo) in set.demos.iter().enumerate() {
        if let Some(primitive) = demo.policy.primitives().find(|p| p.len() != primitive_dims) {
            return Err(DemoFolderError::WrongArm {
                file,
                index,
                found: primitive.len(),
                expected: primitive_dims,
            });
        }
        if demo.outcome.len() != spaces {
            return Err(DemoFolderError::WrongSpaces {
                file,
                index,
                found: demo.outcome.len(),
                expected: spaces,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::teacher::demo_generation::write_demo_sets;
    use crate::teacher::embedded_demo_sets;

    fn written() -> (tempfile::TempDir, DemoFolder) {
        let dir = tempfile::tempdir().unwrap();
        write_demo_sets(&embedded_demo_sets().unwrap(), dir.path()).unwrap();
        let folder = DemoFolder::new(dir.path());
        (dir, folder)
    }

    #[test]
    fn the_embedded_sets_written_to_a_folder_read_back_unchanged() {
        let (_dir, folder) = written();
        assert_eq!(folder.load(14, 5).unwrap(), embedded_demo_sets().unwrap());
    }

    #[test]
    fn a_missing_folder_is_named() {
        let message = DemoFolder::new(Path::new("no/such/demos"))
            .load(14, 5)
            .unwrap_err()
            .to_string();
        assert!(
            message.starts_with("no/such/demos: the demonstration folder does not exist"),
            "{message}"
        );
    }

    #[test]
    fn a_missing_file_is_named_with_its_folder() {
        let (dir, folder) = written();
        let file = dir.path().join("policy_teacher_2.ron");
        std::fs::remove_file(&file).unwrap();
        let message = folder.load(14, 5).unwrap_err().to_string();
        let expected = format!("{}: cannot read the demonstrations:", file.display());
        assert!(message.starts_with(&expected), "{message}");
    }

    #[test]
    fn a_broken_file_is_refused_with_its_line_and_column() {
        let (dir, folder) = written();
        let file = dir.path().join("policy_teacher_1.ron");
        std::fs::write(&file, "(\n  teacher: \"PolicyTeacher1\",\n  spaces: [\"omega1\"],\n  demos: [(policy: oops)],\n)").unwrap();
        let message = folder.load(14, 5).unwrap_err().to_string();
        let expected = format!("{}:4:", file.display());
        assert!(message.starts_with(&expected), "{message}");
        assert!(message.contains("not a demonstration set"), "{message}");
    }

    #[test]
    fn sets_of_another_arm_are_refused_naming_the_parameter_counts() {
        let (dir, folder) = written();
        let message = folder.load(12, 5).unwrap_err().to_string();
        let file = dir.path().join("policy_teacher_0.ron");
        assert_eq!(
            message,
            format!(
                "{}: demonstration 0 has a primitive of 14 parameters; this arm's primitives have 12 (2 per joint): the set was made for another arm",
                file.display()
            )
        );
    }

    #[test]
    fn a_set_of_another_teacher_or_an_empty_set_is_refused() {
        let (dir, folder) = written();
        let sets = embedded_demo_sets().unwrap();
        let file = dir.path().join("policy_teacher_34.ron");
        let mut other = sets[0].clone();
        std::fs::write(&file, ron::to_string(&other).unwrap()).unwrap();
        let message = folder.load(14, 5).unwrap_err().to_string();
        assert_eq!(
            message,
            format!(
                "{}: holds the set of PolicyTeacher0; expected PolicyTeacher34",
                file.display()
            )
        );
        other.teacher = "PolicyTeacher34".to_string();
        other.demos.clear();
        std::fs::write(&file, ron::to_string(&other).unwrap()).unwrap();
        let message = folder.load(14, 5).unwrap_err().to_string();
        assert_eq!(
            message,
            format!("{}: holds no demonstrations", file.display())
        );
    }
}
