//! The robot's footprint as the world measures it: the planner's rectangle, or a disc.

use leapo_core::robot::{RobotShape, RobotState};
use nalgebra::Vector2;

use crate::collision::robot_disc_clearance;

/// What the world checks people against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Footprint {
    /// The planner's rectangle.
    Rectangle(RobotShape),
    /// A disc of this radius \[m\] about the robot's reference point.
    Disc(f64),
}

impl Footprint {
    /// Exact clearance to a person's disc at `center` with `radius` \[m\]: the gap when apart,
    /// minus the penetration depth when overlapping (< 0 is a collision).
    pub fn clearance(&self, state: &RobotState, center: &Vector2<f64>, radius: f64) -> f64 {
        match self {
            Self::Rectangle(shape) => robot_disc_clearance(shape, state, center, radius),
            Self::Disc(r) => (center - state.position()).norm() - r - radius,
        }
    }

    /// The smallest disc about the reference point that holds the footprint \[m\]: the robot as
    /// the ORCA people see it.
    pub fn outer_radius(&self) -> f64 {
        match self {
            Self::Rectangle(shape) => shape.bounding_radius(),
            Self::Disc(r) => *r,
        }
    }
}
