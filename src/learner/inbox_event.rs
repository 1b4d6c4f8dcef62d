//! What happened to the inbox (SPEC 3): a request filed, or one that left it and why. The
//! session turns these into events the console shows and the journal keeps.

use crate::learner::filed_request::FiledRequest;

/// Why a request left the inbox.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Departure {
    /// It waited `operator.expire_episodes` episodes.
    Expired,
    /// A higher-ranked request took its place in a full inbox (or it ranked below every
    /// request of a full inbox, and never stayed).
    PushedOut,
    /// A newer request for the same region replaced it; the newer one's number.
    Replaced(usize),
    /// The operator answered it.
    Answered,
    /// The operator dismissed it.
    Dismissed,
}

/// One change of the inbox.
#[derive(Clone, Debug, PartialEq)]
pub enum InboxEvent {
    /// A request was filed (it may leave again at once: see [`Departure::PushedOut`]).
    Filed(FiledRequest),
    /// A request left the inbox.
    Left(FiledRequest, Departure),
}
