//! `sgim check`: the world, the table placement, the composition of two teachers'
//! demonstrations or the teachers' mimicry shares, printed or as JSON.

use anyhow::Result;
use sgim::session::Scenario;
use std::path::Path;

/// What `sgim check` looks at (the flags are exclusive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CheckMode {
    World,
    Compose,
    PlaceTable,
    Mimicry,
}

impl CheckMode {
    /// The mode of the flags (clap lets at most one through).
    pub(crate) fn of(compose: bool, place_table: bool, mimicry: bool) -> Self {
        match (compose, place_table, mimicry) {
            (true, _, _) => Self::Compose,
            (_, true, _) => Self::PlaceTable,
            (_, _, true) => Self::Mimicry,
            _ => Self::World,
        }
    }
}

/// `sgim check [SCENARIO]`: the world's check, or with `--place-table` the search for a
/// table placement, `--compose` the teachers' composition, `--mimicry` their shares.
pub(crate) fn check(scenario: Option<&Path>, mode: CheckMode, json: bool) -> Result<()> {
    let scenario = super::load(scenario)?;
    if mode == CheckMode::Compose {
        return self::compose(&scenario, json);
    }
    if mode == CheckMode::Mimicry {
        return self::mimicry(&scenario, json);
    }
    if mode == CheckMode::PlaceTable {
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

/// `sgim check --mimicry`: the teachers' shares; an error (exit 1) when one is below the
/// floor at the scenario's noise, after printing them all.
fn mimicry(scenario: &Scenario, json: bool) -> Result<()> {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let found = sgim::headless::check_mimicry(scenario, threads)?;
    if json {
        say!("{}", serde_json::to_string(&found)?);
    } else {
        say!("{found}");
    }
    if !found.enough() {
        let below: Vec<&str> = found
            .teachers
            .iter()
            .filter(|(_, t)| !t.enough)
            .map(|(name, _)| name.as_str())
            .collect();
        anyhow::bail!(
            "{}: at mimicry noise {}, {} reach their spaces in less than {:.0}% of repetitions (SPEC 2.4)",
            scenario.source,
            found.noise,
            below.join(", "),
            found.floor * 100.0
        );
    }
    Ok(())
}
