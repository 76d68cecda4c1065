//! Errors of a closed-loop run: what stops a simulation of the robot among its obstacles.

use leapo_core::{planner::PlannerError, predictor::PredictorError};

use crate::scenario::ScenarioError;

/// Anything that stops a closed-loop run (one seed, a batch of them, or a crowd episode).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A predictor.
    #[error(transparent)]
    Predictor(#[from] PredictorError),
    /// The planner (bad configuration or input; solver trouble is a plan status instead).
    #[error(transparent)]
    Planner(#[from] PlannerError),
    /// An obstacle overlaps the robot at t = 0: the run would start in a collision.
    #[error(
        "obstacle {obstacle} overlaps the robot at the start (clearance {clearance:.3} m): move its `start` or the robot's"
    )]
    StartsInCollision {
        /// Index of the obstacle in the scenario.
        obstacle: usize,
        /// Exact signed clearance at t = 0 \[m\] (< 0, or NaN for non-finite input).
        clearance: f64,
    },
    /// Anything else leapo-core rejects (the navigator's input or settings, a robot model).
    #[error(transparent)]
    Core(leapo_core::Error),
    /// An option out of range (a count of zero, a bad crowd setting).
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}

impl From<leapo_core::Error> for RunError {
    /// The predictor's and planner's errors keep their own variants.
    fn from(e: leapo_core::Error) -> Self {
        match e {
            leapo_core::Error::Predictor(e) => Self::Predictor(e),
            leapo_core::Error::Planner(e) => Self::Planner(e),
            e => Self::Core(e),
        }
    }
}
