//! Errors of the planner: bad settings and bad input (solver trouble is a plan status instead).

use thiserror::Error;

use crate::robot::RobotState;

/// Bad configuration or bad input to the planner. Solver trouble is never an error: it is a
/// [`ScpStatus`](super::ScpStatus) on the returned plan.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlannerError {
    /// A configuration field is out of its valid range, by its full path from
    /// [`PlannerConfig`](super::PlannerConfig) (`scp.trust_min`, `model.steer_max`).
    #[error("planner: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
    /// The current state has a NaN or infinite component.
    #[error("robot state is not finite: {state:?}")]
    NonFiniteState {
        /// The state as given.
        state: RobotState,
    },
    /// The reference does not have one point per horizon step.
    #[error("reference has {got} points, the plan needs one per step: {expected}")]
    ReferenceLength {
        /// The planner's horizon H.
        expected: usize,
        /// The number of points given.
        got: usize,
    },
    /// A reference point is NaN or infinite.
    #[error("reference point r_{step} is not finite")]
    NonFiniteReference {
        /// Horizon step i (1-based) of the bad point.
        step: usize,
    },
    /// The look-ahead point (a goal, or a point of a path) is not finite.
    #[error("look-ahead point is not finite: ({x}, {y})")]
    NonFiniteLookAhead {
        /// Its x \[m\].
        x: f64,
        /// Its y \[m\].
        y: f64,
    },
    /// An obstacle's centres or half widths do not have one entry per plan step.
    #[error(
        "obstacle {obstacle} has {centers} centres and {half_widths} half widths, the plan needs one per step: {expected}"
    )]
    ObstacleHorizon {
        /// Index of the obstacle in the slice given.
        obstacle: usize,
        /// The planner's horizon H.
        expected: usize,
        /// Number of centres given.
        centers: usize,
        /// Number of half widths given.
        half_widths: usize,
    },
    /// An obstacle has non-finite or negative data.
    #[error("obstacle {obstacle}, step {step}: {reason}")]
    InvalidObstacle {
        /// Index of the obstacle in the slice given.
        obstacle: usize,
        /// Horizon step i (1-based), or 0 for the radius.
        step: usize,
        /// What is wrong.
        reason: &'static str,
    },
}

crate::invalid_setting::maybe_invalid_setting!(PlannerError);
