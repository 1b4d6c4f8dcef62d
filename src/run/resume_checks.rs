//! The checks of a resume before its first episode: the operator's script against the
//! saved learner and the branch, and the paths written against the run's inputs. A child
//! of `resume_run.rs`, whose [`ResumeRun`] it reads.

use std::path::Path;

use super::ResumeRun;
use crate::learner::Strategy;
use crate::run::branch::Branch;
use crate::run::path_collision::check_save_targets;
use crate::run::prepare_error::PrepareError;
use crate::session::Session;

/// The operator's script checked against the saved learner (a script that answers needs
/// the operator strategies) and the branch; how many of its actions fall before the save.
pub(super) fn check_script(
    run: &ResumeRun<'_>,
    session: &Session,
    branch: Option<&Branch>,
    done: usize,
) -> Result<usize, PrepareError> {
    let Some((script, path)) = &run.operator else {
        return Ok(0);
    };
    let asks = session
        .learner()
        .strategies()
        .contains(&Strategy::OperatorProcedure);
    if let (false, Some(field)) = (asks, script.request_use()) {
        return Err(PrepareError::NoOperatorStrategies {
            script: path.display().to_string(),
            field,
            save: run.save.display().to_string(),
        });
    }
    if let Some(branch) = branch {
        branch.check_script(script, path)?;
    }
    Ok(script.actions_before(done))
}

/// The save and the run folder written into must not be one of the run's inputs.
pub(super) fn check_paths(
    run: &ResumeRun<'_>,
    session: &Session,
    branching: bool,
    save_path: &Path,
    out: &Path,
) -> Result<(), PrepareError> {
    let mut inputs: Vec<(&'static str, &Path)> = Vec::new();
    if let Some(path) = &session.scenario().evaluation.benchmark {
        inputs.push(("the benchmark", path));
    }
    if let Some((_, path)) = &run.operator {
        inputs.push(("the operator script", path));
    }
    if branching {
        inputs.push(("the save branched from", run.save));
    }
    check_save_targets(
        save_path,
        run.operator.as_ref().map(|(script, _)| script),
        &inputs,
        out,
    )?;
    Ok(())
}
