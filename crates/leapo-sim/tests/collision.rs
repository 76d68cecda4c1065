//! Tests of the exact robot-disc clearance against parry and on overlap.

use std::f64::consts::FRAC_PI_2;

use leapo_core::robot::{RobotShape, RobotState};
use leapo_sim::collision::{collides, robot_disc_clearance};
use nalgebra::Vector2;

fn clearance(theta: f64, disc: (f64, f64), radius: f64) -> f64 {
    let robot = RobotState::new(1.0, 2.0, theta, 6.0);
    let centre = Vector2::new(1.0 + disc.0, 2.0 + disc.1);
    robot_disc_clearance(&RobotShape::default(), &robot, &centre, radius)
}

#[test]
fn parry_distance_matches_hand_computed_cases() {
    // Half extents 2.5 x 1: disc 5 m ahead along the body axis.
    assert!((clearance(0.0, (5.0, 0.0), 2.0) - 0.5).abs() < 1e-9);
    // Rotated a quarter turn, the same disc faces the 1 m half width.
    assert!((clearance(FRAC_PI_2, (5.0, 0.0), 2.0) - 2.0).abs() < 1e-9);
    // Nearest feature a corner: corner (2.5, 1), disc 3-4-5 away from it.
    assert!((clearance(0.0, (5.5, 5.0), 2.0) - 3.0).abs() < 1e-9);
    // Rotated 90°, the corner (1, 2.5) of the body frame's (2.5, -1) is at world offset (1, 2.5).
    assert!((clearance(FRAC_PI_2, (4.0, 6.5), 2.0) - 3.0).abs() < 1e-9);
    // Rotated 45°: the corner (2.5, 1) is at ((2.5 - 1)/√2, (2.5 + 1)/√2).
    let c = std::f64::consts::FRAC_1_SQRT_2;
    let corner = (1.5 * c, 3.5 * c);
    let dir = Vector2::new(corner.0, corner.1).normalize();
    let disc = (corner.0 + 3.0 * dir.x, corner.1 + 3.0 * dir.y);
    // The corner's own direction from the centre is not a face normal, so the disc's nearest
    // point is that corner: 3 m minus the radius.
    assert!((clearance(std::f64::consts::FRAC_PI_4, disc, 1.0) - 2.0).abs() < 1e-9);
}

#[test]
fn overlap_is_negative_with_the_penetration_depth() {
    // Disc centre 3 m ahead, radius 2: it reaches 1.5 m into the 2.5 m half length.
    let c = clearance(0.0, (3.0, 0.0), 2.0);
    assert!((c + 1.5).abs() < 1e-9, "{c}");
    // Rotated: the same disc now 3 m off the 1 m half width: apart by 0.
    let c = clearance(FRAC_PI_2, (3.0, 0.0), 2.0);
    assert!(c.abs() < 1e-9, "{c}");
    // Centre inside the rectangle.
    let c = clearance(0.3, (0.5, 0.2), 2.0);
    assert!(c < -2.0, "{c}");
    let robot = RobotState::new(0.0, 0.0, 0.0, 0.0);
    let shape = RobotShape::default();
    assert!(collides(&shape, &robot, &Vector2::new(4.4, 0.0), 2.0));
    assert!(!collides(&shape, &robot, &Vector2::new(4.6, 0.0), 2.0));
    // Non-finite input is NaN (never a panic), and never counts as a collision by itself.
    assert!(robot_disc_clearance(&shape, &robot, &Vector2::new(f64::NAN, 0.0), 2.0).is_nan());
}

#[test]
fn a_disc_robot_is_measured_as_a_disc_at_any_heading() {
    let disc = RobotShape::disc(0.3);
    for theta in [0.0, 0.7, FRAC_PI_2] {
        let s = RobotState::new(0.0, 0.0, theta, 0.0);
        // Diagonally, where the square around it would reach 0.42 m.
        let c = Vector2::new(0.5, 0.5);
        let gap = robot_disc_clearance(&disc, &s, &c, 0.1);
        assert!((gap - (0.5_f64.hypot(0.5) - 0.4)).abs() < 1e-12, "{gap}");
        assert!(collides(&disc, &s, &Vector2::new(0.35, 0.0), 0.1));
    }
}
