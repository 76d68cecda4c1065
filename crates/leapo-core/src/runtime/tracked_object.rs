//! One detected object, as a robot's perception reports it.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// An object observed by the robot's perception: the navigator's input per object and period.
///
/// `id` is the perception's track id: the same id in successive calls is the same object. The
/// time stamp may be anywhere up to the call's `now` (sensor latency, a detector slower than the
/// control loop); predictions are re-timed to the planner's step times.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackedObject {
    /// The perception's id of the object.
    pub id: u64,
    /// When the position was observed \[s\], on the same clock as `now`.
    pub time: f64,
    /// The observed centre \[m\], in the frame of the robot state and reference.
    pub position: Vector2<f64>,
    /// Radius c_r of the disc the object occupies \[m\], >= 0.
    pub radius: f64,
}
