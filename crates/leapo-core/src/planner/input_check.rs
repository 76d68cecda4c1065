//! The planner's input check: what makes a call bad input rather than solver trouble.

use nalgebra::Vector2;

use super::PlannerError;
use crate::chance::InflatedObstacle;
use crate::robot::RobotState;

/// Checks a call's input for horizon `h`.
///
/// # Errors
/// The first bad item, as documented on [`Planner::plan`](super::Planner::plan).
pub(crate) fn check_input(
    h: usize,
    state: &RobotState,
    reference: &[Vector2<f64>],
    obstacles: &[InflatedObstacle],
) -> Result<(), PlannerError> {
    if !state.is_finite() {
        return Err(PlannerError::NonFiniteState { state: *state });
    }
    if reference.len() != h {
        return Err(PlannerError::ReferenceLength {
            expected: h,
            got: reference.len(),
        });
    }
    if let Some(k) = reference
        .iter()
        .position(|r| !r.iter().all(|v| v.is_finite()))
    {
        return Err(PlannerError::NonFiniteReference { step: k + 1 });
    }
    for (j, o) in obstacles.iter().enumerate() {
        if o.centers.len() != h || o.half_widths.len() != h {
            return Err(PlannerError::ObstacleHorizon {
                obstacle: j,
                expected: h,
                centers: o.centers.len(),
                half_widths: o.half_widths.len(),
            });
        }
        if !(o.radius.is_finite() && o.radius >= 0.0) {
            return Err(PlannerError::InvalidObstacle {
                obstacle: j,
                step: 0,
                reason: "radius must be finite and >= 0",
            });
        }
        for k in 0..h {
            if !o.centers[k].iter().all(|v| v.is_finite()) {
                return Err(PlannerError::InvalidObstacle {
                    obstacle: j,
                    step: k + 1,
                    reason: "centre is not finite",
                });
            }
            if !o.half_widths[k].iter().all(|v| v.is_finite() && *v >= 0.0) {
                return Err(PlannerError::InvalidObstacle {
                    obstacle: j,
                    step: k + 1,
                    reason: "half widths must be finite and >= 0",
                });
            }
        }
    }
    Ok(())
}
