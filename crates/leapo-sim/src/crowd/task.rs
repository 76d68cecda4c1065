//! A robot's task among the crowd: from a start to a goal.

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
}
