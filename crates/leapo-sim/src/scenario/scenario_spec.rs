//! A scenario: the robot's reference and the obstacles' motions.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use leapo_core::robot::RobotState;

use super::{Motion, ScenarioError};

/// One obstacle: a disc whose centre starts at `start` and moves with `motion` plus noise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Initial centre, m.
    pub start: [f64; 2],
    /// Noise-free velocity.
    pub motion: Motion,
    /// Standard deviation of the N(0, σ²) noise added to each velocity component every step,
    /// m/s. The paper's value is 1.
    #[serde(default = "default_noise_std")]
    pub noise_std: f64,
    /// Disc radius c_r, m. The paper's value is 2.
    #[serde(default = "default_radius")]
    pub radius: f64,
}

fn default_noise_std() -> f64 {
    1.0
}

fn default_radius() -> f64 {
    2.0
}

/// The straight reference path r(t) = (x₀ + speed · t, y).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// x at t = 0, m.
    pub x0: f64,
    /// Constant y, m.
    pub y: f64,
    /// Speed along x, m/s.
    pub speed: f64,
}

impl Reference {
    /// r(t).
    pub fn at(&self, t: f64) -> Vector2<f64> {
        Vector2::new(self.x0 + self.speed * t, self.y)
    }
}

/// A whole scenario, as read from TOML.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name, for reports.
    pub name: String,
    /// Control periods simulated. The paper's figures run 70.
    pub steps: usize,
    /// Control period τ, s.
    pub dt: f64,
    /// Detection range R_d, m: an obstacle is observed while its centre is this close.
    pub detection_range: f64,
    /// The robot's reference path.
    pub reference: Reference,
    /// The robot's initial state (x, y, θ, v) \[m, m, rad, m/s\]; when absent, the reference's
    /// start (x₀, y, 0, speed), which is the paper's (0, 2, 0, 6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot_start: Option<[f64; 4]>,
    /// The obstacles.
    pub obstacles: Vec<ObstacleSpec>,
}

impl Scenario {
    /// The robot's state at t = 0: `robot_start`, or the reference's start (x₀, y, 0, speed).
    pub fn robot_start_state(&self) -> RobotState {
        match self.robot_start {
            Some([x, y, theta, v]) => RobotState::new(x, y, theta, v),
            None => RobotState::new(
                self.reference.x0,
                self.reference.y,
                0.0,
                self.reference.speed,
            ),
        }
    }

    /// Checks that the scenario can be simulated.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming the bad field.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let bad = |field: String, reason: &str| {
            Err(ScenarioError::Invalid {
                scenario: self.name.clone(),
                field,
                reason: reason.to_string(),
            })
        };
        if self.steps == 0 {
            return bad("steps".into(), "must be at least 1");
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt".into(), "must be finite and > 0");
        }
        if !(self.detection_range.is_finite() && self.detection_range > 0.0) {
            return bad("detection_range".into(), "must be finite and > 0");
        }
        let r = &self.reference;
        for (field, v) in [("x0", r.x0), ("y", r.y), ("speed", r.speed)] {
            if !v.is_finite() {
                return bad(format!("reference.{field}"), "must be finite");
            }
        }
        if let Some(s) = self.robot_start
            && !s.iter().all(|v| v.is_finite())
        {
            return bad("robot_start".into(), "every number must be finite");
        }
        for (j, o) in self.obstacles.iter().enumerate() {
            if !o.start.iter().all(|v| v.is_finite()) {
                return bad(format!("obstacles[{j}].start"), "must be finite");
            }
            if let Some((field, reason)) = o.motion.invalid() {
                return bad(format!("obstacles[{j}].motion.{field}"), reason);
            }
            if !(o.noise_std.is_finite() && o.noise_std >= 0.0) {
                return bad(
                    format!("obstacles[{j}].noise_std"),
                    "must be finite and >= 0",
                );
            }
            if !(o.radius.is_finite() && o.radius > 0.0) {
                return bad(format!("obstacles[{j}].radius"), "must be finite and > 0");
            }
        }
        Ok(())
    }
}
