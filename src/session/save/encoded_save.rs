//! A session encoded for saving, not yet checksummed nor laid out: the part of a save that
//! must happen between two episodes (the state changes with the next one). The rest, the
//! checksum, the header text and the write, can follow on another thread.

use std::path::{Path, PathBuf};

use crate::eval::evaluation::Evaluation;
use crate::learner::Episode;
use crate::session::save::body_error::BodyError;
use crate::session::save::checksum::Crc32;
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::postcard_body::{EncodedEpisodes, StateParts, encode_state};
use crate::session::save::save_error::SaveError;
use crate::session::save::save_frame::frame_head;
use crate::session::save::save_header::SaveHeader;
use crate::session::save::save_record::SaveRecord;
use crate::session::scenario::{Scenario, WorldSettings};
use crate::session::session::Session;

/// The format this build writes. Version 3: a RON header and a postcard body; version 4
/// adds the operator's inbox to the body; version 5 has the scenario's
/// `learner.mimicry_noise` (older saves ran with 0.02 and resume with it). It reads 4, 3
/// and 2 (all RON).
pub const SAVE_FORMAT_VERSION: u32 = 5;

/// The first format whose scenario says its mimicry noise.
pub const MIMICRY_NOISE_FORMAT_VERSION: u32 = 5;

/// A session's header and postcard body: its state part and its episodes.
pub struct EncodedSave {
    header: SaveHeader,
    state: Vec<u8>,
    episodes: EncodedEpisodes,
    file: String,
}

impl EncodedSave {
    /// Encodes `session`, adding its new episodes to those `episodes` holds encoded (from
    /// the previous save of the same session, or none); `file` names the save in errors.
    /// Paths in the header are made absolute, so the save resumes from any working folder.
    pub fn of(
        session: &Session,
        run_folder: Option<&Path>,
        outputs: &OutputMarks,
        file: &str,
        episodes: EncodedEpisodes,
    ) -> Result<Self, SaveError> {
        let learner = &session.learner().state;
        Self::of_parts(
            Parts {
                scenario: session.scenario(),
                budget: session.budget(),
                evaluations: session.evaluations(),
                episodes: learner.memory.episodes(),
                state: StateParts {
                    spaces: learner.memory.spaces(),
                    interest: &learner.interest,
                    rng: &learner.rng,
                    pending: &learner.pending,
                    inbox: &learner.inbox,
                },
            },
            run_folder,
            outputs,
            file,
            episodes,
        )
    }

    /// Encodes a save given as plain data, checked or not: how tools and tests write the
    /// saves a hand edit or a defect could leave, to prove the loader refuses them.
    pub fn of_record(record: &SaveRecord, file: &str) -> Result<Self, SaveError> {
        let state = &record.state;
        Self::of_parts(
            Parts {
                scenario: &record.scenario,
                budget: record.budget,
                evaluations: &record.evaluations,
                episodes: &state.memory.episodes,
                state: StateParts {
                    spaces: &state.memory.spaces,
                    interest: &state.interest,
                    rng: &state.rng,
                    pending: &state.pending,
                    inbox: &state.inbox,
                },
            },
            record.run_folder.as_deref(),
            &record.outputs.clone().unwrap_or_default(),
            file,
            EncodedEpisodes::default(),
        )
    }

    fn of_parts(
        parts: Parts<'_>,
        run_folder: Option<&Path>,
        outputs: &OutputMarks,
        file: &str,
        mut episodes: EncodedEpisodes,
    ) -> Result<Self, SaveError> {
        let encode_error = |error: BodyError| SaveError::Encode {
            file: file.to_string(),
            reason: error.to_string(),
        };
        episodes.extend(parts.episodes).map_err(encode_error)?;
        let spaces = parts.state.spaces;
        let state =
            encode_state(parts.evaluations, parts.state, &episodes).map_err(encode_error)?;
        let header = SaveHeader {
            format_version: SAVE_FORMAT_VERSION,
            scenario: map_paths(parts.scenario, absolute),
            episodes: parts.episodes.len(),
            budget: parts.budget,
            last_errors: crate::session::save::save_header::last_errors(spaces, parts.evaluations),
            run_folder: run_folder.map(absolute),
            outputs: outputs.clone(),
            body_bytes: (state.len() + episodes.bytes().len()) as u64,
            body_crc32: 0,
        };
        Ok(Self {
            header,
            state,
            episodes,
            file: file.to_string(),
        })
    }

    /// Checksums the body and lays the file out: the header and separator, the body's
    /// state part and its episodes, written in this order. The encoded episodes come back
    /// with them, for the next save.
    pub fn into_parts(mut self) -> Result<(Vec<u8>, Vec<u8>, EncodedEpisodes), SaveError> {
        let mut crc = Crc32::new();
        crc.update(&self.state);
        crc.update(self.episodes.bytes());
        self.header.body_crc32 = crc.finalize();
        let head = frame_head(&self.header, &self.file)?;
        Ok((head, self.state, self.episodes))
    }

    /// The whole file in one buffer.
    pub fn into_bytes(self) -> Result<Vec<u8>, SaveError> {
        let (mut head, state, episodes) = self.into_parts()?;
        head.extend_from_slice(&state);
        head.extend_from_slice(episodes.bytes());
        Ok(head)
    }
}

/// What a save is encoded from.
struct Parts<'a> {
    scenario: &'a Scenario,
    budget: usize,
    evaluations: &'a [Evaluation],
    episodes: &'a [Episode],
    state: StateParts<'a>,
}

/// The scenario with `change` applied to its file paths (URDF, benchmark).
pub(crate) fn map_paths(scenario: &Scenario, change: impl Fn(&Path) -> PathBuf) -> Scenario {
    let mut scenario = scenario.clone();
    if let WorldSettings::Arm(settings) = &mut scenario.world
        && let Some(urdf) = settings.urdf.as_mut()
    {
        *urdf = change(urdf);
    }
    if let Some(benchmark) = scenario.evaluation.benchmark.as_mut() {
        *benchmark = change(benchmark);
    }
    scenario
}

/// `path` made absolute from the working folder (kept as it is if that fails).
fn absolute(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}
