//! A run made ready before its first episode, for `sgim run`, `sgim resume` and the
//! console alike: the session, where it writes, its save writer (the lock taken), every
//! path checked against the others. Nothing is learned until all of it holds.

use std::path::{Path, PathBuf};

use crate::run::existing_run::ExistingRun;
use crate::run::path_collision::check_save_targets;
use crate::run::prepare_error::PrepareError;
use crate::run::run_outputs::OutputStart;
use crate::run::{DriverSettings, RunProvenance};
use crate::session::{OperatorScript, SaveWriter, Scenario, Session};

pub use crate::run::resume_run::{ResumeRun, Resumed, prepare_resume};

/// A run ready to drive.
pub struct PreparedRun {
    pub session: Session,
    /// Where and how it writes.
    pub settings: DriverSettings,
    /// Its save, locked.
    pub writer: SaveWriter,
    /// For a resumed run: the episodes saved, the format read, whether the CSVs continue.
    pub resumed: Option<Resumed>,
}

/// What a new run is made from.
pub struct NewRun<'a> {
    /// The scenario, its command-line changes made.
    pub scenario: Scenario,
    /// The scenario's file, if it came from one.
    pub scenario_path: Option<&'a Path>,
    /// The operator's script and its file.
    pub operator: Option<(OperatorScript, &'a Path)>,
    /// The run folder (`runs/<scenario>-<seed>` when omitted).
    pub out: Option<PathBuf>,
    /// The save (`saves/<scenario>-<seed>.save` when omitted, the folder made).
    pub save: Option<PathBuf>,
    /// Autosave every N episodes (the scenario's when omitted).
    pub save_every: Option<usize>,
    /// A person at the console answers requests.
    pub live: bool,
    /// Replace a run already in the save or the run folder (refused otherwise).
    pub overwrite: bool,
}

/// The run folder a scenario's runs go to by default.
pub fn default_out(scenario: &Scenario) -> PathBuf {
    PathBuf::from(format!("runs/{}-{}", scenario.name, scenario.seed))
}

/// The save a scenario's runs go to by default.
pub fn default_save(scenario: &Scenario) -> PathBuf {
    Path::new("saves").join(format!("{}-{}.save", scenario.name, scenario.seed))
}

/// Prepares a new run; it saves before its first episode.
pub fn prepare_new(run: NewRun<'_>) -> Result<PreparedRun, PrepareError> {
    let scenario = run.scenario;
    if scenario.episodes > crate::range::MAX_EPISODES {
        return Err(PrepareError::Episodes {
            episodes: scenario.episodes,
        });
    }
    let out = run.out.unwrap_or_else(|| default_out(&scenario));
    let save_every = run.save_every.unwrap_or(scenario.autosave_every);
    let save_path = match run.save {
        Some(path) => path,
        None => {
            // The default folder is made; a folder the user names must exist.
            let folder = Path::new("saves");
            std::fs::create_dir_all(folder).map_err(|source| PrepareError::SaveFolder {
                folder: folder.display().to_string(),
                source,
            })?;
            default_save(&scenario)
        }
    };
    let mut inputs: Vec<(&'static str, &Path)> = Vec::new();
    if let Some(path) = run.scenario_path {
        inputs.push(("the scenario", path));
    }
    if let Some(path) = &scenario.evaluation.benchmark {
        inputs.push(("the benchmark", path));
    }
    if let Some((_, path)) = &run.operator {
        inputs.push(("the operator script", path));
    }
    check_save_targets(
        &save_path,
        run.operator.as_ref().map(|(script, _)| script),
        &inputs,
        &out,
    )?;
    let operator_script = run.operator.as_ref().map(|(_, path)| *path);
    let writer = SaveWriter::open(&save_path)?;
    let session = Session::new(scenario)?;
    // Last of the checks, so that a save that is no file, locked or unwritable, or a broken
    // scenario, is said as such first.
    if !run.overwrite
        && let Some(existing) = ExistingRun::find(&save_path, &out)
    {
        return Err(PrepareError::WouldReplace(existing));
    }
    Ok(PreparedRun {
        session,
        settings: DriverSettings {
            out,
            start: OutputStart::Fresh,
            operator: run.operator.map(|(script, _)| script),
            live: run.live,
            save_every,
            save_at_start: true,
            provenance: RunProvenance {
                operator_script: operator_script.map(|p| p.display().to_string()),
                branched_from: None,
                accepted_changes: Vec::new(),
            },
        },
        writer,
        resumed: None,
    })
}
