//! `sgim bench save SAVE`: how long a save takes to load and to write, as RON (the format)
//! and as a compact binary body (postcard), the measured alternative.

use std::path::Path;
use std::time::Instant;

use serde::Serialize;

use crate::math::Real;
use crate::session::SaveError;
use crate::session::save::{load, restore_binary, save, save_bytes_binary};

/// The figures of one save benchmark (the `--json` keys).
#[derive(Clone, Debug, Serialize)]
pub struct SaveBenchReport {
    /// Episodes in the save.
    pub episodes: usize,
    /// Size of the RON save, bytes.
    pub ron_bytes: u64,
    /// Seconds to load it (read, parse, rebuild the indices, set up the session).
    pub ron_load_seconds: Real,
    /// Seconds to save it (serialise, write, sync, rename).
    pub ron_save_seconds: Real,
    /// Size of the same state as a postcard body, bytes.
    pub binary_bytes: u64,
    /// Seconds to load the postcard body (parse, rebuild, set up).
    pub binary_load_seconds: Real,
    /// Seconds to serialise and write it.
    pub binary_save_seconds: Real,
}

/// Loads `path`, saves it again beside itself (as `<name>.bench.ron` and `.bench.bin`,
/// removed afterwards), and times both formats.
pub fn bench_save(path: &Path) -> Result<SaveBenchReport, SaveError> {
    let started = Instant::now();
    let restored = load(path)?;
    let ron_load_seconds = started.elapsed().as_secs_f64();
    let session = restored.session;
    let ron_copy = path.with_extension("bench.ron");
    let started = Instant::now();
    save(&session, &ron_copy, restored.run_folder.as_deref())?;
    let ron_save_seconds = started.elapsed().as_secs_f64();
    let ron_bytes = std::fs::metadata(&ron_copy).map(|m| m.len()).unwrap_or(0);
    let _ = std::fs::remove_file(&ron_copy);

    let binary_copy = path.with_extension("bench.bin");
    let write_error = |source| SaveError::Write {
        file: binary_copy.display().to_string(),
        source,
    };
    let started = Instant::now();
    let bytes = save_bytes_binary(&session, restored.run_folder.as_deref());
    crate::session::atomic_write::write_atomically(&binary_copy, &bytes).map_err(write_error)?;
    let binary_save_seconds = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let read = std::fs::read(&binary_copy).map_err(|source| SaveError::Read {
        file: binary_copy.display().to_string(),
        source,
    })?;
    let again = restore_binary(&read, &binary_copy.display().to_string())?;
    let binary_load_seconds = started.elapsed().as_secs_f64();
    let _ = std::fs::remove_file(&binary_copy);
    assert_eq!(
        again.session.learner().memory().len(),
        session.learner().memory().len(),
        "the binary body round-trips"
    );
    Ok(SaveBenchReport {
        episodes: session.learner().memory().len(),
        ron_bytes,
        ron_load_seconds,
        ron_save_seconds,
        binary_bytes: bytes.len() as u64,
        binary_load_seconds,
        binary_save_seconds,
    })
}
