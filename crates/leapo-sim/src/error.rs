//! Simulator errors.

use leapo_core::predictor::PredictorError;

use crate::{scenario::ScenarioError, tracks::TracksError};

/// Anything that stops a simulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A predictor.
    #[error(transparent)]
    Predictor(#[from] PredictorError),
    /// A track evaluation (bad file, line, option).
    #[error(transparent)]
    Tracks(#[from] TracksError),
    /// A command-line option out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}
