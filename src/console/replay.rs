//! An answer's episode replayed on the table map (SPEC 3, "seeing what an answer did"): the
//! tip's path drawn progressively and the disks moving with it, over about two seconds, a
//! pace a person can follow; any key ends it (and still does what it does).

use crate::math::Real;
use crate::session::episode_view::EpisodeView;

/// Seconds a replay lasts.
pub const REPLAY_S: Real = 2.0;

/// A replay under way.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// The episode replayed.
    pub view: EpisodeView,
    /// Seconds shown so far.
    pub elapsed: Real,
}

impl Replay {
    /// A replay of `view` from its start.
    pub fn of(view: EpisodeView) -> Self {
        Self { view, elapsed: 0.0 }
    }

    /// Moves the replay on by `seconds`; whether it is still under way.
    pub fn advance(&mut self, seconds: Real) -> bool {
        self.elapsed += seconds.max(0.0);
        self.elapsed < REPLAY_S
    }

    /// Points of the tip's path shown so far (all of them once the time is up).
    pub fn steps(&self) -> usize {
        let points = self.view.tip_path.len();
        let share = (self.elapsed / REPLAY_S).clamp(0.0, 1.0);
        // Rounded up, so the first frame already shows the start of the path.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let shown = (share * points as Real).ceil() as usize;
        shown.clamp(1, points.max(1))
    }

    /// Whether the whole path is shown.
    pub fn complete(&self) -> bool {
        self.steps() >= self.view.tip_path.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(points: usize) -> EpisodeView {
        EpisodeView {
            number: 7,
            tip_path: (0..points).map(|i| [i as Real * 0.01, 0.0]).collect(),
            arm: vec![],
            touches: vec![],
            disks: [[0.0, 0.0], [0.1, 0.0]],
            goal: None,
            primitives: 1,
            carries: vec![],
        }
    }

    #[test]
    fn the_path_grows_with_time_and_ends_after_two_seconds() {
        let mut replay = Replay::of(view(100));
        assert_eq!(replay.steps(), 1);
        assert!(replay.advance(0.5));
        assert_eq!(replay.steps(), 25);
        assert!(!replay.complete());
        assert!(replay.advance(0.5));
        assert_eq!(replay.steps(), 50);
        assert!(!replay.advance(1.0));
        assert_eq!(replay.steps(), 100);
        assert!(replay.complete());
    }

    #[test]
    fn an_empty_path_is_complete_at_once() {
        let replay = Replay::of(view(0));
        assert!(replay.complete());
    }
}
