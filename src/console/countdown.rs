//! The time a person has to answer the open request before it is declined: set anew for
//! each request the snapshots show, paused while the person types, run down by the ticks.

use crate::console::snapshot::Snapshot;
use crate::learner::OperatorRequest;
use crate::math::Real;

/// The countdown of the open request.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Countdown {
    /// Seconds left, while a request is open and has not run out.
    left: Option<Real>,
    /// The request it belongs to (not its episode count: a decline adds no episode, so the
    /// next request may open at the same count and needs its own time).
    request: Option<OperatorRequest>,
}

impl Countdown {
    /// Seconds left before the open request is declined.
    pub fn left(&self) -> Option<Real> {
        self.left
    }

    /// Follows a new snapshot: a request not seen before gets the whole time, no request
    /// none.
    pub fn follow(&mut self, snapshot: &Snapshot) {
        match (&snapshot.request, &self.request) {
            (Some(view), shown) if shown.as_ref() != Some(&view.request) => {
                self.left = Some(snapshot.timeout_s);
                self.request = Some(view.request.clone());
            }
            (None, _) => {
                self.left = None;
                self.request = None;
            }
            _ => {}
        }
    }

    /// Runs `seconds` off; true once when the time has run out (then it stops until the
    /// next request: the decline it causes is sent once).
    pub fn run(&mut self, seconds: Real) -> bool {
        let Some(left) = self.left.as_mut() else {
            return false;
        };
        *left -= seconds;
        if *left > 0.0 {
            return false;
        }
        self.left = None;
        true
    }
}
