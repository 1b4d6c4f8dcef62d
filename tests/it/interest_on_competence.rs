//! The interest model measured on competence (SPEC 2.5) over a real run: every progress
//! value and every interest the region trees hold lies in [-1, 1].

use std::path::Path;

use sgim::session::{Scenario, Session, SessionStep};

#[test]
fn every_recorded_progress_and_interest_of_a_quick_run_lies_within_minus_one_and_one() {
    let mut scenario = Scenario::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/quick.ron"
    )))
    .unwrap();
    scenario.episodes = 400;
    scenario.evaluation.every = 1_000;
    let mut session = Session::new(scenario).unwrap();
    while session.step() != SessionStep::Finished {}
    let learner = session.learner();
    let interest = &learner.state.interest;
    let mut recorded = 0;
    let mut above_zero = 0;
    for &(space, strategy) in interest.pairs() {
        let tree = interest.tree(space, strategy).unwrap();
        for (_, region) in tree.leaves() {
            for point in &region.points {
                recorded += 1;
                let place = format!("{space} {}", learner.strategy_name(strategy));
                assert!((-1.0..=1.0).contains(&point.progress), "{place}: {point:?}");
                assert!((-1.0..=1.0).contains(&point.interest), "{place}: {point:?}");
                let expected = point.progress / strategy.cost();
                assert!((point.interest - expected).abs() < 1e-15, "{place}");
                above_zero += usize::from(point.progress > 0.0);
            }
        }
    }
    // A goal and each reached outcome are recorded at every episode.
    assert!(recorded >= 400, "{recorded} points");
    assert!(above_zero > 0, "some progress was made");
}
