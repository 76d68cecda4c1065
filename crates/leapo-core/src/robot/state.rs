//! The robot's state (position, heading, speed) and input (steering, acceleration).

use nalgebra::{Vector2, Vector4};
use serde::{Deserialize, Serialize};

/// Robot state s = (x, y, θ, v): rear-axle position \[m\], heading \[rad\], speed \[m/s\].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotState {
    /// Position along the world x axis \[m\].
    pub x: f64,
    /// Position along the world y axis \[m\].
    pub y: f64,
    /// Heading, counter-clockwise from the x axis \[rad\].
    pub theta: f64,
    /// Longitudinal speed \[m/s\].
    pub v: f64,
}

impl RobotState {
    /// A state from its four components.
    pub fn new(x: f64, y: f64, theta: f64, v: f64) -> Self {
        Self { x, y, theta, v }
    }

    /// The position p = (x, y).
    pub fn position(&self) -> Vector2<f64> {
        Vector2::new(self.x, self.y)
    }

    /// The state as the vector (x, y, θ, v).
    pub fn to_vector(&self) -> Vector4<f64> {
        Vector4::new(self.x, self.y, self.theta, self.v)
    }

    /// The state from the vector (x, y, θ, v).
    pub fn from_vector(s: &Vector4<f64>) -> Self {
        Self::new(s[0], s[1], s[2], s[3])
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite() && self.v.is_finite()
    }
}

/// Robot input u = (β, e): steering angle \[rad\] and longitudinal acceleration \[m/s²\].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotInput {
    /// Steering angle β \[rad\].
    pub steer: f64,
    /// Longitudinal acceleration e \[m/s²\].
    pub accel: f64,
}

impl RobotInput {
    /// An input from its two components.
    pub fn new(steer: f64, accel: f64) -> Self {
        Self { steer, accel }
    }

    /// Whether both components are finite.
    pub fn is_finite(&self) -> bool {
        self.steer.is_finite() && self.accel.is_finite()
    }
}
