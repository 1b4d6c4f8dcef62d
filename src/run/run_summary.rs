//! The end of a run (SPEC 5): the figures, `policy_sizes.csv`, `strategy_choices.csv` and
//! `summary.json`, written from the session once its last evaluation is made.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::eval::policy_sizes::policy_size_shares;
use crate::figures::{EvaluationRow, evaluation_figure, policy_size_figure, strategy_figure};
use crate::math::Real;
use crate::run::RunProvenance;
use crate::run::output_error::OutputError;
use crate::run::request_tally::RequestTally;
use crate::run::run_outputs::{write_policy_sizes, write_summary};
use crate::run::strategy_choices::StrategyChoices;
use crate::session::Session;
use crate::world::{AnyWorld, World};

/// The table's geometry, for `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableGeometry {
    /// Width, metres.
    pub table_width: Real,
    /// Depth, metres.
    pub table_depth: Real,
    /// Object radius, metres.
    pub object_radius: Real,
}

/// `summary.json`; read back by `sgim experiment` (is a run complete?) and `sgim report`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    pub seed: u64,
    /// The evaluation mode of `final_errors` and `eval.csv` (`nn` or `exec`; empty in the
    /// summaries of earlier builds, which did not record it).
    #[serde(default)]
    pub eval_mode: String,
    /// Episodes in the memory at the end.
    pub episodes: usize,
    /// Wall-clock seconds of this process's part of the run, evaluations and saves included.
    pub seconds: Real,
    /// Of which writing saves.
    pub save_seconds: Real,
    /// Bytes this process's saves wrote (whole files and appended segments; 0 in the
    /// summaries of earlier builds, which did not record it).
    #[serde(default)]
    pub save_bytes_written: u64,
    /// Episodes run by this process per second of learning (evaluations included, saves
    /// excluded: they are the save benchmark's figure).
    pub episodes_per_second: Real,
    /// Final errors: `global` and one per space.
    pub final_errors: BTreeMap<String, Real>,
    /// Per goal space, per strategy: the share of the space's interest-driven draws
    /// (`strategy_choices.csv` has the counts); empty for a space with none.
    pub interest_shares: BTreeMap<String, BTreeMap<String, Real>>,
    /// The world's name.
    pub world: String,
    /// The table's geometry (the YuMi world only).
    pub geometry: Option<TableGeometry>,
    /// The operator script that taught the run, and for a branch the save it continued
    /// (absent in the summaries of earlier builds).
    #[serde(default, flatten)]
    pub provenance: RunProvenance,
    /// Operator requests the learner filed (runs with the operator strategies only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub requests_filed: Option<usize>,
    /// The share of them the teacher's suggestion could answer as it stood.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answerable_share: Option<Real>,
    /// The same from episode 1,000 on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answerable_share_after_1000: Option<Real>,
    /// Requests that left the inbox unanswered (expired, pushed out, replaced).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub requests_expired: Option<usize>,
    /// The inbox's mean number of open requests over the run's episodes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inbox_mean: Option<Real>,
}

impl RunSummary {
    /// The seed that drew the run's choices: a branch's fresh seed if it was given one,
    /// else the scenario's.
    pub fn run_seed(&self) -> u64 {
        self.provenance
            .branched_from
            .as_ref()
            .and_then(|b| b.seed)
            .unwrap_or(self.seed)
    }
}

/// Writes the end-of-run files and returns the summary.
pub fn write_run_summary(
    session: &Session,
    folder: &Path,
    start_episodes: usize,
    (seconds, save_seconds, save_bytes_written): (Real, Real, u64),
    provenance: &RunProvenance,
    requests: Option<&RequestTally>,
) -> Result<RunSummary, OutputError> {
    let world = session.world();
    let spaces = world.spaces();
    let memory = session.learner().memory();
    let names: Vec<String> = spaces.iter().map(|s| s.name.clone()).collect();
    let size_spaces: Vec<usize> = match world {
        AnyWorld::Yumi(_) => vec![0, 1, 4],
        AnyWorld::PlanarArm(_) => vec![0],
    };
    let shares = policy_size_shares(memory, session.benchmark(), &size_spaces);
    write_policy_sizes(folder, spaces, &shares)?;

    let rows: Vec<EvaluationRow> = session
        .evaluations()
        .iter()
        .map(|e| EvaluationRow {
            episode: e.episode,
            global: e.global,
            per_space: e.per_space.clone(),
        })
        .collect();
    let figure = |r: Result<(), _>| {
        r.map_err(|e: crate::figures::FigureError| OutputError::Figure(e.to_string()))
    };
    figure(evaluation_figure(
        &folder.join("evaluation.svg"),
        &names,
        &rows,
    ))?;
    let choices = StrategyChoices::of(session.learner());
    choices.write_csv(folder)?;
    figure(strategy_figure(
        &folder.join("strategies.svg"),
        &names,
        &choices.strategies,
        &choices.totals(),
    ))?;
    let triples: Vec<(usize, usize, Real)> =
        shares.iter().map(|s| (s.space, s.size, s.share)).collect();
    figure(policy_size_figure(
        &folder.join("policy_sizes.svg"),
        &names,
        &triples,
    ))?;

    let mut final_errors = BTreeMap::new();
    if let Some(last) = session.evaluations().last() {
        final_errors.insert("global".to_string(), last.global);
        for (name, error) in names.iter().zip(&last.per_space) {
            final_errors.insert(name.clone(), *error);
        }
    }
    let run_here = memory.len() - start_episodes;
    let summary = RunSummary {
        scenario: session.scenario().name.clone(),
        algorithm: session.scenario().algorithm.name().to_string(),
        seed: session.scenario().seed,
        eval_mode: String::from(session.scenario().evaluation.mode),
        episodes: memory.len(),
        seconds,
        save_seconds,
        save_bytes_written,
        episodes_per_second: run_here as Real / (seconds - save_seconds).max(1e-9),
        final_errors,
        interest_shares: choices.interest_shares(),
        world: world.name().to_string(),
        geometry: world.yumi().map(|yumi| TableGeometry {
            table_width: yumi.table().width,
            table_depth: yumi.table().depth,
            object_radius: yumi.table().object_radius,
        }),
        provenance: provenance.clone(),
        requests_filed: requests.map(|r| r.filed),
        answerable_share: requests.and_then(RequestTally::share),
        answerable_share_after_1000: requests.and_then(RequestTally::settled_share),
        requests_expired: requests.map(|r| r.expired),
        inbox_mean: requests.and_then(RequestTally::inbox_mean),
    };
    write_summary(folder, &summary)?;
    Ok(summary)
}
