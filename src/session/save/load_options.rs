//! Loading a save to run it: [`load_with`] reads a save of any format, compares the files
//! its world was built from with their record, checks every field against that world and
//! restores the session. Apart from the reading of `save_io` (which `inspect` shares),
//! because what a resume may accept ([`LoadOptions`]) and what it hands back
//! ([`Restored`]) are the resume's alone.

use std::path::{Path, PathBuf};

use crate::session::save::output_marks::OutputMarks;
use crate::session::save::save_check::{check_save, check_settings};
use crate::session::save::save_error::SaveError;
use crate::session::save::save_io::read;
use crate::session::save::save_record::SegmentLayout;
use crate::session::save::save_world::SaveWorld;
use crate::session::save::segment_frame::TornTail;
use crate::session::save::source_change::{
    SourceChange, changed_sources, refuse_changes, unrecorded_sources,
};
use crate::session::session::Session;

/// How [`load_with`] loads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Carry on when a file the world, teachers or benchmark were read from changed since
    /// the save (else refused): the person knows, and the run records it.
    pub accept_changed: bool,
}

/// A loaded save: the restored session and what the run that wrote it recorded.
pub struct Restored {
    /// The session, ready to step.
    pub session: Session,
    /// The run folder recorded in the save, if it came from a headless run.
    pub run_folder: Option<PathBuf>,
    /// Where the run's outputs stood at the save (format 3 only).
    pub outputs: Option<OutputMarks>,
    /// The format version read.
    pub format_version: u32,
    /// The cut segment set aside at the save's end: an autosave interrupted, so the save
    /// is the one before it (to be said to the person resuming).
    pub torn: Option<TornTail>,
    /// How a format-6 file was laid out, for the writer of a plain resume to append to.
    pub layout: Option<SegmentLayout>,
    /// The source files changed since the save, accepted by [`LoadOptions`] (to be said to
    /// the person resuming); the session's [`Session::accepted_changes`] has them after
    /// those of earlier resumes, for the run's summary.
    pub changed_sources: Vec<SourceChange>,
}

/// Loads a save of either format, checks it against the world of its scenario and
/// restores its session; a file that world was built from and that changed since the save
/// is refused ([`load_with`] can accept it).
pub fn load(path: &Path) -> Result<Restored, SaveError> {
    load_with(path, LoadOptions::default())
}

/// [`load`] as `options` say. The recorded files are compared with the files as they are
/// before anything is built (a file gone is named, not met as a URDF that cannot be read),
/// and the files the new session read with the record after.
pub fn load_with(path: &Path, options: LoadOptions) -> Result<Restored, SaveError> {
    let file = path.display().to_string();
    let mut save = read(path)?;
    save.scenario.source = file.clone();
    check_settings(&save.scenario, &file)?;
    let mut changes = save
        .sources
        .as_deref()
        .map(changed_sources)
        .unwrap_or_default();
    refuse_changes(&changes, options.accept_changed, &file)?;
    let session = Session::new(save.scenario.clone()).map_err(|source| SaveError::Scenario {
        file: file.clone(),
        source: Box::new(source),
    })?;
    if let Some(recorded) = &save.sources {
        let unrecorded = unrecorded_sources(recorded, session.sources());
        refuse_changes(&unrecorded, options.accept_changed, &file)?;
        changes.extend(unrecorded);
    }
    check_save(&save, &SaveWorld::of(&session), &file)?;
    let state = save.state.into_state(save.scenario.learner.inverse);
    // The history's accepted changes, then this resume's: the save's `sources` will record
    // the files as they are, and this list what they were before.
    let mut accepted = save.accepted_changes;
    accepted.extend(changes.iter().cloned());
    Ok(Restored {
        session: session
            .with_restored(state, save.evaluations, save.budget)
            .with_accepted_changes(accepted),
        run_folder: save.run_folder,
        outputs: save.outputs,
        format_version: save.format_version,
        torn: save.torn,
        layout: save.layout,
        changed_sources: changes,
    })
}
