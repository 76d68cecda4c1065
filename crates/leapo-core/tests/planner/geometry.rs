//! Tests of the robot-box clearance against sampling and on overlap.

use leapo_core::{
    planner::box_clearance,
    robot::{RobotShape, RobotState},
};

use nalgebra::Vector2;
use proptest::prelude::*;

/// Brute-force distance between the sampled boundaries of the rectangle and the box (an upper
/// bound on the true distance that converges to it).
fn sampled_distance(shape: &RobotShape, s: &RobotState, c: Vector2<f64>, d: Vector2<f64>) -> f64 {
    let rc = shape.corners(s);
    let bc = [
        Vector2::new(c.x - d.x, c.y - d.y),
        Vector2::new(c.x + d.x, c.y - d.y),
        Vector2::new(c.x + d.x, c.y + d.y),
        Vector2::new(c.x - d.x, c.y + d.y),
    ];
    let n = 400;
    let pts = |poly: &[Vector2<f64>; 4]| -> Vec<Vector2<f64>> {
        (0..4)
            .flat_map(|k| {
                let (a, b) = (poly[k], poly[(k + 1) % 4]);
                (0..n).map(move |t| a + (b - a) * (t as f64 / n as f64))
            })
            .collect()
    };
    let (pr, pb) = (pts(&rc), pts(&bc));
    pr.iter()
        .flat_map(|a| pb.iter().map(move |b| (a - b).norm()))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn overlap_gives_minus_penetration_minus_radius() {
    let shape = RobotShape::default();
    let s = RobotState::new(0.0, 0.0, 0.0, 0.0);
    // Box edge 0.3 m inside the robot's front face: depth 0.3 along x.
    let c = box_clearance(
        &shape,
        &s,
        &Vector2::new(2.7, 0.0),
        &Vector2::new(0.5, 0.5),
        2.0,
    );
    assert!((c - (-0.3 - 2.0)).abs() < 1e-12, "{c}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn separated_distance_matches_sampling(
        theta in -3.2f64..3.2,
        cx in -12.0f64..12.0,
        cy in -12.0f64..12.0,
        dx in 0.0f64..1.5,
        dy in 0.0f64..1.5,
    ) {
        let shape = RobotShape::default();
        let s = RobotState::new(0.0, 0.0, theta, 0.0);
        let (c, d) = (Vector2::new(cx, cy), Vector2::new(dx, dy));
        let exact = box_clearance(&shape, &s, &c, &d, 0.0);
        prop_assume!(exact > 0.05);
        let sampled = sampled_distance(&shape, &s, c, d);
        prop_assert!(exact <= sampled + 1e-9);
        prop_assert!(sampled - exact < 0.02, "exact {} sampled {}", exact, sampled);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
    /// A disc robot's clearance is its centre's sampled distance to the box less its radius,
    /// whatever its heading, and never below the square around it.
    #[test]
    fn a_disc_is_its_centres_distance_less_its_radius(
        theta in -3.2f64..3.2,
        cx in -3.0f64..3.0,
        cy in -3.0f64..3.0,
        dx in 0.0f64..1.0,
        dy in 0.0f64..1.0,
    ) {
        let disc = RobotShape::disc(0.3);
        let square = RobotShape { disc: false, ..disc };
        let s = RobotState::new(0.0, 0.0, theta, 0.0);
        let (c, d) = (Vector2::new(cx, cy), Vector2::new(dx, dy));
        let exact = box_clearance(&disc, &s, &c, &d, 0.2);
        // The centre's distance to the box, sampled on a fine grid of the box.
        let n = 200;
        let sampled = (0..=n)
            .flat_map(|i| (0..=n).map(move |j| (i, j)))
            .map(|(i, j)| {
                let y = c + Vector2::new(
                    d.x * (2.0 * i as f64 / n as f64 - 1.0),
                    d.y * (2.0 * j as f64 / n as f64 - 1.0),
                );
                y.norm()
            })
            .fold(f64::INFINITY, f64::min);
        let inside = (c.x.abs() <= d.x) && (c.y.abs() <= d.y);
        if inside {
            // Minus the penetration: the nearer face's distance.
            let depth = (d.x - c.x.abs()).min(d.y - c.y.abs());
            prop_assert!((exact - (-depth - 0.3 - 0.2)).abs() < 1e-12, "{}", exact);
        } else {
            prop_assert!(exact <= sampled - 0.5 + 1e-9);
            prop_assert!(sampled - 0.5 - exact < 0.02, "exact {} sampled {}", exact, sampled);
        }
        prop_assert!(exact >= box_clearance(&square, &s, &c, &d, 0.2) - 1e-12);
    }
}

#[test]
fn a_disc_needs_its_radius_as_half_width() {
    let lopsided = RobotShape {
        half_width: 0.2,
        ..RobotShape::disc(0.3)
    };
    let err = lopsided.validate().unwrap_err().to_string();
    assert!(err.contains("half_width"), "{err}");
}
