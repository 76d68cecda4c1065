//! Errors of the chance-constraint module.

/// An invalid confidence level or schedule.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChanceError {
    /// A confidence level outside the open interval (0, 1).
    #[error("confidence `{field}` must lie in (0, 1), got {value}")]
    ConfidenceOutOfRange {
        /// Which level (`confidence`, `first`, `last`).
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A decaying schedule whose last level exceeds its first.
    #[error("a decaying confidence schedule needs first >= last, got first {first}, last {last}")]
    NotDecaying {
        /// γ_1.
        first: f64,
        /// γ_H.
        last: f64,
    },
}
