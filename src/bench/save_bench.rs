//! `sgim bench save SAVE`: how long a save takes to write and to load in the format in use
//! (format 6: a RON head and segments) and, to compare, as all-RON format 2; and what an
//! autosave writes once the save exists: the session continued from the save for
//! [`APPENDS`] autosave intervals, each autosave appended, its bytes and seconds measured. The copies
//! go into a scratch folder made beside the save (the same disk, so the same fsync cost)
//! or, if that folder refuses, the system's; it is removed afterwards, and the user's save
//! is only read.

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::Serialize;

use crate::math::Real;
use crate::session::OutputMarks;
use crate::session::save::atomic_write::{WriteTarget, write_atomically};
use crate::session::save::legacy_save::legacy_text;
use crate::session::save::load;
use crate::session::{SaveError, SaveWriter, WriteError};

/// Autosaves appended after the full write.
pub const APPENDS: usize = 3;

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
    /// Episodes between the autosaves appended (the scenario's `autosave_every`, 1,000
    /// when it has none).
    pub append_every: usize,
    /// Bytes each autosave after the whole write wrote, in order.
    pub autosave_bytes: Vec<u64>,
    /// Whether each appended a segment (else it wrote the save whole again: the file had
    /// grown five-fold since its last whole write).
    pub autosave_appended: Vec<bool>,
    /// Seconds each took (encode, checksum, write, sync), in order.
    pub autosave_seconds: Vec<Real>,
    /// Bytes of the file after them.
    pub autosaved_file_bytes: u64,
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
    let mut writer = SaveWriter::open(&copy)?;
    let whole = writer.encode(session, run_folder, &marks)?;
    let bytes = whole.written_bytes();
    writer.write_encoded(whole)?;
    drop(writer);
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
    let episodes = session.learner().memory().len();
    let run_folder = input.run_folder.clone();
    let appended = bench_appends(input.session, &copy, run_folder.as_deref(), &marks)?;

    Ok(SaveBenchReport {
        episodes,
        input_format: input.format_version,
        input_load_seconds,
        bytes,
        load_seconds,
        save_seconds,
        ron_bytes: text.len() as u64,
        ron_load_seconds,
        ron_save_seconds,
        append_every: appended.every,
        autosave_bytes: appended.bytes,
        autosave_appended: appended.appended,
        autosave_seconds: appended.seconds,
        autosaved_file_bytes: appended.file_bytes,
    })
}

/// What the appended autosaves measured.
struct Appended {
    every: usize,
    bytes: Vec<u64>,
    appended: Vec<bool>,
    seconds: Vec<Real>,
    file_bytes: u64,
}

/// Continues `session` from its save for [`APPENDS`] autosave intervals, writing a save
/// whole at `path` first and then appending one autosave per interval, as a run does.
fn bench_appends(
    mut session: crate::session::Session,
    path: &Path,
    run_folder: Option<&Path>,
    marks: &OutputMarks,
) -> Result<Appended, SaveError> {
    let every = match session.scenario().autosave_every {
        0 => 1_000,
        every => every,
    };
    let start = session.learner().memory().len();
    session.set_budget(start + APPENDS * every);
    let file = path.display().to_string();
    let mut writer = SaveWriter::open(path)?;
    let whole = writer.encode(&session, run_folder, marks)?;
    session.forget_logged_points(whole.points_through());
    writer.write_encoded(whole)?;
    let mut appended = Appended {
        every,
        bytes: Vec::new(),
        appended: Vec::new(),
        seconds: Vec::new(),
        file_bytes: 0,
    };
    for interval in 1..=APPENDS {
        while session.learner().memory().len() < start + interval * every {
            if !step_once(&mut session) {
                break;
            }
        }
        let before = file_length(path, &file)?;
        let started = Instant::now();
        let save = writer.encode(&session, run_folder, marks)?;
        session.forget_logged_points(save.points_through());
        let append = save.is_append();
        writer.write_encoded(save)?;
        appended.seconds.push(started.elapsed().as_secs_f64());
        let after = file_length(path, &file)?;
        appended
            .bytes
            .push(if append { after - before } else { after });
        appended.appended.push(append);
    }
    appended.file_bytes = file_length(path, &file)?;
    Ok(appended)
}

/// Steps to the next episode, evaluating on the way when due as a run does; whether one
/// was made (not when the budget is spent or the learner waits for the operator).
fn step_once(session: &mut crate::session::Session) -> bool {
    loop {
        match session.step() {
            crate::session::SessionStep::Episode(_) => return true,
            crate::session::SessionStep::Evaluation(_) => {}
            _ => return false,
        }
    }
}

fn file_length(path: &Path, file: &str) -> Result<u64, SaveError> {
    std::fs::metadata(path)
        .map(|m| m.len())
        .map_err(|source| SaveError::Read {
            file: file.to_string(),
            source,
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
            "format 6 (in use)  {:>7.1} MB, load {:.2} s, save {:.2} s",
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
        )?;
        let autosaves: Vec<String> = self
            .autosave_bytes
            .iter()
            .zip(&self.autosave_appended)
            .zip(&self.autosave_seconds)
            .map(|((bytes, appended), seconds)| {
                format!(
                    "{:.1} KB {} in {seconds:.3} s",
                    *bytes as f64 / 1e3,
                    if *appended {
                        "appended"
                    } else {
                        "written whole"
                    }
                )
            })
            .collect();
        writeln!(
            f,
            "autosaves every {} episodes after it: {}; the file then {:.1} MB",
            self.append_every,
            autosaves.join(", "),
            self.autosaved_file_bytes as f64 / 1e6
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
