//! `sgim bench learner`: steps a scenario's session without writing files, timing episodes
//! apart from evaluations, in segments so the growth of the cost per episode shows.

use std::time::Instant;

use serde::Serialize;

use crate::learner::OperatorAnswer;
use crate::math::Real;
use crate::session::{Scenario, Session, SessionError, SessionStep};

/// The cost of the episodes of one segment of the run.
#[derive(Clone, Debug, Serialize)]
pub struct Segment {
    /// First episode of the segment.
    pub from: usize,
    /// One past its last episode.
    pub to: usize,
    /// Microseconds per episode, evaluations excluded.
    pub us_per_episode: Real,
}

/// The figures of one learner benchmark (the `--json` keys).
#[derive(Clone, Debug, Serialize)]
pub struct LearnerBenchReport {
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    /// Episodes run.
    pub episodes: usize,
    /// Evaluations made.
    pub evaluations: usize,
    /// Wall-clock seconds of the whole run, evaluations included.
    pub seconds: Real,
    /// Seconds spent evaluating.
    pub evaluation_seconds: Real,
    /// Episodes per second over the whole run, evaluations included.
    pub episodes_per_second: Real,
    /// Microseconds per episode, evaluations excluded.
    pub us_per_episode: Real,
    /// The same per segment.
    pub segments: Vec<Segment>,
}

/// Most runs `sgim bench learner --repeat` makes (each is a whole run of the scenario).
pub const MAX_REPEATS: usize = 100;

/// Several runs of one learner benchmark: the figures of the median run, and every run's
/// microseconds per episode. A short run (the planar arm's 5,000 episodes take about 10
/// ms) moves with the shared machine's load; the median and the least of several say more
/// than one run.
#[derive(Clone, Debug, Serialize)]
pub struct RepeatedLearnerBench {
    /// The run whose microseconds per episode are the median (the lower of the two middle
    /// runs for an even count), so every figure comes from one real run.
    #[serde(flatten)]
    pub median: LearnerBenchReport,
    /// Every run's microseconds per episode, evaluations excluded, in the order run.
    pub runs_us_per_episode: Vec<Real>,
    /// The least of them.
    pub min_us_per_episode: Real,
}

/// [`bench_learner`] run `repeats` times (at least once, at most [`MAX_REPEATS`]), each
/// from a fresh session of the same scenario, so each learns the same episodes.
pub fn bench_learner_repeated(
    scenario: &Scenario,
    episodes: usize,
    segment: usize,
    repeats: usize,
) -> Result<RepeatedLearnerBench, SessionError> {
    let repeats = repeats.clamp(1, MAX_REPEATS);
    let mut reports = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        reports.push(bench_learner(scenario.clone(), episodes, segment)?);
    }
    let runs: Vec<Real> = reports.iter().map(|r| r.us_per_episode).collect();
    let mut order: Vec<usize> = (0..runs.len()).collect();
    // Stable: equal runs keep the order they ran in.
    order.sort_by(|&a, &b| runs[a].total_cmp(&runs[b]));
    let median = order[(order.len() - 1) / 2];
    let min_us_per_episode = runs[order[0]];
    Ok(RepeatedLearnerBench {
        median: reports.swap_remove(median),
        runs_us_per_episode: runs,
        min_us_per_episode,
    })
}

/// Runs `scenario` for `episodes` episodes (its own evaluation schedule), timing segments of
/// `segment` episodes. Operator requests are declined.
pub fn bench_learner(
    scenario: Scenario,
    episodes: usize,
    segment: usize,
) -> Result<LearnerBenchReport, SessionError> {
    bench_learner_session(scenario, episodes, segment).map(|(report, _)| report)
}

/// [`bench_learner`], and the session as it ended (`sgim bench` saves it to time a save of
/// that size).
pub fn bench_learner_session(
    mut scenario: Scenario,
    episodes: usize,
    segment: usize,
) -> Result<(LearnerBenchReport, Session), SessionError> {
    scenario.episodes = episodes;
    let mut session = Session::new(scenario)?;
    let segment = segment.max(1);
    let mut segments = Vec::new();
    let (mut evaluations, mut evaluation_seconds) = (0, 0.0);
    let mut segment_seconds = 0.0;
    let mut segment_start = 0;
    let started = Instant::now();
    loop {
        let step_started = Instant::now();
        let event = session.step();
        let seconds = step_started.elapsed().as_secs_f64();
        match event {
            SessionStep::Evaluation(_) => {
                evaluations += 1;
                evaluation_seconds += seconds;
            }
            SessionStep::Episode(number) => {
                segment_seconds += seconds;
                if number + 1 - segment_start == segment {
                    segments.push(Segment {
                        from: segment_start,
                        to: number + 1,
                        us_per_episode: segment_seconds * 1e6 / segment as Real,
                    });
                    segment_start = number + 1;
                    segment_seconds = 0.0;
                }
            }
            SessionStep::AwaitingOperator(_) => {
                // Declining the open request cannot be refused; if it were, the bench
                // would spin, so it ends.
                if session.answer(OperatorAnswer::Decline).is_err() {
                    break;
                }
            }
            SessionStep::Finished => break,
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    let run = session.learner().memory().len();
    let report = LearnerBenchReport {
        scenario: session.scenario().name.clone(),
        algorithm: session.scenario().algorithm.name().to_string(),
        episodes: run,
        evaluations,
        seconds,
        evaluation_seconds,
        episodes_per_second: run as Real / seconds,
        us_per_episode: (seconds - evaluation_seconds) * 1e6 / run.max(1) as Real,
        segments,
    };
    Ok((report, session))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn planar() -> Scenario {
        Scenario::from_file(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/planar_arm.ron"
        )))
        .unwrap()
    }

    #[test]
    fn a_repeated_benchmark_reports_the_median_run_and_every_run() {
        let repeated = bench_learner_repeated(&planar(), 300, 100, 4).unwrap();
        let runs = &repeated.runs_us_per_episode;
        assert_eq!(runs.len(), 4);
        let mut sorted = runs.clone();
        sorted.sort_by(Real::total_cmp);
        // Four runs: the lower of the two middle ones, a run's own figures.
        assert_eq!(repeated.median.us_per_episode, sorted[1]);
        assert_eq!(repeated.min_us_per_episode, sorted[0]);
        assert_eq!(repeated.median.episodes, 300);
        assert_eq!(repeated.median.segments.len(), 3);
    }

    #[test]
    fn a_repeat_of_none_runs_once_and_of_too_many_runs_the_most() {
        let once = bench_learner_repeated(&planar(), 20, 10, 0).unwrap();
        assert_eq!(once.runs_us_per_episode.len(), 1);
        assert_eq!(once.min_us_per_episode, once.median.us_per_episode);
        let most = bench_learner_repeated(&planar(), 5, 5, MAX_REPEATS + 1).unwrap();
        assert_eq!(most.runs_us_per_episode.len(), MAX_REPEATS);
    }
}
