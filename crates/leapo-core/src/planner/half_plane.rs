//! The half-plane that stands in for an (obstacle, step) pair's exact OBCA rows when the
//! obstacle is not among the K that matter (see [`PlannerConfig::exact_obstacles`]).
//!
//! For any unit direction n̄ the robot lies within the disc of radius ρ about its centre p (a
//! rectangle's half diagonal, a disc robot's own radius: [`RobotShape::bounding_radius`]), so
//! every point z of the robot has n̄ᵀz >= n̄ᵀp − ρ, and every point y of
//! the box [c − d, c + d] has n̄ᵀy <= n̄ᵀc + h(n̄), with h(n̄) = |n̄_x| d_x + |n̄_y| d_y its
//! support. The row n̄ᵀ(p − c) >= h(n̄) + ρ + c_r + α therefore separates the robot from the box
//! by c_r + α along n̄, and so by at least c_r + α in distance: the robot is outside the box
//! grown by the obstacle's radius and the margin α, which is the chance constraint of
//! Prop. 5.1 (the box is the γ-box) with the risk margin of (18). This holds whatever n̄ is, so
//! the row is a safe inner approximation of the exact pair, not only near the iterate. The
//! extent is ρ rather than the rectangle's extent along n̄ at the iterate's heading because the
//! subproblem moves the heading freely, and a heading-dependent extent would not bound it.
//!
//! The direction is the gradient of the signed distance from the robot's centre to the box at
//! the iterate (from the box's nearest point to the centre; inside the box, out through the
//! nearest face): the signed distance is convex in p, so the row is its linearisation there,
//! and at the iterate it equals the disc's exact clearance. For a disc robot the row is therefore
//! exact at the iterate, and every pair of a disc robot is a half-plane.
//!
//! [`PlannerConfig::exact_obstacles`]: super::PlannerConfig::exact_obstacles

use nalgebra::Vector2;

use super::geometry::point_separation;
use crate::robot::RobotShape;

/// The row n̄ᵀp − offset >= α of one half-plane pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct HalfPlane {
    /// Unit direction n̄, from the box towards the robot.
    pub normal: Vector2<f64>,
    /// n̄ᵀc + h(n̄) + ρ + c_r \[m\].
    pub offset: f64,
}

impl HalfPlane {
    /// The half-plane of the robot centred at `position` against the box
    /// [center − half, center + half] grown by `radius`.
    pub fn new(
        shape: &RobotShape,
        position: Vector2<f64>,
        center: Vector2<f64>,
        half: Vector2<f64>,
        radius: f64,
    ) -> Self {
        let normal = point_separation(position, center, half).normal;
        let support = normal.x.abs() * half.x + normal.y.abs() * half.y;
        Self {
            normal,
            offset: normal.dot(&center) + support + shape.bounding_radius() + radius,
        }
    }

    /// n̄ᵀp − offset: the clearance the row grants the robot centred at `position` \[m\], at
    /// most its exact clearance.
    pub fn value(&self, position: Vector2<f64>) -> f64 {
        self.normal.dot(&position) - self.offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::box_clearance;
    use crate::robot::RobotState;

    #[test]
    fn the_row_never_grants_more_than_the_exact_clearance() {
        let shape = RobotShape {
            half_length: 0.3,
            half_width: 0.25,
            disc: false,
        };
        let (center, half, radius) = (Vector2::new(0.4, -0.2), Vector2::new(0.3, 0.1), 0.3);
        for k in 0..400 {
            let (a, r) = (0.37 * k as f64, 0.01 * (k % 50) as f64 * 4.0);
            let state = RobotState::new(r * a.cos(), r * a.sin(), 0.11 * k as f64, 0.0);
            let p = state.position();
            let exact = box_clearance(&shape, &state, &center, &half, radius);
            let own = HalfPlane::new(&shape, p, center, half, radius);
            assert!(own.value(p) <= exact + 1e-12, "{} > {exact}", own.value(p));
            // Any other iterate's direction is as safe.
            let other = HalfPlane::new(&shape, Vector2::new(-p.y, p.x), center, half, radius);
            assert!(other.value(p) <= exact + 1e-12);
        }
    }

    #[test]
    fn at_the_iterate_it_is_the_enclosing_disc_clearance() {
        let shape = RobotShape {
            half_length: 0.3,
            half_width: 0.4,
            disc: false,
        };
        let (center, half) = (Vector2::new(0.0, 0.0), Vector2::new(0.5, 0.2));
        let hp = HalfPlane::new(&shape, Vector2::new(2.0, 1.0), center, half, 0.1);
        let disc: f64 = Vector2::new(1.5_f64, 0.8).norm() - 0.5 - 0.1;
        assert!((hp.value(Vector2::new(2.0, 1.0)) - disc).abs() < 1e-12);
        // Inside: out through the nearer face (y), by minus the penetration.
        let inside = HalfPlane::new(&shape, Vector2::new(0.1, 0.15), center, half, 0.1);
        assert_eq!(inside.normal, Vector2::new(0.0, 1.0));
        assert!((inside.value(Vector2::new(0.1, 0.15)) - (-0.05 - 0.5 - 0.1)).abs() < 1e-12);
    }
}
