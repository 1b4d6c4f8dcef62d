//! `sgim bench save SAVE`: how long a save takes to write and to load in the format in use
//! (format 3: RON header, postcard body) and, to compare, as all-RON format 2. The copies
//! go into a scratch folder made beside the save (the same disk, so the same fsync cost)
//! or, if that folder refuses, the system's; it is removed afterwards, and the user's save
//! is only read.

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::Serialize;

use crate::math::Real;
use crate::session::save::atomic_write::{WriteTarget, write_atomically};
use crate::session::save::legacy_save::legacy_text;
use crate::session::save::{load, save_bytes};
use crate::session::{SaveError, SaveWriter, WriteError};

/// The figures of one save benchmark (the `--json` keys).
#[derive(Clone, Debug, Serialize)]
pub struct SaveBenchReport {
    /// Episodes in the save.
    pub episodes: usize,
    /// Format of the save given.
    pub input_format: u32,
    /// Seconds to load the save given, in its own format.
    pub input_load_seconds: Real,
    /// Size of the save in the format in use, bytes.
    pub bytes: u64,
    /// Seconds to load it (read, check, decode, rebuild the indices, set up the session).
    pub load_seconds: Real,
    /// Seconds to save it (encode, checksum, write, sync, rename, sync the folder).
    pub save_seconds: Real,
    /// Size of the same state as format 2 (all RON), bytes.
    pub ron_bytes: u64,
    /// Seconds to load the format-2 copy.
    pub ron_load_seconds: Real,
    /// Seconds to save the format-2 copy.
    pub ron_save_seconds: Real,
}

/// Loads `path`, writes it again in a scratch folder in both formats, loads both back,
/// and times every step.
pub fn bench_save(path: &Path) -> Result<SaveBenchReport, SaveError> {
    let started = Instant::now();
    let input = load(path)?;
    let input_load_seconds = started.elapsed().as_secs_f64();
    let session = &input.session;
    let run_folder = input.run_folder.as_deref();
    let scratch = scratch_folder(path)?;
    let copy = scratch.path().join("copy.save");
    let copy_name = copy.display().to_string();

    let started = Instant::now();
    let marks = input.outputs.clone().unwrap_or_default();
    let bytes = save_bytes(session, run_folder, &marks, &copy_name)?;
    SaveWriter::open(&copy)?.write(&bytes)?;
    let save_seconds = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let again = load(&copy)?;
    let load_seconds = started.elapsed().as_secs_f64();
    same_episodes(&again, session.learner().memory().len(), &copy_name)?;

    let ron_copy = scratch.path().join("copy.ron");
    let ron_name = ron_copy.display().to_string();
    let started = Instant::now();
    let text = legacy_text(session, run_folder, &ron_name)?;
    WriteTarget::check(&ron_copy)
        .and_then(|target| write_atomically(&target, &[text.as_bytes()], false))
        .map_err(|source| SaveError::Write {
            file: ron_name.clone(),
            source,
        })?;
    let ron_save_seconds = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let ron_again = load(&ron_copy)?;
    let ron_load_seconds = started.elapsed().as_secs_f64();
    same_episodes(&ron_again, session.learner().memory().len(), &ron_name)?;

    Ok(SaveBenchReport {
        episodes: session.learner().memory().len(),
        input_format: input.format_version,
        input_load_seconds,
        bytes: bytes.len() as u64,
        load_seconds,
        save_seconds,
        ron_bytes: text.len() as u64,
        ron_load_seconds,
        ron_save_seconds,
    })
}

impl fmt::Display for SaveBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "sgim bench save: {} episodes (the save given: format {}, loaded in {:.2} s)",
            self.episodes, self.input_format, self.input_load_seconds
        )?;
        writeln!(
            f,
            "format 3 (in use)  {:>7.1} MB, load {:.2} s, save {:.2} s",
            self.bytes as f64 / 1e6,
            self.load_seconds,
            self.save_seconds
        )?;
        writeln!(
            f,
            "format 2 (all RON) {:>7.1} MB, load {:.2} s, save {:.2} s",
            self.ron_bytes as f64 / 1e6,
            self.ron_load_seconds,
            self.ron_save_seconds
        )
    }
}

/// A scratch folder beside the save, else in the system's temporary folder.
fn scratch_folder(path: &Path) -> Result<tempfile::TempDir, SaveError> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let builder = {
        let mut builder = tempfile::Builder::new();
        builder.prefix(".sgim-bench-");
        builder
    };
    builder
        .tempdir_in(&folder)
        .or_else(|_| builder.tempdir())
        .map_err(|source| SaveError::Write {
            file: path.display().to_string(),
            source: WriteError::io("make a scratch folder for", folder)(source),
        })
}

/// Checks that a copy loaded back holds as many episodes as the original.
fn same_episodes(
    copy: &crate::session::Restored,
    episodes: usize,
    file: &str,
) -> Result<(), SaveError> {
    let found = copy.session.learner().memory().len();
    if found == episodes {
        Ok(())
    } else {
        Err(SaveError::Damaged {
            file: file.to_string(),
            reason: format!("the copy holds {found} episodes, the original {episodes}"),
        })
    }
}
