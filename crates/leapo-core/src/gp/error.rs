//! Errors of the GP module.

/// What can go wrong when fitting or conditioning a GP.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GpError {
    /// A setting is out of its valid range (its path from [`GpSettings`](super::GpSettings),
    /// e.g. `bounds.lower.length_scale`).
    #[error("GP: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
    /// Training data is not usable.
    #[error("invalid GP data: {reason}")]
    InvalidData {
        /// What is wrong with it.
        reason: String,
    },
    /// The likelihood or its gradient overflowed: the data or hyperparameters are too extreme to
    /// evaluate (for example values near [`crate::gp::MAX_ABS_DATA`] with a tiny noise).
    #[error("GP {quantity} is not finite for these data and hyperparameters")]
    NotFinite {
        /// What overflowed.
        quantity: &'static str,
    },
    /// The covariance matrix stayed indefinite even with the largest jitter.
    #[error("GP covariance is not positive definite (n = {n}, largest jitter tried {jitter:e})")]
    NotPositiveDefinite {
        /// Number of training points.
        n: usize,
        /// The largest diagonal jitter that was tried.
        jitter: f64,
    },
}

crate::invalid_setting::maybe_invalid_setting!(GpError);
