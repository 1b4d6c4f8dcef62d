//! `sgim check`: the world, the table placement or the composition of two teachers'
//! demonstrations, printed or as JSON.

use anyhow::Result;
use sgim::session::Scenario;
use std::path::Path;

/// `sgim check [SCENARIO]`: the world's check, or with `--place-table` the search for a
/// table placement, or with `--compose` the teachers' composition.
pub(crate) fn check(
    scenario: Option<&Path>,
    compose: bool,
    place_table: bool,
    json: bool,
) -> Result<()> {
    let scenario = super::load(scenario)?;
    if compose {
        return self::compose(&scenario, json);
    }
    if place_table {
        let report = sgim::headless::place_table(&scenario)?;
        if json {
            say!("{}", serde_json::to_string(&report)?);
        } else {
            say_raw!("{report}");
        }
        return Ok(());
    }
    let report = sgim::headless::check(&scenario)?;
    say_raw!("{report}");
    for warning in &report.warnings {
        sgim::warning::warn(format_args!("sgim: {warning}"));
    }
    Ok(())
}

/// `sgim check --compose`: the share of PolicyTeacher1 x PolicyTeacher2 demonstration
/// pairs (both orders) that move both objects, on the scenario's world with the embedded
/// demonstrations.
fn compose(scenario: &Scenario, json: bool) -> Result<()> {
    let world = scenario.build_yumi_world()?;
    let sets = sgim::teacher::embedded_demo_sets()?;
    let set = |name: &str| {
        sets.iter()
            .find(|s| s.teacher == name)
            .ok_or_else(|| anyhow::anyhow!("the embedded demonstrations lack {name}"))
    };
    let found = sgim::teacher::composition::composition(
        &world,
        set("PolicyTeacher1")?,
        set("PolicyTeacher2")?,
    );
    if json {
        say!("{}", serde_json::to_string(&found)?);
    } else {
        say!("{found}");
    }
    Ok(())
}
