//! How many operator requests a run filed and how many of them the teacher's suggestion
//! could answer as it stood (SPEC 3: the learner asks what can be answered), how many left
//! the inbox unanswered, and how full the inbox was. Early in a run little is reached, so
//! the share is also counted from episode 1,000 on.

use serde::{Deserialize, Serialize};

use crate::math::Real;

/// Where the later share starts counting.
pub const SETTLED_AFTER: usize = 1_000;

/// Requests filed and answerable, over the run and from [`SETTLED_AFTER`] episodes on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct RequestTally {
    /// Requests the learner filed.
    pub filed: usize,
    /// Of which the teacher's suggestion, in the kind preferred, could be built.
    pub answerable: usize,
    /// Requests filed once the memory held [`SETTLED_AFTER`] episodes.
    pub filed_settled: usize,
    /// Of which answerable.
    pub answerable_settled: usize,
    /// Requests that left the inbox unanswered: expired, pushed out or replaced.
    pub expired: usize,
    /// Open requests summed over the episodes sampled, and the episodes sampled.
    pub inbox_sum: u64,
    /// Episodes the inbox's size was sampled at.
    pub inbox_samples: u64,
}

impl RequestTally {
    /// Counts a request filed when the memory held `episodes`.
    pub fn count(&mut self, episodes: usize, answerable: bool) {
        self.filed += 1;
        self.answerable += usize::from(answerable);
        if episodes >= SETTLED_AFTER {
            self.filed_settled += 1;
            self.answerable_settled += usize::from(answerable);
        }
    }

    /// Samples the inbox's size (once per episode).
    pub fn sample_inbox(&mut self, open: usize) {
        self.inbox_sum += open as u64;
        self.inbox_samples += 1;
    }

    /// The inbox's mean size over the episodes sampled; `None` before any.
    pub fn inbox_mean(&self) -> Option<Real> {
        (self.inbox_samples > 0).then(|| self.inbox_sum as Real / self.inbox_samples as Real)
    }

    /// The share answerable over the run; `None` with no request.
    pub fn share(&self) -> Option<Real> {
        (self.filed > 0).then(|| self.answerable as Real / self.filed as Real)
    }

    /// The share answerable from [`SETTLED_AFTER`] episodes on; `None` with no request
    /// there.
    pub fn settled_share(&self) -> Option<Real> {
        (self.filed_settled > 0)
            .then(|| self.answerable_settled as Real / self.filed_settled as Real)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_count_the_whole_run_and_its_settled_part() {
        let mut tally = RequestTally::default();
        assert_eq!(tally.share(), None);
        tally.count(10, false);
        tally.count(999, true);
        tally.count(1_000, true);
        tally.count(5_000, false);
        assert_eq!(tally.share(), Some(0.5));
        assert_eq!(tally.settled_share(), Some(0.5));
        tally.count(6_000, true);
        assert_eq!(tally.settled_share(), Some(2.0 / 3.0));
        assert_eq!(tally.inbox_mean(), None);
        tally.sample_inbox(2);
        tally.sample_inbox(5);
        assert_eq!(tally.inbox_mean(), Some(3.5));
    }
}
