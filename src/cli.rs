//! The command line (clap): what `sgim` can be asked to do.

use std::path::PathBuf;

use clap::{Parser, Subcommand};
use sgim::bench::all_bench;

use sgim::experiment::Shard;
use sgim::learner::{Algorithm, UnknownAlgorithmError};
use sgim::session::EvaluationMode;

/// sgim: a simulated YuMi arm that learns to act on an interactive table from its own
/// curiosity and from teachers (SGIM-PB).
#[derive(Debug, Parser)]
#[command(name = "sgim", version, about, long_about = None)]
pub struct Cli {
    /// What to do; without a command, sgim opens the console on the embedded operator
    /// scenario (the YuMi arm and the table, SGIM-PB with its teachers and the operator's
    /// inbox).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scenario and print the world's facts and its table reachability (a
    /// warning on stderr below 90%).
    #[command(group(clap::ArgGroup::new("mode").args(["compose", "place_table"])))]
    Check {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Also execute every PolicyTeacher1 x PolicyTeacher2 demonstration pair in both
        /// orders and report the share that moves both objects (skills compose).
        #[arg(long)]
        compose: bool,
        /// Instead search table placements in front of the arm on its work surface
        /// (distance from the base, lateral offset; candidates from the arm's reach) and
        /// print the one with the most reachable grid points as a `table: (...)` fragment
        /// to paste into the scenario's world (about 40 s on the embedded YuMi).
        #[arg(long)]
        place_table: bool,
        /// Print JSON instead of text; with `--compose` (key `compose_share`) or
        /// `--place-table` (keys `current`, `best`, `fragment`, ...).
        #[arg(long, requires = "mode")]
        json: bool,
    },
    /// Open the operator's console on a scenario (the embedded operator scenario when
    /// omitted), or on a save with --resume: watch the learner, answer its requests from
    /// the inbox, teach, save, load.
    Console(ConsoleArgs),
    /// Run a scenario headless to its episode budget and write its outputs (eval.csv,
    /// episodes.csv, policy_sizes.csv, strategy_choices.csv, summary.json, SVG figures).
    Run(RunArgs),
    /// Continue a saved run exactly where it stopped; its outputs continue the earlier ones
    /// (in the run's own folder, its CSVs are cut back to where the save recorded them and
    /// continued; elsewhere they are written anew from the save). A format-2 save is
    /// converted to format 3. With `--save NEW`, branch instead: continue into a new save
    /// and run folder, leaving SAVE and its folder as they are.
    Resume(ResumeArgs),
    /// Compare algorithms over seeds: every scenario x algorithm x seed x evaluation mode
    /// as an independent headless run in its own folder of DIR, `--jobs` at a time, plus
    /// the "teachers" reference. Runs already complete in DIR are not run again; a run that
    /// fails is reported and the others go on. `sgim report DIR` draws the comparison.
    Experiment(ExperimentArgs),
    /// Merge run folders (experiments' folders, or single runs, gathered from anywhere)
    /// into a report: the paper's figures 4 to 7 as SVG, mean and spread over seeds, and
    /// `report.md` with the final errors, the timing and the paper's claims checked.
    Report(ReportArgs),
    /// Summarise a save (scenario, episodes, spaces reached, last errors, strategy counts)
    /// without resuming it.
    Inspect {
        /// The save file.
        save: PathBuf,
    },
    /// Generate the policy teachers' demonstration sets by IK-seeded optimisation in the
    /// simulator and write them as RON (the committed sets are `assets/demos/`, seed 0).
    Demos {
        /// Make the sets for this scenario's arm and table (its `world.urdf`, `tip_link`,
        /// `table`, `surface_z`...); the embedded YuMi when omitted.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Output folder. Default: the scenario's `world.demos` with `--scenario` (one of
        /// the two is needed then), else `assets/demos`.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Seed of the searches.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// A small budget, seconds instead of minutes, for tests and first trials: 3, 2, 2
        /// and 2 demonstrations (PolicyTeacher0, 1, 2, 34), one search of at most 3,000
        /// primitives per aim, short refinements against mimicry's noise, 20 noisy
        /// repetitions per demonstration. Not for experiments.
        #[arg(long)]
        quick: bool,
    },
    /// Measure the speed of a part of sgim; without a target, every benchmark in turn
    /// (world, learner, a save of the learner's session, console) and one table of their
    /// figures.
    #[command(args_conflicts_with_subcommands = true)]
    Bench {
        /// What to measure (every benchmark when omitted).
        #[command(subcommand)]
        target: Option<BenchTarget>,
        /// The sizes of the benchmarks, without a target.
        #[command(flatten)]
        all: AllBenchArgs,
    },
}

/// Arguments of `sgim console`.
#[derive(Debug, Default, clap::Args)]
pub struct ConsoleArgs {
    /// Scenario file (RON); the embedded operator scenario (scenarios/yumi_operator.ron)
    /// when omitted.
    #[arg(conflicts_with = "resume")]
    pub scenario: Option<PathBuf>,
    /// Continue a save instead (its scenario, its run folder).
    #[arg(long)]
    pub resume: Option<PathBuf>,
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
    /// Seeds 0 to N-1 for each algorithm.
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// Episodes of every run (each scenario's budget when omitted).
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
    /// The save file (format 3, or format 2 of earlier builds).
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
}

/// Arguments of `sgim run`.
#[derive(Debug, Default, clap::Args)]
pub struct RunArgs {
    /// Scenario file (RON); the embedded default when omitted.
    pub scenario: Option<PathBuf>,
    /// Episode budget (the scenario's when omitted).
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
    /// header and a postcard body) and as all-RON format 2: sizes and times.
    Save {
        /// The save file.
        save: PathBuf,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Step a scenario's session without writing files: episodes per second, microseconds
    /// per episode apart from evaluations, and per segment of the run.
    Learner {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Episodes (the scenario's budget when omitted).
        #[arg(long)]
        episodes: Option<usize>,
        /// Episodes per timed segment.
        #[arg(long, default_value_t = all_bench::DEFAULT_SEGMENT)]
        segment: usize,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Run the same session headless, then under the console (worker thread, 160 x 50
    /// frames at 30 a second on a test backend, a key every 100 ms): the ratio of their
    /// paces, frame times, key-to-frame latency.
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
