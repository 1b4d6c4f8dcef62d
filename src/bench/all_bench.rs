//! `sgim bench` without a target: every benchmark in turn, each at its own target's
//! default size unless told otherwise: the world (random primitives), the learner (a
//! session stepped without files), a save of the learner's session as it ended (written
//! in a temporary folder, removed after), and, in a build with the `tui` feature, the
//! console. One table of all their figures, or one JSON object of their reports.

use std::fmt;

use serde::Serialize;

use crate::bench::all_bench_error::AllBenchError;
use crate::bench::bench_figure::BenchFigure;
#[cfg(feature = "tui")]
use crate::bench::console_bench::{ConsoleBenchReport, bench_console};
use crate::bench::learner_bench::{LearnerBenchReport, bench_learner_session};
use crate::bench::save_bench::{SaveBenchReport, bench_save};
use crate::bench::world_bench::{WorldBenchReport, bench_world};
use crate::session::Scenario;

/// Random primitives of the world benchmark, by default.
pub const DEFAULT_PRIMITIVES: usize = 20_000;
/// Seed of the world benchmark's primitives, by default.
pub const DEFAULT_WORLD_SEED: u64 = 1;
/// Episodes per timed segment of the learner benchmark, by default.
pub const DEFAULT_SEGMENT: usize = 25_000;
/// Episodes of each run of the console benchmark, by default.
pub const DEFAULT_CONSOLE_EPISODES: usize = 5_000;

/// How large each benchmark is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BenchSizes {
    /// Episodes of the learner and the console benchmarks; when omitted, the learner runs
    /// the scenario's budget and the console [`DEFAULT_CONSOLE_EPISODES`].
    pub episodes: Option<usize>,
    /// Random primitives of the world benchmark.
    pub primitives: usize,
    pub world_seed: u64,
    /// Episodes per timed segment of the learner benchmark.
    pub segment: usize,
}

impl Default for BenchSizes {
    fn default() -> Self {
        Self {
            episodes: None,
            primitives: DEFAULT_PRIMITIVES,
            world_seed: DEFAULT_WORLD_SEED,
            segment: DEFAULT_SEGMENT,
        }
    }
}

/// The reports of every benchmark (the `--json` keys), each as its own target prints it.
#[derive(Clone, Debug, Serialize)]
pub struct AllBenchReport {
    /// `sgim bench world`.
    pub world: WorldBenchReport,
    /// `sgim bench learner`.
    pub learner: LearnerBenchReport,
    /// `sgim bench save`, on a save of the learner benchmark's session.
    pub save: SaveBenchReport,
    /// `sgim bench console`.
    #[cfg(feature = "tui")]
    pub console: ConsoleBenchReport,
}

/// Runs every benchmark on `scenario`, calling `starting` with each one's name before it.
pub fn bench_all(
    scenario: Scenario,
    sizes: &BenchSizes,
    mut starting: impl FnMut(&'static str),
) -> Result<AllBenchReport, AllBenchError> {
    starting("world");
    let world = bench_world(
        &scenario.build_yumi_world()?,
        sizes.primitives,
        sizes.world_seed,
    );
    starting("learner");
    let episodes = sizes.episodes.unwrap_or(scenario.episodes);
    let (learner, session) = bench_learner_session(scenario.clone(), episodes, sizes.segment)?;
    starting("save");
    let scratch = tempfile::tempdir().map_err(AllBenchError::Scratch)?;
    let path = scratch.path().join("learner.save");
    crate::session::save(&session, &path, None)?;
    drop(session);
    let save = bench_save(&path)?;
    #[cfg(feature = "tui")]
    let console = {
        starting("console");
        let episodes = sizes.episodes.unwrap_or(DEFAULT_CONSOLE_EPISODES);
        bench_console(scenario, episodes)?
    };
    Ok(AllBenchReport {
        world,
        learner,
        save,
        #[cfg(feature = "tui")]
        console,
    })
}

impl AllBenchReport {
    /// Every figure, benchmark by benchmark, named as its `--json` key (the learner's
    /// segments as `us_per_episode[FROM..TO]`).
    pub fn figures(&self) -> Vec<BenchFigure> {
        let mut figures = Vec::new();
        let w = &self.world;
        let mut add = |benchmark: &'static str, name: &str, value: f64, unit: &'static str| {
            figures.push(BenchFigure::new(benchmark, name, value, unit));
        };
        add("world", "primitives", w.primitives as f64, "count");
        add("world", "steps", w.steps as f64, "count");
        add(
            "world",
            "primitives_per_second",
            w.primitives_per_second,
            "1/s",
        );
        add("world", "step_ns", w.step_ns, "ns");
        add("world", "fk_ns", w.fk_ns, "ns");
        add("world", "step_to_fk_ratio", w.step_to_fk_ratio, "x");
        add("world", "touch_share", w.touch_share, "share");
        add("world", "pick_share", w.pick_share, "share");
        add("world", "collision_share", w.collision_share, "share");
        let l = &self.learner;
        add("learner", "episodes", l.episodes as f64, "count");
        add("learner", "evaluations", l.evaluations as f64, "count");
        add("learner", "seconds", l.seconds, "s");
        add("learner", "evaluation_seconds", l.evaluation_seconds, "s");
        add(
            "learner",
            "episodes_per_second",
            l.episodes_per_second,
            "1/s",
        );
        add("learner", "us_per_episode", l.us_per_episode, "us");
        for segment in &l.segments {
            let name = format!("us_per_episode[{}..{}]", segment.from, segment.to);
            add("learner", &name, segment.us_per_episode, "us");
        }
        let s = &self.save;
        add("save", "episodes", s.episodes as f64, "count");
        add("save", "input_format", f64::from(s.input_format), "version");
        add("save", "input_load_seconds", s.input_load_seconds, "s");
        add("save", "bytes", s.bytes as f64, "B");
        add("save", "load_seconds", s.load_seconds, "s");
        add("save", "save_seconds", s.save_seconds, "s");
        add("save", "ron_bytes", s.ron_bytes as f64, "B");
        add("save", "ron_load_seconds", s.ron_load_seconds, "s");
        add("save", "ron_save_seconds", s.ron_save_seconds, "s");
        #[cfg(feature = "tui")]
        {
            let c = &self.console;
            add("console", "episodes", c.episodes as f64, "count");
            let pace = c.headless_episodes_per_second;
            add("console", "headless_episodes_per_second", pace, "1/s");
            let pace = c.console_episodes_per_second;
            add("console", "console_episodes_per_second", pace, "1/s");
            add("console", "ratio", c.ratio, "x");
            add("console", "frames", c.frames as f64, "count");
            add("console", "frame_ms_p50", c.frame_ms_p50, "ms");
            add("console", "frame_ms_p99", c.frame_ms_p99, "ms");
            add("console", "keys", c.keys as f64, "count");
            add(
                "console",
                "key_to_frame_ms_p99",
                c.key_to_frame_ms_p99,
                "ms",
            );
        }
        figures
    }
}

impl fmt::Display for AllBenchReport {
    /// A header, then one line per figure: benchmark, figure, value, unit, in columns.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let figures = self.figures();
        let rows: Vec<[String; 4]> = figures
            .iter()
            .map(|figure| {
                [
                    figure.benchmark.to_string(),
                    figure.name.clone(),
                    figure.value_text(),
                    figure.unit.to_string(),
                ]
            })
            .collect();
        let header = ["benchmark", "figure", "value", "unit"].map(String::from);
        let width = |column: usize| {
            std::iter::once(&header)
                .chain(&rows)
                .map(|row| row[column].len())
                .max()
                .unwrap_or(0)
        };
        let (first, second, third) = (width(0), width(1), width(2));
        for [benchmark, name, value, unit] in std::iter::once(&header).chain(&rows) {
            writeln!(
                f,
                "{benchmark:<first$}  {name:<second$}  {value:>third$}  {unit}"
            )?;
        }
        Ok(())
    }
}
