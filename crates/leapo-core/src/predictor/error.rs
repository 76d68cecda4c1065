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
    /// A finite position too large to predict from: its displacements and their squares would
    /// lose all precision or overflow.
    #[error(
        "observed position ({x}, {y}) is beyond the representable range: each coordinate must be within ±{limit} m"
    )]
    PositionOutOfRange {
        /// x coordinate given.
        x: f64,
        /// y coordinate given.
        y: f64,
        /// The bound on |x| and |y|, [`crate::predictor::MAX_ABS_POSITION`].
        limit: f64,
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
    /// Two observations so close in time that the displacement per nominal step between them
    /// overflows.
    #[error(
        "observations at {previous:?} s and {time:?} s are too close for their displacement to be represented"
    )]
    UnrepresentableDisplacement {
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
    /// A model produced a non-finite prediction (a degenerate fit); it is refused, and there is
    /// no prediction until the next successful observation.
    #[error("the model's prediction is not finite at step {step}")]
    NonFinitePrediction {
        /// The first horizon step i (1-based) with a non-finite value.
        step: usize,
    },
    /// Sequences that cannot form a prediction (lengths that differ, a negative variance).
    #[error("invalid prediction: {reason}")]
    InvalidPrediction {
        /// What is wrong.
        reason: String,
    },
    /// A covariance whose shape does not match the mean's length.
    #[error(
        "covariance is {rows}x{cols}, expected {expected}x{expected} for a mean of length {expected}"
    )]
    CovarianceShape {
        /// The mean's length H.
        expected: usize,
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
    },
    /// A setting out of its valid range, by its full path from the predictor's settings
    /// (`gp.max_iterations`, `gru.hidden`).
    #[error("predictor: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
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

crate::invalid_setting::maybe_invalid_setting!(PredictorError);
