//! Errors of the predictor module.

use crate::{chance::ChanceError, gp::GpError, gru::GruError};

/// What a predictor rejects, or what went wrong inside it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PredictorError {
    /// An observed position with a NaN or infinite coordinate.
    #[error("observed position is not finite: ({x}, {y})")]
    NonFinitePosition {
        /// x coordinate given.
        x: f64,
        /// y coordinate given.
        y: f64,
    },
    /// A NaN or infinite timestamp.
    #[error("observation time is not finite: {time}")]
    NonFiniteTime {
        /// The time given.
        time: f64,
    },
    /// A timestamp not after the previous one.
    #[error("observation times must increase: got {time} s after {previous} s")]
    NonIncreasingTime {
        /// The previous observation's time.
        previous: f64,
        /// The time given.
        time: f64,
    },
    /// `predict` before any `observe`.
    #[error("no observation yet: call observe() before predict()")]
    NoObservations,
    /// The last update failed (its error was returned then), so there is no model to predict
    /// with until the next successful observation.
    #[error("the last update failed; observe again before predicting")]
    ModelUnavailable,
    /// A setting out of its valid range.
    #[error("invalid predictor setting `{field}`: {reason}")]
    InvalidSettings {
        /// The offending field.
        field: &'static str,
        /// Why it is invalid.
        reason: String,
    },
    /// From the GP.
    #[error(transparent)]
    Gp(#[from] GpError),
    /// From the GRU.
    #[error(transparent)]
    Gru(#[from] GruError),
    /// From the confidence schedule.
    #[error(transparent)]
    Chance(#[from] ChanceError),
}
