//! The driver's outputs (`Driver` in `driver.rs`): each episode's line and report, the
//! evaluations when due, and the saves, autosaves written behind on the writer's thread.

use std::time::Instant;

use super::Driver;
use crate::run::output_error::OutputError;
use crate::session::session_event::{EpisodeReport, SaveReport, SessionEvent};
use crate::world::World;

impl Driver {
    pub(super) fn evaluate_if_due(
        &mut self,
        events: &mut Vec<SessionEvent>,
    ) -> Result<bool, OutputError> {
        if !self.session.evaluation_due() {
            return Ok(false);
        }
        let evaluation = self.session.evaluate();
        self.session.push_evaluation(evaluation.clone());
        self.outputs.evaluation(&evaluation)?;
        self.outputs.flush()?;
        events.push(SessionEvent::Evaluated(evaluation));
        Ok(true)
    }

    pub(super) fn episode_done(
        &mut self,
        number: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        let learner = self.session.learner();
        let Some(episode) = learner.memory().episodes().get(number) else {
            return Ok(());
        };
        self.outputs.episode(learner, number, episode)?;
        let spaces = self.session.world().spaces();
        let goal = episode.goal.as_ref();
        let goal_distance = goal.and_then(|g| {
            let reached = episode.outcome.point(g.goal.space)?;
            Some(spaces.get(g.goal.space)?.distance(&g.goal.point, reached))
        });
        let region = goal.and_then(|g| {
            let tree = learner
                .state
                .interest
                .tree(g.goal.space, episode.strategy)?;
            Some(tree.leaf_at(&spaces.get(g.goal.space)?.normalise(&g.goal.point)))
        });
        events.push(SessionEvent::Episode(EpisodeReport {
            number,
            strategy: episode.strategy,
            strategy_name: learner.strategy_name(episode.strategy),
            goal: goal.map(|g| g.goal.clone()),
            choice: goal.map(|g| g.choice),
            region,
            outcomes: episode.outcome.points.clone(),
            goal_distance,
            policy_size: episode.policy.len(),
            duration_s: episode.outcome.duration_s,
            operator_made: episode.operator_made,
            cancelled: episode.outcome.cancelled.is_some(),
        }));
        let every = self.save_every;
        if every > 0 && (number + 1).is_multiple_of(every) && self.save.is_some() {
            self.write_save(true)?;
            self.push_saved(true, events);
        }
        Ok(())
    }

    pub(super) fn push_saved(&self, behind: bool, events: &mut Vec<SessionEvent>) {
        if let Some(save) = &self.save {
            events.push(SessionEvent::Saved(SaveReport {
                path: save.path().to_path_buf(),
                episodes: self.episodes(),
                seconds: self.save_seconds,
                behind,
            }));
        }
    }

    /// Writes a save recording where the outputs stand, `behind` (an autosave: encoded
    /// here, written on the writer's thread) or at once.
    pub(super) fn write_save(&mut self, behind: bool) -> Result<(), OutputError> {
        let Some(writer) = self.save.as_mut() else {
            return Ok(());
        };
        let saving = Instant::now();
        let marks = self.outputs.marks()?;
        let save = writer.encode(&self.session, Some(&self.out), &marks)?;
        // The save holds the interest points logged so far (appended or in its base).
        self.session.forget_logged_points(save.points_through());
        if behind {
            writer.write_behind(save)?;
        } else {
            writer.write_encoded(save)?;
        }
        self.save_seconds += saving.elapsed().as_secs_f64();
        Ok(())
    }
}
