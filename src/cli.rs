//! The command line (clap): what `sgim` can be asked to do.

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// sgim: a simulated YuMi arm that learns to act on an interactive table from its own
/// curiosity and from teachers (SGIM-PB).
#[derive(Debug, Parser)]
#[command(name = "sgim", version, about, long_about = None)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Cli {
    /// What to do; without a command, sgim opens the console on the embedded operator
    /// scenario (the YuMi arm and the table, SGIM-PB with its teachers and the operator's
    /// inbox).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Without a command, the console's options: `sgim --save S` is `sgim console --save
    /// S` (what `cargo run --release -- --save S` leads to).
    #[command(
        flatten,
        next_help_heading = "Console options (without a command, as `sgim console`)"
    )]
    pub console: ConsoleOptions,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scenario and print the world's facts and its table reachability (a
    /// warning on stderr below 90%).
    ///
    /// Validates a scenario and prints the world's facts: the arm, its collision shapes and
    /// the collision pairs tested (the arm's own, the torso, the left arm, obstacles), the
    /// work surface, the table geometry, the objects, the DMP constants, the outcome
    /// spaces, and the reachability figure (the share of a 40 x 40 grid of table points the
    /// tip can touch with a collision-free posture). With `--compose`, instead executes
    /// every PolicyTeacher1 x PolicyTeacher2 demonstration pair in both orders and prints
    /// the share that moves both objects (`--json`: `pairs`, `both_moved`,
    /// `compose_share`). Below 90% reachable, plain `check` warns on stderr (exit 0),
    /// naming the scenario and suggesting `--place-table`. With `--place-table`, instead
    /// searches table placements in front of the arm on its work surface (distance from the
    /// base and lateral offset on a lattice derived from the arm's reach, computed from its
    /// kinematic chain; object starts kept valid) and prints the current and the best
    /// placement's reachable points and a `table: (centre: (x, y), ...)` fragment to paste
    /// into the scenario's `world: Arm(...)` (`--json`: `current`, `best`, `fragment`,
    /// `lattice`, `full_sweeps`, `seconds`, ...; about 40 s on the embedded YuMi). With
    /// `--mimicry`, instead repeats every demonstration of the scenario's policy teachers
    /// 400 times under mimicry's noise and prints each teacher's share of repetitions that
    /// reach all its spaces, at the scenario's `learner.mimicry_noise` and at 0, 0.005,
    /// 0.01 and 0.02 (`--json`: `noise`, `repetitions`, `floor`, and per teacher
    /// `teachers.<name>.share`, `weakest`, `enough`, `by_noise`); it exits non-zero when a
    /// teacher is below 70% at the scenario's noise (SPEC 2.4).
    #[command(group(clap::ArgGroup::new("mode").args(["compose", "place_table", "mimicry"])))]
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
        /// Instead measure how often mimicry (400 noisy repetitions of every
        /// demonstration) reaches each policy teacher's spaces, at the scenario's noise and
        /// at 0, 0.005, 0.01 and 0.02.
        #[arg(long)]
        mimicry: bool,
        /// Print JSON instead of text; with `--compose` (key `compose_share`),
        /// `--place-table` (keys `current`, `best`, `fragment`, ...) or `--mimicry` (keys
        /// `teachers.<name>.share`, ...).
        #[arg(long, requires = "mode")]
        json: bool,
    },
    /// Open the operator's console on a scenario (the embedded operator scenario when
    /// omitted), or on a save with --resume: watch the learner, answer its requests from
    /// the inbox, teach, save, load.
    ///
    /// Opens the operator's console on the embedded operator scenario
    /// (`scenarios/yumi_operator.ron`: SGIM-PB, its teachers and the inbox), another
    /// scenario or a save. It writes the same run folder as `sgim run` (plus
    /// `operator_journal.ron` and `console.log`, where warnings go while the console owns
    /// the terminal), autosaves as it does, and saves on quit. Without a terminal on
    /// standard output it says so, points to `sgim run`, and exits with code 2.
    Console(ConsoleArgs),
    /// Run a scenario headless to its episode budget and write its outputs (eval.csv,
    /// episodes.csv, policy_sizes.csv, strategy_choices.csv, summary.json, SVG figures).
    ///
    /// Runs a scenario (the embedded default without one) headless to its budget, with a
    /// progress bar on stderr when it is a terminal. Writes into DIR (default
    /// `runs/<scenario>-<seed>/`): `eval.csv`, `episodes.csv` (its `duration_s` column: the
    /// robot time of the episode's policy within the URDF joint velocity limits),
    /// `policy_sizes.csv`, `strategy_choices.csv` (header
    /// `space,strategy,uniform,interest`: episodes per goal space and strategy whose draw
    /// was uniform, or interest-driven, a region drawn by interest), `summary.json` (with
    /// `interest_shares`: per space, per strategy, the share of the space's interest-driven
    /// draws; `{}` for a space with none), and the figures `evaluation.svg`,
    /// `strategies.svg`, `policy_sizes.svg`. Saves before the first episode, every N
    /// episodes (the scenario's `autosave_every`, 1,000; written on a thread of its own
    /// while learning goes on) and at the end into PATH (default
    /// `saves/<scenario>-<seed>.save`; see the README's "Saves"). A bad argument, scenario, benchmark,
    /// script, output folder or save path stops it before the first episode, with a message
    /// naming the file and position; so does a save or run folder that holds a run already,
    /// unless `--overwrite` (see the README's "Nothing you made is replaced" above).
    Run(RunArgs),
    /// Continue a saved run exactly where it stopped; its outputs continue the earlier ones
    /// (in the run's own folder, its CSVs are cut back to where the save recorded them and
    /// continued; elsewhere they are written anew from the save). A format-2 save is
    /// converted to format 3. With `--save NEW`, branch instead: continue into a new save
    /// and run folder, leaving SAVE and its folder as they are.
    ///
    /// Continues a save exactly where it stopped (N more episodes, or to the saved budget).
    /// In the run's own folder (the default) `eval.csv` and `episodes.csv` are first cut
    /// back to where the save recorded them, then continued, so rows written after the save
    /// by a run that crashed are dropped; in another folder, or when they are gone, they
    /// are written anew from the save's history. A format-2 save is converted to format 5
    /// at once ("converted from format 2"); saves of formats 2 and 3 resume in the waiting
    /// protocol they were made in, and saves of formats 2 to 4 with the mimicry noise of
    /// 0.02 they ran with. `--operator` applies a script to the continued run (its
    /// actions before the save's episode are skipped, with one warning; its `Fixed` answers
    /// start from the first); a learner saved without the operator strategies keeps without
    /// them, so a script that answers requests is refused for it. **Branching**, for "what
    /// if" experiments (one learner, two ways of teaching it): with `--save NEW` the run
    /// continues into NEW (which must not exist yet; naming SAVE is a plain resume) and a
    /// new folder (`--out`, default `runs/<stem of NEW>`, never SAVE's own), its CSVs
    /// starting with the saved history; SAVE and its folder are only read, not locked, so
    /// branches of one save may run at once. Without a script or `--seed`, a branch equals
    /// the straight run; `--seed S` gives the learner a fresh generator seeded with S at
    /// the branch point (the world's execution noise stays keyed by the scenario's seed).
    /// A file the save's world, teachers or benchmark were built from that changed since
    /// the save is refused, naming it, unless `--accept-changed`.
    Resume(ResumeArgs),
    /// Compare algorithms over seeds: every scenario x algorithm x seed x evaluation mode
    /// as an independent headless run in its own folder of DIR, `--jobs` at a time, plus
    /// the "teachers" reference. Runs already complete in DIR are not run again; a run that
    /// fails is reported and the others go on. `sgim report DIR` draws the comparison.
    ///
    /// Runs every scenario x algorithm x seed (0 to N-1, default 3) x evaluation mode as an
    /// independent headless run, J at a time (the machine's cores), each in
    /// `DIR/<scenario>-<algorithm>-<seed>-<mode>/` with its save beside it (written at the
    /// start and the end), plus the "teachers" reference; one progress bar for all
    /// (episodes done, episodes per second, time left, runs done). Without scenarios it
    /// runs the embedded default with the paper's four algorithms (random-policy,
    /// sagg-riac, sgim-acts, sgim-pb). A run whose folder holds it complete (its
    /// `summary.json`) is not run again, so the same command resumes an interrupted
    /// experiment; a run that fails is reported and the others go on (exit code 1 at the
    /// end). It appends its record to `DIR/experiment.json` (`experiment-shard-K-of-N.json`
    /// for a shard), a log with one entry per invocation: each run's status and seconds,
    /// and the wall time. `--plan` prints the runs not yet complete as one ready `sgim run`
    /// command per line instead; `--shard K/N` keeps the K-th of N slices (dealt
    /// round-robin). `--operator SCRIPT` (repeatable) makes one arm per script beside the
    /// arm "alone" without one, every run of it with the operator strategies and the script
    /// (`DIR/<scenario>-<algorithm>-<script stem>-<seed>-<mode>/`); `sgim report` then adds
    /// a teaching table (answers, final errors, first reach of each space, error reduction
    /// per answer, the Welch p against "alone"), as in `docs/results/teaching/`. See
    /// "Experiments" and `docs/experiments.md`.
    Experiment(ExperimentArgs),
    /// Merge run folders (experiments' folders, or single runs, gathered from anywhere)
    /// into a report: the paper's figures 4 to 7 as SVG, mean and spread over seeds, and
    /// `report.md` with the final errors, the timing and the paper's claims checked.
    ///
    /// Gathers the run folders in the DIRs (an experiment's folder, shards' folders from
    /// other machines, or run folders; the same run found twice counts once; a folder with
    /// a run's CSVs but no `summary.json`, unfinished, is left out and named on stderr) and
    /// writes into REPORT_DIR (default `report/`) `report.md` (final errors per algorithm
    /// and space, mean +- std over seeds, per evaluation mode; the timing; the paper's five
    /// claims, each holds / holds in part / does not hold / cannot be checked, with its
    /// numbers and tests) and the figures `fig4_global_<mode>.svg`,
    /// `fig5_spaces_<mode>.svg`, `fig6_strategies.svg`, `fig6_goal_spaces.svg`,
    /// `fig7_policy_sizes.svg`. `--findings`: a Markdown file whose `## Claim N` sections
    /// are put under their claims (why a claim does not hold is analysis; it survives a
    /// regenerated report). The same runs give the same report byte for byte, however they
    /// were gathered.
    Report(ReportArgs),
    /// Summarise a save (scenario, episodes, spaces reached, last errors, strategy counts)
    /// without resuming it.
    ///
    /// Summarises a save of either format: format, scenario, episodes, spaces reached, last
    /// errors, strategy counts, an open operator request.
    Inspect {
        /// The save file.
        save: PathBuf,
    },
    /// Generate the policy teachers' demonstration sets by IK-seeded optimisation in the
    /// simulator and write them as RON (the committed sets are `assets/demos/`, seed 0).
    ///
    /// Regenerates the policy teachers' demonstrations by IK-seeded optimisation in the
    /// simulator, each touch refined against mimicry's noise (the scenario's
    /// `learner.mimicry_noise`, 0.01 by default), then measures per teacher the share of
    /// 400 noisy repetitions of every demonstration that reach its spaces, and writes the
    /// sets only when every teacher reaches 70% (SPEC 2.4) unless told `--accept-below`
    /// (the committed sets in `assets/demos/` are seed 0; about 6 minutes). With `--scenario`, makes the sets
    /// for that scenario's arm and table and writes them to `--out DIR` or, without it, the
    /// scenario's `world.demos` folder. `--quick`: 3, 2, 2 and 2 demonstrations with much
    /// shorter searches (about 10 s on the YuMi), for tests and first trials, not
    /// experiments.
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
        /// repetitions per demonstration in the selection (the measured share is still
        /// over 400). Not for experiments.
        #[arg(long)]
        quick: bool,
        /// Write the sets even when a teacher's measured share is below 70% (it is still
        /// said, as a warning).
        #[arg(long)]
        accept_below: bool,
    },
    /// Measure the speed of a part of sgim; without a target, every benchmark in turn
    /// (world, learner, a save of the learner's session, console) and one table of their
    /// figures.
    ///
    /// Runs every benchmark below in turn, each at its own default size unless told
    /// (`--episodes` sizes the learner and the console, `--primitives` and `--seed` the
    /// world): the world, the learner, the save (a save of the learner's session as it
    /// ended, in a temporary folder), and the console (in a build with the `tui` feature);
    /// prints one table, a line per figure (benchmark, figure, value, unit), or with
    /// `--json` one object whose keys `world`, `learner`, `save`, `console` each hold that
    /// target's own `--json` report. About 16 s at the defaults (`docs/performance.md`).
    #[command(args_conflicts_with_subcommands = true)]
    Bench {
        /// What to measure (every benchmark when omitted).
        #[command(subcommand)]
        target: Option<BenchTarget>,
        /// The sizes of the benchmarks, without a target.
        #[command(flatten)]
        all: AllBenchArgs,
    },
    /// Print the command reference (docs/cli.md) from this help.
    #[command(hide = true)]
    CliReference,
}

/// The command line parsed, or refused as clap refuses it; a scenario named without a
/// command (`sgim scenarios/quick.ron`) is refused like any word that is no command (a
/// mistyped one must not be read as a path), with a tip naming the commands that take it.
pub fn parse() -> Cli {
    Cli::try_parse().unwrap_or_else(|error| {
        if let Some(tip) = scenario_tip(&error) {
            // Printing to stderr cannot be done better if it fails: the exit code says it.
            let _ = error.print();
            eprintln!("{tip}");
            std::process::exit(error.exit_code());
        }
        error.exit()
    })
}

/// The tip for a refused command that names a scenario: a `.ron` file, or a file at all.
fn scenario_tip(error: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if error.kind() != ErrorKind::InvalidSubcommand {
        return None;
    }
    let Some(ContextValue::String(word)) = error.get(ContextKind::InvalidSubcommand) else {
        return None;
    };
    let path = std::path::Path::new(word);
    (path.extension().is_some_and(|e| e == "ron") || path.is_file()).then(|| {
        format!(
            "  tip: a scenario opens in the console with `sgim console {word}`, or runs headless with `sgim run {word}`"
        )
    })
}

/// The command reference, `docs/cli.md`: every command's help as `sgim CMD --help` prints
/// it, at 100 columns, so the document and the program never disagree (a test compares
/// them; `sgim cli-reference > docs/cli.md` remakes it).
pub fn reference() -> String {
    use clap::CommandFactory;
    let mut top = Cli::command().term_width(100);
    top.build();
    let mut text = String::from(
        "# sgim command reference\n\nEvery command's `--help`, as the program prints it \
         (made by `sgim cli-reference > docs/cli.md`; a test checks the two agree). The \
         README keeps one line per command.\n",
    );
    let mut sections = vec![("sgim".to_string(), top.clone())];
    collect(&top, "sgim", &mut sections);
    for (name, mut command) in sections {
        let help = command.render_long_help().to_string();
        let help: Vec<&str> = help.lines().map(str::trim_end).collect();
        text.push_str(&format!(
            "\n## `{name}`\n\n```text\n{}\n```\n",
            help.join("\n")
        ));
    }
    text
}

/// Every visible subcommand under `command`, depth first, with its full name.
fn collect(command: &clap::Command, name: &str, into: &mut Vec<(String, clap::Command)>) {
    for sub in command.get_subcommands().filter(|s| !s.is_hide_set()) {
        if sub.get_name() == "help" {
            continue;
        }
        let full = format!("{name} {}", sub.get_name());
        into.push((full.clone(), sub.clone()));
        collect(sub, &full, into);
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn docs_cli_md_is_the_programs_own_help() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md");
        let written = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            written == super::reference(),
            "docs/cli.md differs from the help: remake it with `cargo run --release -- cli-reference > docs/cli.md`"
        );
    }
}

#[path = "cli_args.rs"]
mod args;
pub use args::{
    AllBenchArgs, BenchTarget, ConsoleArgs, ConsoleOptions, ExperimentArgs, ExperimentEvalMode,
    ReportArgs, ResumeArgs, RunArgs,
};
