//! A robot's task among the crowd: from a start to a goal along a straight reference.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Start, goal, when to start and how long it may take.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Start position \[m\]; the robot starts there at rest, facing the goal.
    pub start: [f64; 2],
    /// Goal position \[m\].
    pub goal: [f64; 2],
    /// Scenario time of the start \[s\] (the recording's clock minus the scenario's offset).
    pub start_time: f64,
    /// Time allowed to reach the goal \[s\].
    pub time_limit: f64,
}

impl Task {
    /// Start as a vector.
    pub fn start(&self) -> Vector2<f64> {
        Vector2::new(self.start[0], self.start[1])
    }

    /// Goal as a vector.
    pub fn goal(&self) -> Vector2<f64> {
        Vector2::new(self.goal[0], self.goal[1])
    }

    /// Heading from start to goal \[rad\].
    pub fn heading(&self) -> f64 {
        let d = self.goal() - self.start();
        d.y.atan2(d.x)
    }

    /// The reference at `periods` periods of `dt` ahead (r_1..r_N) from the robot at `position`: the straight line from there to
    /// the goal at `speed`, stopping at the goal (at the start, the straight line from start to
    /// goal). Re-anchored at the robot every period, not at the clock or the original line: a
    /// robot that waited or gave way is neither pulled towards a reference far ahead nor back
    /// to the line, which for a car-like robot at rest facing away from it is a local minimum.
    pub fn reference(
        &self,
        position: Vector2<f64>,
        speed: f64,
        dt: f64,
        periods: &[usize],
    ) -> Vec<Vector2<f64>> {
        let to_goal = self.goal() - position;
        let length = to_goal.norm();
        let dir = if length > 0.0 {
            to_goal / length
        } else {
            Vector2::zeros()
        };
        periods
            .iter()
            .map(|&p| position + dir * (speed * dt * p as f64).min(length))
            .collect()
    }
}
