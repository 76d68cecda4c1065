//! Exact distance between the robot (a rectangle or a disc) and an axis-aligned obstacle box.

use nalgebra::Vector2;

use crate::robot::{RobotShape, RobotState};

/// The signed distance between the robot rectangle and an (unrounded) obstacle box, and the unit
/// direction w that realises it, pointing from the box towards the robot.
///
/// Along w, min over the robot of w·z − max over the box of w·z equals `distance`: this is the
/// value of the dual bound of Prop. 5.2 with μ = E-split of w and λ = A-split of −R(θ)ᵀw, so
/// these duals are optimal for the current geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Separation {
    /// Distance when apart; minus the penetration depth when overlapping \[m\].
    pub distance: f64,
    /// Unit separating direction, from the box to the robot.
    pub normal: Vector2<f64>,
}

fn closest_on_segment(p: Vector2<f64>, a: Vector2<f64>, b: Vector2<f64>) -> Vector2<f64> {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 <= f64::MIN_POSITIVE {
        return a;
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    a + ab * t
}

/// Signed distance from `point` to the box [center − half, center + half], and its gradient in
/// `point`: from the box's nearest point to `point`; inside the box, out through the face with
/// the least penetration.
pub(crate) fn point_separation(
    point: Vector2<f64>,
    center: Vector2<f64>,
    half: Vector2<f64>,
) -> Separation {
    let d = point - center;
    let outside = d - d.zip_zip_map(&(-half), &half, |v, lo, hi| v.clamp(lo, hi));
    let norm = outside.norm();
    if norm > 0.0 {
        return Separation {
            distance: norm,
            normal: outside / norm,
        };
    }
    let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
    let (depth_x, depth_y) = (half.x - d.x.abs(), half.y - d.y.abs());
    if depth_x <= depth_y {
        Separation {
            distance: -depth_x,
            normal: Vector2::new(sign(d.x), 0.0),
        }
    } else {
        Separation {
            distance: -depth_y,
            normal: Vector2::new(0.0, sign(d.y)),
        }
    }
}

/// Separation of the robot at `state` from the box [center − half, center + half].
pub(crate) fn separation(
    shape: &RobotShape,
    state: &RobotState,
    center: &Vector2<f64>,
    half: &Vector2<f64>,
) -> Separation {
    if shape.disc {
        // Growing the centre by the radius lowers every support value by it.
        let at_centre = point_separation(state.position(), *center, *half);
        return Separation {
            distance: at_centre.distance - shape.half_length,
            ..at_centre
        };
    }
    let robot = shape.corners(state);
    let boxc = [
        Vector2::new(center.x - half.x, center.y - half.y),
        Vector2::new(center.x + half.x, center.y - half.y),
        Vector2::new(center.x + half.x, center.y + half.y),
        Vector2::new(center.x - half.x, center.y + half.y),
    ];
    let (sin, cos) = state.theta.sin_cos();
    // Face normals of both polygons are the only candidate axes for the penetration depth of two
    // convex polygons (their Minkowski difference has no other face normals).
    let axes = [
        Vector2::new(cos, sin),
        Vector2::new(-sin, cos),
        Vector2::new(1.0, 0.0),
        Vector2::new(0.0, 1.0),
    ];
    let mut best = Separation {
        distance: f64::NEG_INFINITY,
        normal: Vector2::new(1.0, 0.0),
    };
    for axis in axes {
        for n in [axis, -axis] {
            let rmin = robot.iter().map(|z| n.dot(z)).fold(f64::INFINITY, f64::min);
            let bmax = boxc
                .iter()
                .map(|z| n.dot(z))
                .fold(f64::NEG_INFINITY, f64::max);
            let gap = rmin - bmax;
            if gap > best.distance {
                best = Separation {
                    distance: gap,
                    normal: n,
                };
            }
        }
    }
    if best.distance <= 0.0 {
        return best;
    }
    // Apart: the closest pair is a vertex of one polygon and a point on an edge of the other.
    let mut dist2 = f64::INFINITY;
    let mut dir = best.normal;
    for k in 0..4 {
        let (b0, b1) = (boxc[k], boxc[(k + 1) % 4]);
        let (r0, r1) = (robot[k], robot[(k + 1) % 4]);
        for z in robot {
            let d = z - closest_on_segment(z, b0, b1);
            if d.norm_squared() < dist2 {
                dist2 = d.norm_squared();
                dir = d;
            }
        }
        for z in boxc {
            let d = closest_on_segment(z, r0, r1) - z;
            if d.norm_squared() < dist2 {
                dist2 = d.norm_squared();
                dir = d;
            }
        }
    }
    let distance = dist2.sqrt();
    if distance > 0.0 {
        Separation {
            distance,
            normal: dir / distance,
        }
    } else {
        best
    }
}

/// Exact signed distance between the robot (rectangle or disc) at `state` and the obstacle box
/// [center − half_width, center + half_width] grown by `radius` (a rounded box) \[m\].
///
/// Positive when apart, negative (minus the penetration depth) when overlapping. Growing a convex
/// set by a disc adds its radius to every support value, so the result is the box's signed distance
/// minus the radius, also when overlapping.
///
/// ```
/// use leapo_core::{planner::box_clearance, robot::{RobotShape, RobotState}};
/// use nalgebra::Vector2;
///
/// // The default 5 m x 2 m robot at the origin, heading along x: its front is at x = 2.5.
/// let shape = RobotShape::default();
/// let state = RobotState::new(0.0, 0.0, 0.0, 0.0);
/// let half_width = Vector2::new(0.5, 0.5);
/// let ahead = box_clearance(&shape, &state, &Vector2::new(6.0, 0.0), &half_width, 0.5);
/// assert!((ahead - 2.5).abs() < 1e-9); // 6 − 0.5 − 0.5 − 2.5
/// let overlapping = box_clearance(&shape, &state, &Vector2::new(2.5, 0.0), &half_width, 0.0);
/// assert!((overlapping + 0.5).abs() < 1e-9);
/// ```
pub fn box_clearance(
    shape: &RobotShape,
    state: &RobotState,
    center: &Vector2<f64>,
    half_width: &Vector2<f64>,
    radius: f64,
) -> f64 {
    separation(shape, state, center, half_width).distance - radius
}
