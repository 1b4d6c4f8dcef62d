//! The arguments of each command (a child of `cli.rs`).

use std::path::PathBuf;

use clap::Subcommand;
use sgim::bench::all_bench;
use sgim::experiment::Shard;
use sgim::learner::{Algorithm, UnknownAlgorithmError};
use sgim::session::EvaluationMode;

/// Arguments of `sgim console`.
#[derive(Debug, clap::Args)]
pub struct ConsoleArgs {
    /// Scenario file (RON); the embedded operator scenario (scenarios/yumi_operator.ron)
    /// when omitted.
    #[arg(conflicts_with = "resume")]
    pub scenario: Option<PathBuf>,
    /// Its options, which `sgim` without a command takes too.
    #[command(flatten)]
    pub options: ConsoleOptions,
}

/// The console's options: those of `sgim console`, and of `sgim` without a command (which
/// takes no scenario, so that a mistyped command is still refused as one).
#[derive(Debug, clap::Args)]
pub struct ConsoleOptions {
    /// Continue a save instead (its scenario, its run folder).
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// With --resume: carry on although a file the save's world was built from changed
    /// since the save (see `sgim resume --accept-changed`).
    #[arg(long, requires = "resume")]
    pub accept_changed: bool,
    /// An operator script whose timed actions and rule apply as in `sgim run` (the person
    /// at the console can change the rule); implies the operator strategies.
    #[arg(long)]
    pub operator: Option<PathBuf>,
    /// The save file of a new session (default `saves/<scenario>-<seed>.save`).
    #[arg(long, conflicts_with = "resume")]
    pub save: Option<PathBuf>,
    /// Output folder (default `runs/<scenario>-<seed>/`, or the save's).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw with ASCII dots instead of braille (terminals without braille fonts).
    #[arg(long)]
    pub ascii: bool,
}

/// Arguments of `sgim experiment`.
#[derive(Debug, clap::Args)]
pub struct ExperimentArgs {
    /// Scenario files; the embedded default when omitted. Without `--algorithms`, a named
    /// scenario runs its own algorithm and the embedded default runs the paper's four.
    pub scenarios: Vec<PathBuf>,
    /// Algorithms, comma-separated, each run on every scenario (random-policy, sagg-riac,
    /// sgim-acts, sgim-pb, goal-babbling, teachers).
    #[arg(long, value_delimiter = ',', value_parser = parse_algorithm)]
    pub algorithms: Option<Vec<Algorithm>>,
    /// Seeds 0 to N-1 for each algorithm (at most 10,000, and at most 100,000 runs in
    /// all).
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// Episodes of every run (each scenario's budget when omitted; the teachers reference
    /// replays each demonstration once whatever this says).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Runs at a time (the machine's cores when omitted).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub jobs: Option<u64>,
    /// Evaluation mode; `both` makes two runs per algorithm and seed (each scenario's mode
    /// when omitted).
    #[arg(long, value_enum)]
    pub eval_mode: Option<ExperimentEvalMode>,
    /// The experiment's folder: one folder and one save per run, and its record.
    #[arg(long, default_value = "runs/experiment")]
    pub out: PathBuf,
    /// Leave out the "teachers" reference.
    #[arg(long)]
    pub no_teachers: bool,
    /// Print the runs not yet complete in DIR as one ready `sgim run` command per line
    /// (for a scheduler: SLURM, GNU parallel) instead of running them; DIR is made.
    #[arg(long)]
    pub plan: bool,
    /// Only the K-th of N slices of the runs (dealt round-robin), e.g. `--shard 2/4`.
    #[arg(long)]
    pub shard: Option<Shard>,
    /// "What if": branch every run from this save (`sgim resume SAVE --save NEW --seed S`)
    /// instead of starting from scenarios; the arms are its `--operator` scripts and the
    /// arm "alone" without one, each on every seed, `--episodes` more episodes (to the
    /// saved budget when omitted).
    #[arg(long, value_name = "SAVE", conflicts_with_all = ["scenarios", "algorithms"])]
    pub from: Option<PathBuf>,
    /// An operator script, one arm each (repeat the option), beside the arm "alone"
    /// without one: for branches of `--from`, or for fresh runs of the scenarios (each
    /// with the operator strategies, as `sgim run --operator` gives them).
    #[arg(long, value_name = "SCRIPT")]
    pub operator: Vec<PathBuf>,
}

/// `sgim experiment --eval-mode` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ExperimentEvalMode {
    /// Nearest reached outcome.
    Nn,
    /// Re-execute L(point) for a sample of points.
    Exec,
    /// One run in each mode.
    Both,
}

impl ExperimentEvalMode {
    /// The modes to run.
    pub fn modes(self) -> Vec<EvaluationMode> {
        match self {
            Self::Nn => vec![EvaluationMode::Nn],
            Self::Exec => vec![EvaluationMode::Exec],
            Self::Both => vec![EvaluationMode::Nn, EvaluationMode::Exec],
        }
    }
}

/// Arguments of `sgim report`.
#[derive(Debug, clap::Args)]
pub struct ReportArgs {
    /// Folders holding run folders (searched two levels deep), or run folders.
    #[arg(required = true)]
    pub folders: Vec<PathBuf>,
    /// Where the report goes (`report.md` and the figures).
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// A Markdown file of findings, sections headed `## Claim N`, each put under its claim
    /// (why a claim does not hold is analysis the numbers alone do not give).
    #[arg(long)]
    pub findings: Option<PathBuf>,
}

/// Arguments of `sgim resume`.
#[derive(Debug, clap::Args)]
pub struct ResumeArgs {
    /// The save file (format 6, or formats 5, 4, 3 and 2 of earlier builds).
    pub save: PathBuf,
    /// Run this many more episodes (to the saved budget when omitted).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Output folder (the run's own folder, recorded in the save, when omitted; with
    /// --save NEW, `runs/<file stem of NEW>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Autosave every N episodes (the scenario's when omitted; 0: only at the end).
    #[arg(long)]
    pub save_every: Option<usize>,
    /// Branch: continue into this new save (it must not exist; naming SAVE itself is a
    /// plain resume) and a new run folder whose CSVs start with the saved history. SAVE
    /// and its run folder are only read, so branches of one save may run at once.
    #[arg(long = "save", value_name = "NEW")]
    pub branch: Option<PathBuf>,
    /// An operator script (RON) for the continued run, as `sgim run --operator`; actions
    /// before the save's episode are skipped. A learner saved without the operator
    /// strategies keeps without them: a script that answers requests is refused then.
    #[arg(long, value_name = "SCRIPT")]
    pub operator: Option<PathBuf>,
    /// A branch's learner draws from a fresh random generator seeded with S (without it,
    /// the saved generator continues, so a branch without a script equals the straight
    /// run).
    #[arg(long, value_name = "S", requires = "branch")]
    pub seed: Option<u64>,
    /// Carry on although a file the save's world, teachers or benchmark were built from
    /// (its URDF and meshes, a benchmark CSV, a demonstration folder) changed since the
    /// save: without it the resume is refused naming the file, and nothing is written.
    /// With it, each changed file is warned about, the run's summary.json lists them
    /// (`accepted_changes`) and the next save records the files as they are now, and the
    /// changes too: every later summary of the run (or of a branch of it) lists them.
    #[arg(long)]
    pub accept_changed: bool,
}

/// Arguments of `sgim run`.
#[derive(Debug, Default, clap::Args)]
pub struct RunArgs {
    /// Scenario file (RON); the embedded default when omitted.
    pub scenario: Option<PathBuf>,
    /// Episode budget (the scenario's when omitted). The teachers reference ignores it,
    /// saying so: it replays each demonstration once.
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Seed of the learner (the scenario's when omitted).
    #[arg(long)]
    pub seed: Option<u64>,
    /// The algorithm instead of the scenario's (random-policy, sagg-riac, sgim-acts,
    /// sgim-pb, goal-babbling, teachers).
    #[arg(long, value_parser = parse_algorithm)]
    pub algorithm: Option<Algorithm>,
    /// Output folder (default `runs/<scenario>-<seed>/`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Episodes between evaluations (the scenario's when omitted).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub eval_every: Option<u64>,
    /// Evaluation mode: nearest reached outcome, or re-execution of L(point).
    #[arg(long, value_enum)]
    pub eval_mode: Option<EvalModeArg>,
    /// A benchmark CSV (header `space,x0,x1,...`) instead of the built-in grids.
    #[arg(long)]
    pub benchmark: Option<PathBuf>,
    /// An operator script (RON) that answers requests and injects episodes; implies the
    /// operator strategies.
    #[arg(long)]
    pub operator: Option<PathBuf>,
    /// Autosave every N episodes (the scenario's `autosave_every` when omitted; 0: only at
    /// the end).
    #[arg(long)]
    pub save_every: Option<usize>,
    /// The save file (default `saves/<scenario>-<seed>.save`); its folder must exist,
    /// and it must not be the scenario, the benchmark, the script or an output.
    #[arg(long)]
    pub save: Option<PathBuf>,
    /// Replace a run already in the save or the run folder (refused otherwise; an
    /// operator's journal there is kept, the new one goes beside it).
    #[arg(long)]
    pub overwrite: bool,
}

/// `--eval-mode` values.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum EvalModeArg {
    /// Nearest reached outcome.
    Nn,
    /// Re-execute L(point) for a sample of points.
    Exec,
}

impl From<EvalModeArg> for EvaluationMode {
    fn from(mode: EvalModeArg) -> Self {
        match mode {
            EvalModeArg::Nn => EvaluationMode::Nn,
            EvalModeArg::Exec => EvaluationMode::Exec,
        }
    }
}

/// An algorithm's name, as scenarios write it.
pub fn parse_algorithm(name: &str) -> Result<Algorithm, UnknownAlgorithmError> {
    Algorithm::try_from(name.to_string())
}

/// Arguments of `sgim bench` without a target; each default is its own target's.
#[derive(Debug, clap::Args)]
pub struct AllBenchArgs {
    /// Scenario file (RON); the embedded default when omitted.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Episodes of the learner benchmark (the scenario's budget when omitted; its save is
    /// the save benchmark's) and of the console benchmark (5,000 when omitted).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Episodes per timed segment of the learner benchmark.
    #[arg(long, default_value_t = all_bench::DEFAULT_SEGMENT)]
    pub segment: usize,
    /// Random primitives of the world benchmark.
    #[arg(long, default_value_t = all_bench::DEFAULT_PRIMITIVES)]
    pub primitives: usize,
    /// Seed of the world benchmark's primitives.
    #[arg(long, default_value_t = all_bench::DEFAULT_WORLD_SEED)]
    pub seed: u64,
    /// Print one JSON object (keys `world`, `learner`, `save`, `console`, each the report
    /// of that target's `--json`) instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// What `sgim bench` measures.
#[derive(Debug, Subcommand)]
pub enum BenchTarget {
    /// Load a save and write it again in a scratch folder, in the format in use (a RON
    /// head and segments) and as all-RON format 2, then autosave as a run does: sizes,
    /// times and the bytes each autosave writes.
    ///
    /// Loads a save, writes it again in a scratch folder beside it (removed after; the save
    /// is only read) in the format in use and as all-RON format 2, and loads both back:
    /// `bytes`, `load_seconds`, `save_seconds` of the format in use (6), `ron_bytes`,
    /// `ron_load_seconds`, `ron_save_seconds` of format 2. Then continues the session for
    /// three autosave intervals (`append_every` episodes, the scenario's `autosave_every`),
    /// autosaving after each: `autosave_bytes` written by each, `autosave_appended` (a
    /// segment appended, or the save written whole again once it had grown five-fold),
    /// `autosave_seconds`, and `autosaved_file_bytes`.
    Save {
        /// The save file.
        save: PathBuf,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Step a scenario's session without writing files: episodes per second, microseconds
    /// per episode apart from evaluations, and per segment of the run.
    ///
    /// Steps a scenario's session without writing files: episodes per second, microseconds
    /// per episode apart from evaluations, and per segment of K episodes.
    Learner {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Episodes (the scenario's budget when omitted).
        #[arg(long)]
        episodes: Option<usize>,
        /// Episodes per timed segment.
        #[arg(long, default_value_t = all_bench::DEFAULT_SEGMENT)]
        segment: usize,
        /// Runs of the whole benchmark, each from a fresh session (at most 100): the
        /// figures are the median run's, with every run's microseconds per episode and the
        /// least of them (`runs_us_per_episode`, `min_us_per_episode`).
        #[arg(long, default_value_t = 1)]
        repeat: usize,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Run the same session headless, then under the console (worker thread, 160 x 50
    /// frames at 30 a second on a test backend, a key every 100 ms): the ratio of their
    /// paces, frame times, key-to-frame latency.
    ///
    /// Runs the same session (N = 5,000 episodes) headless through the driver, then under
    /// the console: the worker on its thread, the UI loop drawing 160 x 50 frames (at most
    /// 30 a second) on ratatui's TestBackend, a key every 100 ms:
    /// `headless_episodes_per_second`, `console_episodes_per_second`, `ratio`,
    /// `frame_ms_p50`, `frame_ms_p99`, `key_to_frame_ms_p99`. For a scenario with the
    /// operator strategies (`scenarios/yumi_operator.ron`), also the console's pace of the
    /// same learner without them (`console_without_operator_episodes_per_second`,
    /// `operator_pace_ratio`: with over without; the inbox must not slow the learner) and
    /// what the inbox did (`requests_filed`, `requests_expired`, `inbox_mean`).
    Console {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Episodes of each run.
        #[arg(long, default_value_t = all_bench::DEFAULT_CONSOLE_EPISODES)]
        episodes: usize,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Execute seeded random primitives from the start posture: primitives per second, the
    /// cost of a simulation step against bare forward kinematics, and what they did.
    ///
    /// Executes N (20,000) seeded random primitives from the start posture, one thread:
    /// primitives per second, ns per simulation step, ns of bare forward kinematics of the
    /// same postures, their ratio, and the shares that touched the table, picked an object
    /// up, or collided.
    World {
        /// Scenario file (RON); the embedded default when omitted.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Number of random primitives.
        #[arg(long, default_value_t = all_bench::DEFAULT_PRIMITIVES)]
        primitives: usize,
        /// Seed of the random primitives.
        #[arg(long, default_value_t = all_bench::DEFAULT_WORLD_SEED)]
        seed: u64,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
}
