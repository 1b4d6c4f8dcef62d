//! `sgim bench console`: the same session run headless through the driver, then under the
//! console (the worker on its thread, the UI loop drawing 160 x 50 frames at 30 a second
//! on ratatui's TestBackend, a key every 100 ms); the ratio of their paces, the frame
//! times and the time from a key to the frame that shows it. For a learner with the
//! operator strategies, also the console's pace of the same learner without them (the
//! inbox must not slow the learner: SPEC 3) and what the inbox did over the run.

use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use serde::Serialize;

use crate::bench::console_bench_error::ConsoleBenchError;
use crate::console::app::{Input, LoopSettings, LoopTimes, ui_loop};
use crate::console::load_error::LoadError;
use crate::console::message::{Key, Message};
use crate::console::model::Model;
use crate::console::worker::{Worker, spawn};
use crate::math::Real;
use crate::run::driver::{Driver, DriverSettings, Progress};
use crate::run::run_outputs::OutputStart;
use crate::session::{Scenario, Session};

/// The figures (the `--json` keys).
#[derive(Clone, Debug, Serialize)]
pub struct ConsoleBenchReport {
    /// Scenario name.
    pub scenario: String,
    /// Episodes of each run.
    pub episodes: usize,
    /// Episodes per second, headless through the driver (evaluations included).
    pub headless_episodes_per_second: Real,
    /// Episodes per second under the console.
    pub console_episodes_per_second: Real,
    /// Console over headless.
    pub ratio: Real,
    /// Frames drawn.
    pub frames: usize,
    /// Median milliseconds to draw a frame.
    pub frame_ms_p50: Real,
    /// 99th percentile of the same.
    pub frame_ms_p99: Real,
    /// Keys sent.
    pub keys: usize,
    /// 99th percentile milliseconds from a key's arrival to the end of the frame showing it.
    pub key_to_frame_ms_p99: Real,
    /// With the operator strategies: the console's episodes per second of the same
    /// scenario without them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub console_without_operator_episodes_per_second: Option<Real>,
    /// The console's pace with the operator's requests over its pace without them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operator_pace_ratio: Option<Real>,
    /// Requests filed over the run (the headless run's count: the same session).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub requests_filed: Option<usize>,
    /// Requests that left the inbox unanswered.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub requests_expired: Option<usize>,
    /// The inbox's mean number of open requests over the episodes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inbox_mean: Option<Real>,
}

/// A key every 100 ms, alternating between two that only change the view (Tab, `l`).
struct EveryHundredMs {
    next: Instant,
    count: usize,
}

impl Input for EveryHundredMs {
    fn next(&mut self, timeout: Duration) -> std::io::Result<Option<Message>> {
        let now = Instant::now();
        if now < self.next {
            std::thread::sleep((self.next - now).min(timeout));
        }
        if Instant::now() < self.next {
            return Ok(None);
        }
        self.next += Duration::from_millis(100);
        self.count += 1;
        let key = if self.count.is_multiple_of(2) {
            Key::Tab
        } else {
            Key::Char('l')
        };
        Ok(Some(Message::Key(key)))
    }
}

fn driver(scenario: &Scenario, folder: &std::path::Path) -> Result<Driver, ConsoleBenchError> {
    let settings = DriverSettings {
        out: folder.to_path_buf(),
        start: OutputStart::Fresh,
        operator: None,
        live: true,
        save_every: 0,
        save_at_start: false,
        provenance: Default::default(),
    };
    Ok(Driver::new(
        Session::new(scenario.clone())?,
        settings,
        None,
    )?)
}

/// Runs `scenario` for `episodes` both ways, in scratch folders.
pub fn bench_console(
    mut scenario: Scenario,
    episodes: usize,
) -> Result<ConsoleBenchReport, ConsoleBenchError> {
    scenario.episodes = episodes;
    let scratch = tempfile::tempdir()?;

    let mut headless = driver(&scenario, &scratch.path().join("headless"))?;
    let started = Instant::now();
    let mut events = Vec::new();
    while headless.step(&mut events)? == Progress::Ran {
        events.clear();
    }
    let headless_seconds = started.elapsed().as_secs_f64();
    let (_, summary) = headless.finish()?;

    let (console_seconds, times) = console_run(&scenario, &scratch.path().join("console"))?;
    let without = if scenario.learner.operator {
        let mut plain = scenario.clone();
        plain.learner.operator = false;
        let (seconds, _) = console_run(&plain, &scratch.path().join("without"))?;
        Some(episodes as Real / seconds.max(1e-9))
    } else {
        None
    };

    let headless_pace = episodes as Real / headless_seconds.max(1e-9);
    let console_pace = episodes as Real / console_seconds.max(1e-9);
    Ok(ConsoleBenchReport {
        scenario: scenario.name.clone(),
        episodes,
        headless_episodes_per_second: headless_pace,
        console_episodes_per_second: console_pace,
        ratio: console_pace / headless_pace,
        frames: times.frames_ms.len(),
        frame_ms_p50: percentile(&times.frames_ms, 0.5),
        frame_ms_p99: percentile(&times.frames_ms, 0.99),
        keys: times.key_to_frame_ms.len(),
        key_to_frame_ms_p99: percentile(&times.key_to_frame_ms, 0.99),
        console_without_operator_episodes_per_second: without,
        operator_pace_ratio: without.map(|w| console_pace / w.max(1e-9)),
        requests_filed: summary.requests_filed,
        requests_expired: summary.requests_expired,
        inbox_mean: summary.inbox_mean,
    })
}

/// Runs `scenario` under the console to its budget: the seconds it took and the UI loop's
/// times.
fn console_run(
    scenario: &Scenario,
    folder: &std::path::Path,
) -> Result<(Real, LoopTimes), ConsoleBenchError> {
    let console = driver(scenario, folder)?;
    let frame = Duration::from_secs(1) / crate::console::app::FRAMES_PER_SECOND;
    let worker = Worker::new(
        console,
        Box::new(|_| Err(LoadError::Unavailable("no loading in the benchmark"))),
    );
    let started = Instant::now();
    let handle = spawn(worker, frame)?;
    let Ok(mut terminal) = Terminal::new(TestBackend::new(160, 50));
    let mut model = Model::new(false);
    let mut times = LoopTimes::default();
    let mut input = EveryHundredMs {
        next: Instant::now() + Duration::from_millis(100),
        count: 0,
    };
    let settings = LoopSettings {
        frame,
        exit_when_finished: true,
    };
    ui_loop(
        &mut terminal,
        &mut input,
        &handle,
        &mut model,
        &settings,
        &mut times,
    )?;
    let seconds = started.elapsed().as_secs_f64();
    drop(handle);
    Ok((seconds, times))
}

/// The `q` quantile (nearest rank) of `values`; 0 for none.
fn percentile(values: &[Real], q: Real) -> Real {
    if values.is_empty() {
        return 0.0;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(Real::total_cmp);
    let rank = ((q * sorted.len() as Real).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

#[cfg(test)]
mod tests {
    use super::percentile;

    #[test]
    fn percentiles_are_nearest_ranks() {
        let values: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&values, 0.5), 50.0);
        assert_eq!(percentile(&values, 0.99), 99.0);
        assert_eq!(percentile(&[], 0.99), 0.0);
        assert_eq!(percentile(&[3.0], 0.5), 3.0);
    }
}
