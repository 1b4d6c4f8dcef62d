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
