//! A run already where a new one would write: a save that holds episodes, or a run folder
//! with episodes or an operator's journal. No new run replaces one without being told
//! (`--overwrite`, or the console's question answered twice): an operator's hour of
//! teaching is in those files.

use std::fmt;
use std::io::BufRead;
use std::path::{Path, PathBuf};

use crate::run::journal::JOURNAL_FILE;
use crate::run::run_outputs::EPISODES_CSV;

/// What a new run's targets already hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExistingRun {
    /// The save, with its size in bytes, when it exists and is not empty.
    pub save: Option<(PathBuf, u64)>,
    /// The run folder, when it holds episodes or a journal.
    pub folder: Option<PathBuf>,
    /// Whether the folder holds an operator's journal.
    pub journal: bool,
}

impl ExistingRun {
    /// What `save` and `out` already hold; `None` when a new run may write there.
    pub fn find(save: &Path, out: &Path) -> Option<Self> {
        let save_held = std::fs::metadata(save)
            .ok()
            .filter(|m| m.is_file() && m.len() > 0)
            .map(|m| (save.to_path_buf(), m.len()));
        let journal = out.join(JOURNAL_FILE).exists();
        let folder =
            (journal || holds_episodes(&out.join(EPISODES_CSV))).then(|| out.to_path_buf());
        (save_held.is_some() || folder.is_some()).then_some(Self {
            save: save_held,
            folder,
            journal,
        })
    }

    /// The first free pair beside `save` and `out`, numbered from 2: `NAME.2.save` and
    /// `OUT.2`, then `.3`, and so on (the console's "start a new one beside it").
    pub fn beside(save: &Path, out: &Path) -> (PathBuf, PathBuf) {
        (2..)
            .map(|k| (numbered_file(save, k), numbered_folder(out, k)))
            .find(|(save, out)| Self::find(save, out).is_none() && !save.exists())
            .unwrap_or_else(|| (save.to_path_buf(), out.to_path_buf()))
    }
}

/// Whether a CSV holds a row after its header.
fn holds_episodes(csv: &Path) -> bool {
    let Ok(file) = std::fs::File::open(csv) else {
        return false;
    };
    std::io::BufReader::new(file).lines().nth(1).is_some()
}

/// `a/b.save` numbered `k`: `a/b.k.save`.
fn numbered_file(path: &Path, k: usize) -> PathBuf {
    let stem = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let name = match path.extension() {
        Some(ext) => format!("{stem}.{k}.{}", ext.to_string_lossy()),
        None => format!("{stem}.{k}"),
    };
    path.with_file_name(name)
}

/// `runs/x` numbered `k`: `runs/x.k`.
fn numbered_folder(path: &Path, k: usize) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    path.with_file_name(format!("{name}.{k}"))
}

impl fmt::Display for ExistingRun {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut held = Vec::new();
        if let Some((save, bytes)) = &self.save {
            held.push(format!(
                "{} holds a saved run ({bytes} bytes)",
                save.display()
            ));
        }
        if let Some(folder) = &self.folder {
            let what = if self.journal {
                "its episodes and an operator's journal"
            } else {
                "its episodes"
            };
            held.push(format!("{} holds {what}", folder.display()));
        }
        write!(f, "{}", held.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_place_holds_no_run_and_a_save_or_episodes_or_a_journal_do() {
        let dir = tempfile::tempdir().unwrap();
        let (save, out) = (dir.path().join("a.save"), dir.path().join("run"));
        assert_eq!(ExistingRun::find(&save, &out), None);
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join(EPISODES_CSV), "episode,strategy\n").unwrap();
        assert_eq!(ExistingRun::find(&save, &out), None, "a header only");
        std::fs::write(&save, "").unwrap();
        assert_eq!(ExistingRun::find(&save, &out), None, "an empty save");
        std::fs::write(out.join(EPISODES_CSV), "episode,strategy\n0,random\n").unwrap();
        let found = ExistingRun::find(&save, &out).unwrap();
        assert_eq!(found.folder.as_deref(), Some(out.as_path()));
        assert!(found.save.is_none());
        std::fs::remove_file(out.join(EPISODES_CSV)).unwrap();
        std::fs::write(out.join(JOURNAL_FILE), "()").unwrap();
        assert!(ExistingRun::find(&save, &out).unwrap().journal);
        std::fs::write(&save, "x").unwrap();
        let found = ExistingRun::find(&save, &out).unwrap();
        assert_eq!(found.save, Some((save.clone(), 1)));
        let said = found.to_string();
        assert!(
            said.contains("a.save holds a saved run (1 bytes)"),
            "{said}"
        );
        assert!(said.contains("an operator's journal"), "{said}");
    }

    #[test]
    fn a_new_run_beside_takes_the_first_free_number() {
        let dir = tempfile::tempdir().unwrap();
        let (save, out) = (dir.path().join("op-0.save"), dir.path().join("op-0"));
        let (save2, out2) = ExistingRun::beside(&save, &out);
        assert_eq!(save2, dir.path().join("op-0.2.save"));
        assert_eq!(out2, dir.path().join("op-0.2"));
        std::fs::write(&save2, "held").unwrap();
        let (save3, out3) = ExistingRun::beside(&save, &out);
        assert_eq!(save3, dir.path().join("op-0.3.save"));
        assert_eq!(out3, dir.path().join("op-0.3"));
    }
}
