//! The runs a report is made of, found in the folders given (an experiment's folder, its
//! shards' folders gathered from other machines, single run folders), grouped into arms:
//! one algorithm (of one scenario) in one evaluation mode, over seeds.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::experiment::{ExperimentLog, ExperimentRecord};
use crate::learner::algorithm::ALGORITHMS;
use crate::report::report_error::ReportError;
use crate::report::run_record::RunRecord;

/// The runs of one algorithm in one evaluation mode, by seed.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    /// How the report names it: the algorithm, or `algorithm (scenario)` when the
    /// algorithm ran on several scenarios.
    pub label: String,
    /// The algorithm's name.
    pub algorithm: String,
    /// `nn` or `exec`.
    pub mode: String,
    /// Its runs, by seed.
    pub runs: Vec<RunRecord>,
}

impl Arm {
    /// The final errors of `space` over the arm's seeds.
    pub fn final_errors(&self, space: &str) -> Vec<f64> {
        self.runs
            .iter()
            .filter_map(|r| r.final_error(space))
            .collect()
    }
}

/// Every run found, and the experiments' records.
#[derive(Clone, Debug, PartialEq)]
pub struct RunCollection {
    /// The arms, in algorithm order (the paper's), then label, then mode (nn first).
    pub arms: Vec<Arm>,
    /// The records of the experiments (and shards) whose folders were given, by shard.
    pub records: Vec<ExperimentRecord>,
    /// Folders that hold a run's growing CSVs but no summary: runs in progress, or killed
    /// (left out of the report).
    pub unfinished: Vec<PathBuf>,
}

impl RunCollection {
    /// Finds the runs in `folders`: each a run folder, or a folder whose sub-folders (or
    /// theirs) are. The same run found twice (a shard copied into two places) counts once;
    /// found twice with different final errors, it is refused.
    pub fn gather(folders: &[PathBuf]) -> Result<Self, ReportError> {
        let mut runs: BTreeMap<(String, String, String, u64, String), RunRecord> = BTreeMap::new();
        let mut records = Vec::new();
        let mut unfinished = Vec::new();
        for folder in folders {
            if !folder.is_dir() {
                return Err(ReportError::io(
                    folder,
                    std::io::Error::new(std::io::ErrorKind::NotFound, "no such folder"),
                ));
            }
            let mut found = Vec::new();
            search(folder, 2, &mut found, &mut records, &mut unfinished)?;
            for run_folder in found {
                let run = RunRecord::read(&run_folder)?;
                let key = (
                    run.summary.scenario.clone(),
                    run.summary.algorithm.clone(),
                    arm_name(&run),
                    run.summary.run_seed(),
                    run.summary.eval_mode.clone(),
                );
                match runs.get(&key) {
                    Some(first) if same_results(first, &run) => {}
                    Some(first) => {
                        return Err(ReportError::Conflict {
                            run: format!("{} {}{} seed {} {}", key.0, key.1, key.2, key.3, key.4),
                            first: first.folder.clone(),
                            second: run.folder,
                        });
                    }
                    None => {
                        runs.insert(key, run);
                    }
                }
            }
        }
        if runs.is_empty() {
            let names: Vec<String> = folders.iter().map(|f| f.display().to_string()).collect();
            return Err(ReportError::NoRuns {
                folders: names.join(", "),
            });
        }
        // By slice, then as written: the order the folders were given in does not matter.
        records.sort_by_cached_key(|r| {
            (
                r.shard.clone(),
                serde_json::to_string(r).unwrap_or_default(),
            )
        });
        records.dedup();
        unfinished.sort();
        unfinished.dedup();
        Ok(Self {
            arms: arms_of(runs.into_values().collect()),
            records,
            unfinished,
        })
    }

    /// The arm of `algorithm` in `mode`, when exactly one has that label.
    pub fn arm(&self, label: &str, mode: &str) -> Option<&Arm> {
        self.arms
            .iter()
            .find(|arm| arm.label == label && arm.mode == mode)
    }

    /// The scenarios the runs were made on, in name order.
    pub fn scenarios(&self) -> Vec<String> {
        let mut names: Vec<String> = self
            .arms
            .iter()
            .flat_map(|a| a.runs.iter().map(|r| r.summary.scenario.clone()))
            .collect();
        names.sort();
        names.dedup();
        names
    }

    /// The runs made on `scenario` alone, in arms named as if no other scenario were there
    /// (so that the claims find `sgim-pb`, not `sgim-pb (scenario)`); no records.
    pub fn of_scenario(&self, scenario: &str) -> Self {
        let runs = self
            .arms
            .iter()
            .flat_map(|a| a.runs.iter())
            .filter(|r| r.summary.scenario == scenario)
            .cloned()
            .collect();
        Self {
            arms: arms_of(runs),
            records: Vec::new(),
            unfinished: Vec::new(),
        }
    }

    /// The modes present, nn first.
    pub fn modes(&self) -> Vec<String> {
        let mut modes: Vec<String> = self.arms.iter().map(|a| a.mode.clone()).collect();
        modes.sort_by_key(|m| mode_rank(m));
        modes.dedup();
        modes
    }
}

fn mode_rank(mode: &str) -> (usize, String) {
    match mode {
        "nn" => (0, String::new()),
        "exec" => (1, String::new()),
        other => (2, other.to_string()),
    }
}

/// Two finds of one run agree when their histories ended the same.
fn same_results(a: &RunRecord, b: &RunRecord) -> bool {
    a.summary.episodes == b.summary.episodes
        && a.summary.final_errors == b.summary.final_errors
        && a.evaluations == b.evaluations
}

/// Run folders under `folder`, `depth` levels down at most, in name order; experiment
/// records on the way.
fn search(
    folder: &Path,
    depth: usize,
    runs: &mut Vec<PathBuf>,
    records: &mut Vec<ExperimentRecord>,
    unfinished: &mut Vec<PathBuf>,
) -> Result<(), ReportError> {
    if RunRecord::is_run_folder(folder) {
        runs.push(folder.to_path_buf());
        return Ok(());
    }
    if folder.join("episodes.csv").is_file() || folder.join("eval.csv").is_file() {
        unfinished.push(folder.to_path_buf());
        return Ok(());
    }
    let mut entries: Vec<PathBuf> = std::fs::read_dir(folder)
        .map_err(|source| ReportError::io(folder, source))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for entry in entries {
        let name = entry
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if entry.is_dir() && depth > 0 {
            search(&entry, depth - 1, runs, records, unfinished)?;
        } else if name.starts_with("experiment") && name.ends_with(".json") {
            let text = crate::input_file::read_text(&entry, crate::input_file::MAX_TEXT_BYTES)
                .map_err(|source| ReportError::io(&entry, source))?;
            let log: ExperimentLog =
                serde_json::from_str(&text).map_err(|error| ReportError::Invalid {
                    path: entry.clone(),
                    message: error.to_string(),
                })?;
            records.extend(log.sessions);
        }
    }
    Ok(())
}

/// What sets a run's arm apart besides its algorithm: the operator script that taught it
/// (` + teach`) and the save it branched from (` from base`); empty for a plain run.
fn arm_name(run: &RunRecord) -> String {
    let provenance = &run.summary.provenance;
    let mut name = String::new();
    if let Some(teaching) = provenance.teaching() {
        name.push_str(&format!(" + {teaching}"));
    }
    if let Some(origin) = &provenance.branched_from {
        let stem = std::path::Path::new(&origin.save)
            .file_stem()
            .map_or_else(|| origin.save.clone(), |s| s.to_string_lossy().into_owned());
        name.push_str(&format!(" from {stem}"));
    }
    name
}

/// Groups runs into arms and orders them.
fn arms_of(runs: Vec<RunRecord>) -> Vec<Arm> {
    let mut scenarios: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for run in &runs {
        let names = scenarios.entry(run.summary.algorithm.clone()).or_default();
        if !names.contains(&run.summary.scenario) {
            names.push(run.summary.scenario.clone());
        }
    }
    let mut arms: BTreeMap<(usize, String, (usize, String)), Arm> = BTreeMap::new();
    for run in runs {
        let algorithm = run.summary.algorithm.clone();
        let mut label = format!("{algorithm}{}", arm_name(&run));
        if scenarios[&algorithm].len() > 1 {
            label.push_str(&format!(" ({})", run.summary.scenario));
        }
        let rank = ALGORITHMS
            .iter()
            .position(|a| a.name() == algorithm)
            .unwrap_or(ALGORITHMS.len());
        let mode = run.summary.eval_mode.clone();
        arms.entry((rank, label.clone(), mode_rank(&mode)))
            .or_insert_with(|| Arm {
                label,
                algorithm,
                mode,
                runs: Vec::new(),
            })
            .runs
            .push(run);
    }
    arms.into_values()
        .map(|mut arm| {
            arm.runs.sort_by_key(|r| r.summary.run_seed());
            arm
        })
        .collect()
}
