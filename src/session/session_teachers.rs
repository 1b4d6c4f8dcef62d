//! The teachers of a session: the policy teachers' demonstration sets (a scenario's
//! folder, or the embedded sets) and the procedural teachers, as the scenario's algorithm
//! asks for them.

use std::path::PathBuf;

use crate::session::scenario::{Scenario, WorldSettings};
use crate::session::session_error::SessionError;
use crate::teacher::{DemoFolder, DemoSet, PolicyTeacher, ProceduralTeacher, embedded_demo_sets};
use crate::world::{AnyWorld, World, YumiWorld};

/// The policy teachers the algorithm asks (from the scenario's demonstration folder, or the
/// embedded sets) and the procedural teachers, for the YuMi world; none for the planar
/// arm. The demonstration files read are added to `files`.
pub(crate) fn teachers(
    scenario: &Scenario,
    world: &AnyWorld,
    files: &mut Vec<PathBuf>,
) -> Result<(Vec<PolicyTeacher>, Vec<ProceduralTeacher>), SessionError> {
    let Some(yumi) = world.yumi() else {
        return Ok((Vec::new(), Vec::new()));
    };
    let names = scenario.algorithm.policy_teacher_names();
    let mut policy_teachers = Vec::new();
    if !names.is_empty() {
        let (sets, read) = demo_sets_read(scenario, yumi)?;
        files.extend(read);
        for name in names {
            let set = sets
                .iter()
                .find(|s| s.teacher == *name)
                .ok_or_else(|| SessionError::MissingDemoSet(name.to_string()))?;
            policy_teachers.push(PolicyTeacher::new(set.clone()));
        }
    }
    let procedural_teachers = if scenario.algorithm.uses_procedural_teachers() {
        ProceduralTeacher::all(yumi.table())
    } else {
        Vec::new()
    };
    Ok((policy_teachers, procedural_teachers))
}

/// The sets of `world.demos` when the scenario names a folder; else the embedded ones,
/// unless the scenario names its own arm (they would replay the YuMi's joints on it).
pub fn demo_sets(scenario: &Scenario, world: &YumiWorld) -> Result<Vec<DemoSet>, SessionError> {
    Ok(demo_sets_read(scenario, world)?.0)
}

/// [`demo_sets`], and the files they were read from (none for the embedded sets).
fn demo_sets_read(
    scenario: &Scenario,
    world: &YumiWorld,
) -> Result<(Vec<DemoSet>, Vec<PathBuf>), SessionError> {
    let embedded = || {
        embedded_demo_sets()
            .map(|sets| (sets, Vec::new()))
            .map_err(SessionError::Demonstrations)
    };
    let WorldSettings::Arm(settings) = &scenario.world else {
        return embedded();
    };
    match (&settings.demos, &settings.urdf) {
        (Some(folder), _) => {
            let folder = DemoFolder::new(folder);
            let sets = folder
                .load(world.primitive_dims(), world.spaces().len())
                .map_err(|problem| SessionError::DemoFolder {
                    file: scenario.source.clone(),
                    problem,
                })?;
            Ok((sets, folder.files()))
        }
        (None, Some(urdf)) => Err(SessionError::DemosNeeded {
            file: scenario.source.clone(),
            algorithm: scenario.algorithm.name().to_string(),
            urdf: urdf.display().to_string(),
        }),
        (None, None) => embedded(),
    }
}
