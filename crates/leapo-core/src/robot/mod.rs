//! The robot: kinematic bicycle (paper (20)) with forward-Euler and RK4 steps, input and state
//! bounds, and the rectangular shape of (2)-(3).
//!
//! The speed bounds default to the reference code's v ∈ [−10, 20] m/s, not the paper's stated
//! [−1, 2] m/s: the scenarios' reference moves at 6 m/s, which a robot capped at 2 m/s cannot follow.

mod bicycle;
mod error;
mod shape;
mod state;

pub use bicycle::BicycleModel;
pub use error::RobotError;
pub use shape::RobotShape;
pub use state::{RobotInput, RobotState};
