//! Simulator errors.

use leapo_core::{planner::PlannerError, predictor::PredictorError};

use crate::{mcap_log::LogError, plot::PlotError, scenario::ScenarioError, tracks::TracksError};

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
    /// The planner (bad configuration or input; solver trouble is a plan status instead).
    #[error(transparent)]
    Planner(#[from] PlannerError),
    /// Writing the MCAP log.
    #[error(transparent)]
    Log(#[from] LogError),
    /// Drawing a picture.
    #[error(transparent)]
    Plot(#[from] PlotError),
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
    /// Settings that could not be loaded (a file, a key, a value).
    #[error(transparent)]
    Settings(#[from] crate::settings_loader::SettingsError),
    /// Anything else leapo-core rejects (the navigator's input or settings, a robot model).
    #[error(transparent)]
    Core(leapo_core::Error),
    /// A command-line option out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}

impl From<leapo_core::Error> for SimError {
    /// The predictor's and planner's errors keep their own variants.
    fn from(e: leapo_core::Error) -> Self {
        match e {
            leapo_core::Error::Predictor(e) => Self::Predictor(e),
            leapo_core::Error::Planner(e) => Self::Planner(e),
            e => Self::Core(e),
        }
    }
}
