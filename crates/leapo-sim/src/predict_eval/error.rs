//! Errors of a prediction evaluation.

use leapo_core::predictor::PredictorError;

use crate::scenario::ScenarioError;

/// Anything that stops a prediction evaluation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PredictEvalError {
    /// The scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A predictor (a bad setting, or a failure on the scenario's observations).
    #[error(transparent)]
    Predictor(#[from] PredictorError),
    /// An option out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}
