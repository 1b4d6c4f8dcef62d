//! Tests of `experiment_plan.rs`.

use super::*;

fn request() -> PlanRequest {
    PlanRequest {
        scenarios: Vec::new(),
        algorithms: None,
        seeds: 3,
        episodes: Some(100),
        modes: None,
        teachers: true,
        out: PathBuf::from("/tmp/experiment"),
        from: None,
        operators: Vec::new(),
    }
}

#[test]
fn operator_scripts_make_arms_of_fresh_runs_beside_the_arm_alone() {
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("answers30.ron");
    std::fs::write(&script, "(answer: Top(every: 500, max: 30))").unwrap();
    let scenario = dir.path().join("taught.ron");
    std::fs::write(
        &scenario,
        "(name: \"taught\", learner: (operator: true, teachers: Some([])))",
    )
    .unwrap();
    let plan = ExperimentPlan::new(&PlanRequest {
        scenarios: vec![scenario],
        seeds: 2,
        teachers: false,
        operators: vec![script.clone()],
        ..request()
    })
    .unwrap();
    let ids: Vec<&str> = plan.runs.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "taught-sgim-pb-alone-0-nn",
            "taught-sgim-pb-alone-1-nn",
            "taught-sgim-pb-answers30-0-nn",
            "taught-sgim-pb-answers30-1-nn",
        ]
    );
    let line = plan.runs[2].command_line();
    assert!(
        line.contains(&format!("--operator {}", script.display())),
        "{line}"
    );
    assert!(!plan.runs[0].command_line().contains("--operator"));
    // A broken script stops the plan.
    std::fs::write(&script, "(answer: Top(every: 0, max: 3))").unwrap();
    let request = PlanRequest {
        operators: vec![script],
        ..request()
    };
    assert!(ExperimentPlan::new(&request).is_err());
}

#[test]
fn the_default_experiment_is_the_papers_four_on_three_seeds_and_the_teachers() {
    let plan = ExperimentPlan::new(&request()).unwrap();
    let ids: Vec<&str> = plan.runs.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(ids.len(), 13);
    assert_eq!(ids[0], "yumi_sgim_pb-random-policy-0-nn");
    assert_eq!(ids[11], "yumi_sgim_pb-sgim-pb-2-nn");
    assert_eq!(ids[12], "yumi_sgim_pb-teachers-0-nn");
    assert!(plan.runs.iter().all(|r| r.episodes == 100));
    assert_eq!(
        plan.runs[0].command_line(),
        "sgim run --algorithm random-policy --seed 0 --episodes 100 --eval-mode nn \
         --out /tmp/experiment/yumi_sgim_pb-random-policy-0-nn \
         --save /tmp/experiment/yumi_sgim_pb-random-policy-0-nn.save --save-every 0"
    );
}

#[test]
fn both_modes_double_the_runs_but_not_the_reference_seeds() {
    let plan = ExperimentPlan::new(&PlanRequest {
        modes: Some(vec![EvaluationMode::Nn, EvaluationMode::Exec]),
        algorithms: Some(vec![Algorithm::SgimPb, Algorithm::Teachers]),
        ..request()
    })
    .unwrap();
    let ids: Vec<&str> = plan.runs.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "yumi_sgim_pb-sgim-pb-0-nn",
            "yumi_sgim_pb-sgim-pb-0-exec",
            "yumi_sgim_pb-sgim-pb-1-nn",
            "yumi_sgim_pb-sgim-pb-1-exec",
            "yumi_sgim_pb-sgim-pb-2-nn",
            "yumi_sgim_pb-sgim-pb-2-exec",
            "yumi_sgim_pb-teachers-0-nn",
            "yumi_sgim_pb-teachers-0-exec",
        ]
    );
}

#[test]
fn the_slices_of_a_plan_hold_every_run_once() {
    let plan = ExperimentPlan::new(&request()).unwrap();
    let mut seen: Vec<String> = (1..=4)
        .flat_map(|index| plan.slice(Some(Shard { index, count: 4 })))
        .map(|r| r.id)
        .collect();
    seen.sort();
    let mut all: Vec<String> = plan.runs.iter().map(|r| r.id.clone()).collect();
    all.sort();
    assert_eq!(seen, all);
}

#[test]
fn bad_requests_say_which_option() {
    let error = ExperimentPlan::new(&PlanRequest {
        seeds: 0,
        ..request()
    })
    .unwrap_err();
    assert_eq!(error.to_string(), "--seeds: 0 seeds: give 1 or more");
    let error = ExperimentPlan::new(&PlanRequest {
        scenarios: vec![PathBuf::from("/nonexistent/scenario.ron")],
        ..request()
    })
    .unwrap_err();
    assert!(
        error.to_string().contains("/nonexistent/scenario.ron"),
        "{error}"
    );
    let error = ExperimentPlan::new(&PlanRequest {
        scenarios: vec![PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/yumi_sgim_pb.ron"
        ))],
        algorithms: Some(vec![Algorithm::SgimPb]),
        ..request()
    });
    assert!(error.is_ok());
    let twice = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/yumi_sgim_pb.ron"
    ));
    let error = ExperimentPlan::new(&PlanRequest {
        scenarios: vec![twice.clone(), twice],
        ..request()
    })
    .unwrap_err();
    assert!(
        error.to_string().contains("two runs would write into"),
        "{error}"
    );
}

#[test]
fn seeds_and_runs_beyond_their_bounds_are_refused_before_planning() {
    // 2^64 - 1 seeds ran out of memory while planning (issue 21).
    let error = ExperimentPlan::new(&PlanRequest {
        seeds: u64::MAX,
        ..request()
    })
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        format!(
            "--seeds: {} seeds: an experiment may have at most {MAX_SEEDS}",
            u64::MAX
        )
    );
    // Within the seeds' bound, the product may still pass the runs' bound.
    let error = ExperimentPlan::new(&PlanRequest {
        seeds: MAX_SEEDS,
        algorithms: Some(vec![Algorithm::SgimPb; 6]),
        modes: Some(vec![EvaluationMode::Nn, EvaluationMode::Exec]),
        ..request()
    })
    .unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("--seeds: the plan would have 120002 runs"),
        "{error}"
    );
    // The bound's own count matches the plan's where it is met.
    let request = PlanRequest {
        seeds: 7,
        modes: Some(vec![EvaluationMode::Nn, EvaluationMode::Exec]),
        ..request()
    };
    let planned = ExperimentPlan::new(&request).unwrap().runs.len() as u64;
    let sources = vec![(None, Scenario::embedded_default())];
    assert_eq!(run_count(&request, &sources, 1), planned);
    assert_eq!(planned, 4 * 7 * 2 + 2);
}
