//! Errors of the runtime: bad settings and bad input to [`Navigator::step`](super::Navigator::step).

use thiserror::Error;

/// What the navigator rejects. A rejected call changes nothing: tracks, warm start and time are
/// as before it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RuntimeError {
    /// A setting is out of its valid range, or two settings disagree, by its path from
    /// [`NavigatorSettings`](super::NavigatorSettings) (`forget_after`, `predictor.horizon`).
    #[error("navigator: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
    /// `now` is NaN or infinite.
    #[error("time `now` is not finite: {now}")]
    NonFiniteTime {
        /// The time given.
        now: f64,
    },
    /// `now` is before the previous call's.
    #[error("time went backwards: now = {now} s after {previous} s")]
    TimeWentBackwards {
        /// The previous call's `now`.
        previous: f64,
        /// The time given.
        now: f64,
    },
    /// Two objects of one call have the same id.
    #[error("object id {id} appears twice in one step")]
    DuplicateId {
        /// The repeated id.
        id: u64,
    },
    /// An object's time, position or radius is NaN or infinite, or its radius is negative.
    #[error("object {id}: {what} is not valid: {value}")]
    InvalidObject {
        /// The object's id.
        id: u64,
        /// Which field (`time`, `position.x`, `position.y`, `radius`).
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A goal's speed is not finite and positive, or one of its points is not finite (or
    /// beyond [`MAX_COORDINATE`](super::MAX_COORDINATE)).
    #[error("goal: {what} is not valid: {value}")]
    InvalidGoal {
        /// Which field (`speed`, `position.x`, `path[2].y`).
        what: String,
        /// The value given.
        value: f64,
    },
    /// An object observed after `now`.
    #[error("object {id} is stamped {time} s, after now = {now} s")]
    ObservationInFuture {
        /// The object's id.
        id: u64,
        /// Its time stamp.
        time: f64,
        /// The call's `now`.
        now: f64,
    },
    /// An object observed before its track's last observation, or at the same time at another
    /// position.
    #[error(
        "object {id} is stamped {time} s, before or at its track's last observation at {last} s"
    )]
    ObservationOutOfOrder {
        /// The object's id.
        id: u64,
        /// Its time stamp.
        time: f64,
        /// The track's last observation time.
        last: f64,
    },
    /// A predictor built for a new track has another horizon than the plan's look-ahead in
    /// periods.
    #[error(
        "the predictor built for object {id} has horizon {got}, the plan looks {expected} periods ahead"
    )]
    PredictorHorizon {
        /// The object's id.
        id: u64,
        /// The plan's look-ahead in periods, p_N (H without coarse steps).
        expected: usize,
        /// The predictor's.
        got: usize,
    },
}

crate::invalid_setting::maybe_invalid_setting!(RuntimeError);
