//! The worker's snapshot: a copy of the session's state for the UI to draw (a child of
//! `worker.rs`).

use std::path::Path;
use std::time::Duration;

use super::{RECENT_GOALS, Worker};
use crate::console::snapshot::{ErrorPoint, MapGeometry, RunState, Snapshot};
use crate::math::Real;
use crate::session::episode_view::EpisodeView;
use crate::session::interest_view::InterestView;
use crate::world::World;

impl Worker {
    /// The share of each strategy (by column) among the recent episodes.
    fn recent_shares(&self, strategies: usize) -> Vec<Real> {
        let mut shares = vec![0.0; strategies];
        for column in &self.recent {
            if let Some(share) = shares.get_mut(*column) {
                *share += 1.0;
            }
        }
        let total = self.recent.len().max(1) as Real;
        shares.iter_mut().for_each(|s| *s /= total);
        shares
    }

    /// The recent pace; none after a second without an episode (paused, waiting).
    fn episodes_per_second(&self) -> Real {
        match (self.rate.front(), self.rate.back()) {
            (_, Some((t1, _))) if t1.elapsed() > Duration::from_secs(1) => 0.0,
            (Some((t0, n0)), Some((t1, n1))) if t1 > t0 => {
                (n1 - n0) as Real / t1.duration_since(*t0).as_secs_f64()
            }
            _ => 0.0,
        }
    }

    /// The view of the last episode, made only when the last episode is another than the
    /// one last made (a copy of the kept one otherwise).
    fn last_episode_view(&self) -> Option<EpisodeView> {
        let number = self.last_episode?;
        let mut kept = self.episode_view.borrow_mut();
        if kept.as_ref().is_none_or(|view| view.number != number) {
            *kept = self.driver.as_ref()?.episode_view(number);
            self.episode_views_made
                .set(self.episode_views_made.get() + 1);
        }
        kept.clone()
    }

    /// A copy of the state for drawing.
    pub fn snapshot(&self) -> Snapshot {
        let episode = self.last_episode_view();
        let Some(driver) = &self.driver else {
            return Snapshot {
                state: RunState::Finished,
                ..Snapshot::default()
            };
        };
        let session = driver.session();
        let scenario = session.scenario();
        let learner = session.learner();
        let spaces = session.world().spaces().to_vec();
        let strategies: Vec<String> = learner
            .strategies()
            .iter()
            .map(|s| learner.strategy_name(*s))
            .collect();
        let shares = self.recent_shares(strategies.len());
        let episodes_per_second = self.episodes_per_second();
        let state = match self.state {
            RunState::Running if self.paused => RunState::Paused,
            RunState::Running if session.evaluation_due() => RunState::Evaluating,
            other => other,
        };
        Snapshot {
            scenario: scenario.name.clone(),
            algorithm: scenario.algorithm.name().to_string(),
            seed: scenario.seed,
            state,
            paused: self.paused,
            speed: Some(self.speed),
            episodes: learner.memory().len(),
            budget: session.budget(),
            episodes_per_second,
            save_path: driver.save_path().map(Path::to_path_buf),
            saved_ago_s: self.saved_at.map(|t| t.elapsed().as_secs_f64()),
            unsaved: learner.memory().len().saturating_sub(self.saved_episodes),
            out: driver.out().to_path_buf(),
            rule: driver.rule().clone(),
            timeout_s: scenario.operator_timeout_s,
            request: driver.pending_request(),
            inbox: driver.inbox().to_vec(),
            episode,
            map: session.world().yumi().map(|yumi| MapGeometry {
                table: yumi.table().clone(),
                base: yumi.table().to_table(0.0, 0.0),
            }),
            interest: InterestView::of(
                learner,
                &spaces,
                self.view.space,
                self.view.filter,
                self.view.dims,
            ),
            recent_goals: self
                .recent_goals
                .iter()
                .filter(|(space, _)| *space == self.view.space)
                .rev()
                .take(RECENT_GOALS)
                .map(|(_, point)| point.clone())
                .collect(),
            spaces,
            view: self.view,
            strategies,
            strategy_ids: learner.strategies().to_vec(),
            counts: self.counts.clone(),
            recent_shares: shares,
            errors: session
                .evaluations()
                .iter()
                .map(|e| ErrorPoint {
                    episode: e.episode,
                    global: e.global,
                    per_space: e.per_space.clone(),
                })
                .collect(),
            panic: None,
        }
    }
}
