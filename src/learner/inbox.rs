//! The inbox (SPEC 3): the requests the learner filed for the operator, at most
//! `operator.inbox` of them, ranked by their region's interest when filed (newer first
//! among equals), one per region, each expiring after `operator.expire_episodes`.
//!
//! The rank is the interest at filing, not the region's interest now: a person reading the
//! inbox sees requests keep their places, and the rank needs no tree lookups, so a save
//! holds the inbox as it is.

use serde::{Deserialize, Serialize};

use crate::learner::filed_request::FiledRequest;
use crate::learner::inbox_event::{Departure, InboxEvent};

/// The open requests, best ranked first, and how many were ever filed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inbox {
    requests: Vec<FiledRequest>,
    filed: usize,
}

impl Inbox {
    /// The open requests, best ranked first.
    pub fn requests(&self) -> &[FiledRequest] {
        &self.requests
    }

    /// Requests filed in the run so far (the last one's number).
    pub fn filed(&self) -> usize {
        self.filed
    }

    /// The number the next request gets.
    pub fn next_id(&self) -> usize {
        self.filed + 1
    }

    /// The open request of this number.
    pub fn get(&self, id: usize) -> Option<&FiledRequest> {
        self.requests.iter().find(|r| r.id == id)
    }

    /// The best-ranked open request.
    pub fn top(&self) -> Option<&FiledRequest> {
        self.requests.first()
    }

    /// Files `request` (numbered [`Inbox::next_id`] by its maker): it replaces an open
    /// request for the same region, then takes its rank; a full inbox loses its lowest.
    pub fn file(&mut self, request: FiledRequest, capacity: usize, events: &mut Vec<InboxEvent>) {
        self.filed = self.filed.max(request.id);
        let space = request.request.goal.space;
        let mut kept = Vec::with_capacity(self.requests.len() + 1);
        for open in self.requests.drain(..) {
            let same_region = open.request.goal.space == space
                && (open.region_holds(&request.unit) || request.region_holds(&open.unit));
            if same_region {
                events.push(InboxEvent::Left(open, Departure::Replaced(request.id)));
            } else {
                kept.push(open);
            }
        }
        self.requests = kept;
        events.push(InboxEvent::Filed(request.clone()));
        let at = self
            .requests
            .iter()
            .position(|open| ranks_below(open, &request))
            .unwrap_or(self.requests.len());
        self.requests.insert(at, request);
        while self.requests.len() > capacity.max(1) {
            if let Some(lowest) = self.requests.pop() {
                events.push(InboxEvent::Left(lowest, Departure::PushedOut));
            }
        }
    }

    /// Removes the requests filed `after` or more episodes before `episodes`.
    pub fn expire(&mut self, episodes: usize, after: usize, events: &mut Vec<InboxEvent>) {
        let (gone, kept): (Vec<_>, Vec<_>) = std::mem::take(&mut self.requests)
            .into_iter()
            .partition(|r| episodes.saturating_sub(r.filed_at) >= after);
        self.requests = kept;
        events.extend(
            gone.into_iter()
                .map(|r| InboxEvent::Left(r, Departure::Expired)),
        );
    }

    /// Takes the open request of this number out of the inbox.
    pub fn take(&mut self, id: usize) -> Option<FiledRequest> {
        let at = self.requests.iter().position(|r| r.id == id)?;
        Some(self.requests.remove(at))
    }

    /// What makes a saved inbox one no run could have made (numbers not unique or above
    /// the count filed, ranks out of order, more requests than `capacity`), if anything.
    pub fn problem(&self, capacity: usize) -> Option<String> {
        if self.requests.len() > capacity {
            return Some(format!(
                "{} open requests, more than operator.inbox ({capacity})",
                self.requests.len()
            ));
        }
        for (i, request) in self.requests.iter().enumerate() {
            if request.id == 0 || request.id > self.filed {
                return Some(format!(
                    "request {}: its number is not one of the {} filed",
                    request.id, self.filed
                ));
            }
            if self.requests[..i].iter().any(|r| r.id == request.id) {
                return Some(format!("request {}: filed twice", request.id));
            }
            if !request.interest.is_finite() {
                return Some(format!(
                    "request {}: its interest is not finite",
                    request.id
                ));
            }
            if i > 0 && ranks_below(&self.requests[i - 1], request) {
                return Some(format!("request {}: out of rank", request.id));
            }
        }
        None
    }
}

/// Whether `open` ranks below `other`: lower interest, or equal interest and older.
fn ranks_below(open: &FiledRequest, other: &FiledRequest) -> bool {
    open.interest
        .total_cmp(&other.interest)
        .then(open.id.cmp(&other.id))
        .is_lt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::goal::Goal;
    use crate::learner::interest::ChoiceMode;
    use crate::learner::operator_request::OperatorRequest;
    use crate::learner::strategy::Strategy;
    use crate::math::Real;

    /// A request numbered `id` for a goal at `x` of a one-dimensional space `space`, its
    /// region `[lower, upper]`, ranked by `interest`, filed at `filed_at`.
    fn filed(id: usize, space: usize, x: Real, region: [Real; 2], interest: Real) -> FiledRequest {
        FiledRequest {
            id,
            request: OperatorRequest {
                strategy: Strategy::OperatorPolicy,
                goal: Goal {
                    space,
                    point: vec![x],
                },
                choice: ChoiceMode::Uniform,
            },
            filed_at: id * 10,
            ran_as: Strategy::PolicyExploration,
            unit: vec![x],
            interest,
            lower: vec![region[0]],
            upper: vec![region[1]],
        }
    }

    fn ids(inbox: &Inbox) -> Vec<usize> {
        inbox.requests().iter().map(|r| r.id).collect()
    }

    #[test]
    fn requests_rank_by_interest_then_newer_first_and_a_full_inbox_loses_its_lowest() {
        let mut inbox = Inbox::default();
        let mut events = Vec::new();
        inbox.file(filed(1, 0, 0.1, [0.0, 0.2], 0.5), 3, &mut events);
        inbox.file(filed(2, 1, 0.1, [0.0, 0.2], 0.9), 3, &mut events);
        inbox.file(filed(3, 2, 0.1, [0.0, 0.2], 0.5), 3, &mut events);
        assert_eq!(
            ids(&inbox),
            vec![2, 3, 1],
            "equal interest: the newer first"
        );
        assert_eq!(inbox.problem(3), None);
        events.clear();
        inbox.file(filed(4, 3, 0.1, [0.0, 0.2], 0.7), 3, &mut events);
        assert_eq!(ids(&inbox), vec![2, 4, 3]);
        assert_eq!(
            events.last(),
            Some(&InboxEvent::Left(
                filed(1, 0, 0.1, [0.0, 0.2], 0.5),
                Departure::PushedOut
            ))
        );
        events.clear();
        inbox.file(filed(5, 4, 0.1, [0.0, 0.2], 0.1), 3, &mut events);
        assert_eq!(
            ids(&inbox),
            vec![2, 4, 3],
            "ranked below every one: never stays"
        );
        assert!(matches!(
            events.as_slice(),
            [InboxEvent::Filed(_), InboxEvent::Left(r, Departure::PushedOut)] if r.id == 5
        ));
        assert_eq!(inbox.filed(), 5);
        assert_eq!(inbox.next_id(), 6);
    }

    #[test]
    fn a_request_for_a_region_already_in_the_inbox_replaces_the_older_one() {
        let mut inbox = Inbox::default();
        let mut events = Vec::new();
        inbox.file(filed(1, 0, 0.1, [0.0, 0.5], 0.5), 5, &mut events);
        inbox.file(filed(2, 0, 0.7, [0.5, 1.0], 0.2), 5, &mut events);
        inbox.file(filed(3, 1, 0.3, [0.0, 0.5], 0.2), 5, &mut events);
        assert_eq!(
            ids(&inbox),
            vec![1, 3, 2],
            "other region or other space: both kept"
        );
        events.clear();
        inbox.file(filed(4, 0, 0.4, [0.0, 0.5], 0.1), 5, &mut events);
        assert_eq!(
            ids(&inbox),
            vec![3, 2, 4],
            "the older request of the region left"
        );
        assert!(matches!(
            events.first(),
            Some(InboxEvent::Left(r, Departure::Replaced(4))) if r.id == 1
        ));
        // A region that grew to hold an older request's goal replaces it too.
        inbox.file(filed(5, 0, 0.9, [0.0, 1.0], 0.3), 5, &mut events);
        assert_eq!(ids(&inbox), vec![5, 3]);
    }

    #[test]
    fn requests_expire_after_their_episodes_and_can_be_taken_by_number() {
        let mut inbox = Inbox::default();
        let mut events = Vec::new();
        for id in 1..=3 {
            inbox.file(filed(id, id, 0.1, [0.0, 1.0], 0.0), 5, &mut events);
        }
        events.clear();
        // Filed at 10, 20 and 30; expire after 15.
        inbox.expire(34, 15, &mut events);
        assert_eq!(ids(&inbox), vec![3, 2]);
        assert!(
            matches!(events.as_slice(), [InboxEvent::Left(r, Departure::Expired)] if r.id == 1)
        );
        assert_eq!(inbox.take(2).map(|r| r.id), Some(2));
        assert_eq!(inbox.take(2), None);
        assert_eq!(inbox.top().map(|r| r.id), Some(3));
        assert_eq!(inbox.get(3).map(|r| r.filed_at), Some(30));
    }

    #[test]
    fn a_saved_inbox_no_run_could_make_is_named() {
        let mut inbox = Inbox::default();
        let mut events = Vec::new();
        inbox.file(filed(1, 0, 0.1, [0.0, 1.0], 0.5), 5, &mut events);
        inbox.file(filed(2, 1, 0.1, [0.0, 1.0], 0.1), 5, &mut events);
        assert_eq!(inbox.problem(5), None);
        assert!(
            inbox
                .problem(1)
                .unwrap()
                .contains("more than operator.inbox")
        );
        let mut swapped = inbox.clone();
        swapped.requests.reverse();
        assert_eq!(
            swapped.problem(5).as_deref(),
            Some("request 1: out of rank")
        );
        let mut unknown = inbox.clone();
        unknown.filed = 1;
        assert!(
            unknown
                .problem(5)
                .unwrap()
                .contains("not one of the 1 filed")
        );
        let mut twice = inbox;
        twice.requests[1].id = 1;
        twice.requests[1].interest = 0.5;
        assert_eq!(twice.problem(5).as_deref(), Some("request 1: filed twice"));
    }
}
