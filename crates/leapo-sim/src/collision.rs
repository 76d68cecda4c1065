//! Exact collision geometry of the simulated world (parry2d-f64): the robot's rectangle (or disc)
//! against an obstacle's disc at its true centre.
//!
//! parry 0.31 works in glam types; the conversion from nalgebra happens here and nowhere else.

use leapo_core::robot::{RobotShape, RobotState};
use nalgebra::Vector2;
use parry2d_f64::{
    math::{Pose, Vector},
    query,
    shape::{Ball, Cuboid},
};

/// nalgebra → glam, the one conversion point.
fn to_glam(v: &Vector2<f64>) -> Vector {
    Vector::new(v.x, v.y)
}

/// The robot's pose in parry: the rectangle's centre at (x, y), rotated by θ.
fn robot_pose(state: &RobotState) -> Pose {
    Pose::new(to_glam(&state.position()), state.theta)
}

/// Signed clearance between the robot (rectangle or disc) at `state` and the disc of `radius`
/// centred at `center` \[m\]: the distance between the shapes when apart, minus the penetration
/// depth when they overlap (so < 0 means a collision, 0 touching).
///
/// `query::distance` gives the gap when apart (it is 0 for any overlap), and `query::contact`
/// the depth when they overlap. Non-finite input gives NaN.
pub fn robot_disc_clearance(
    shape: &RobotShape,
    state: &RobotState,
    center: &Vector2<f64>,
    radius: f64,
) -> f64 {
    if !(state.is_finite() && center.iter().all(|v| v.is_finite()) && radius.is_finite()) {
        return f64::NAN;
    }
    if shape.disc {
        return (center - state.position()).norm() - shape.half_length - radius.max(0.0);
    }
    let robot = Cuboid::new(Vector::new(shape.half_length, shape.half_width));
    let disc = Ball::new(radius.max(0.0));
    let pose_robot = robot_pose(state);
    let pose_disc = Pose::from_translation(to_glam(center));
    let distance = query::distance(&pose_robot, &robot, &pose_disc, &disc)
        .map(|d| d.distance)
        .unwrap_or(f64::NAN);
    if distance > 0.0 {
        return distance;
    }
    match query::contact(&pose_robot, &robot, &pose_disc, &disc, 0.0) {
        Ok(Some(contact)) => contact.dist.min(0.0),
        Ok(None) => 0.0,
        Err(_) => f64::NAN,
    }
}

/// Whether the robot at `state` overlaps the disc (clearance < 0).
pub fn collides(
    shape: &RobotShape,
    state: &RobotState,
    center: &Vector2<f64>,
    radius: f64,
) -> bool {
    robot_disc_clearance(shape, state, center, radius) < 0.0
}
