//! The crate's error type, composed of the module errors.

use crate::{
    chance::ChanceError, gp::GpError, gru::GruError, planner::PlannerError,
    predictor::PredictorError, robot::RobotError, runtime::RuntimeError,
};

/// Any error of leapo-core.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// From the GP module.
    #[error(transparent)]
    Gp(#[from] GpError),
    /// From the GRU module.
    #[error(transparent)]
    Gru(#[from] GruError),
    /// From the chance-constraint module.
    #[error(transparent)]
    Chance(#[from] ChanceError),
    /// From the predictor module.
    #[error(transparent)]
    Predictor(#[from] PredictorError),
    /// From the robot model.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// From the planner.
    #[error(transparent)]
    Planner(#[from] PlannerError),
    /// From the runtime (bad input to the navigator, or bad navigator settings).
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
}
