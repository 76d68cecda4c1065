//! Errors of the robot model: a setting out of range.

use thiserror::Error;

/// An invalid robot parameter.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RobotError {
    /// A model or shape parameter is out of its valid range.
    #[error("robot: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
}
