//! Where the robot is going, for a stack that has a goal or a global path rather than the
//! reference r_1..r_N.

use nalgebra::Vector2;

use super::RuntimeError;

/// A goal, optionally reached along a path: [`Navigator::step_to_goal`](super::Navigator::step_to_goal)
/// builds the reference r_1..r_N from it every period and values the plan's end by its
/// cost-to-go towards a look-ahead point on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// The goal \[m\].
    pub position: Vector2<f64>,
    /// The speed along the way \[m/s\], > 0: r_i lies p_i τ x speed along the way from the
    /// robot (p_i τ: step i's time).
    pub speed: f64,
    /// Way points before the goal \[m\] (empty: straight to the goal). The way is the polyline
    /// through them and the goal, entered at its point nearest the robot.
    pub path: Vec<Vector2<f64>>,
}

impl Goal {
    /// Straight to `position` at `speed`.
    pub fn new(position: Vector2<f64>, speed: f64) -> Self {
        Self {
            position,
            speed,
            path: Vec::new(),
        }
    }

    /// Checks the fields.
    ///
    /// # Errors
    /// [`RuntimeError::InvalidGoal`] naming the first bad field.
    ///
    /// ```
    /// use leapo_core::runtime::{Goal, RuntimeError};
    /// use nalgebra::Vector2;
    ///
    /// assert!(Goal::new(Vector2::new(10.0, 0.0), 1.2).validate().is_ok());
    /// let stopped = Goal::new(Vector2::new(10.0, 0.0), 0.0);
    /// let Err(RuntimeError::InvalidGoal { what, .. }) = stopped.validate() else { panic!() };
    /// assert_eq!(what, "speed");
    /// ```
    pub fn validate(&self) -> Result<(), RuntimeError> {
        let invalid = |what: String, value| RuntimeError::InvalidGoal { what, value };
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return Err(invalid("speed".into(), self.speed));
        }
        let points = self.path.iter().chain(std::iter::once(&self.position));
        for (k, p) in points.enumerate() {
            let name = |axis| {
                if k == self.path.len() {
                    format!("position.{axis}")
                } else {
                    format!("path[{k}].{axis}")
                }
            };
            for (axis, value) in [("x", p.x), ("y", p.y)] {
                if !value.is_finite() || value.abs() > super::MAX_COORDINATE {
                    return Err(invalid(name(axis), value));
                }
            }
        }
        Ok(())
    }

    /// The points at distances `distances` along the way from the point nearest `robot`
    /// (capped at the goal), the way starting at `robot` when there is no path.
    pub(crate) fn points_along(
        &self,
        robot: Vector2<f64>,
        distances: impl Iterator<Item = f64>,
    ) -> Vec<Vector2<f64>> {
        let mut way: Vec<Vector2<f64>> = Vec::with_capacity(self.path.len() + 2);
        way.extend(&self.path);
        way.push(self.position);
        // Enter the way at its point nearest the robot (the first of equals).
        let (mut segment, mut entry) = (0, way[0]);
        if way.len() == 1 {
            way.insert(0, robot);
            entry = robot;
        } else {
            let mut best = f64::INFINITY;
            for k in 0..way.len() - 1 {
                let (a, b) = (way[k], way[k + 1]);
                let ab = b - a;
                let t = if ab.norm_squared() > 0.0 {
                    ((robot - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let p = a + ab * t;
                let d = (robot - p).norm();
                if d < best {
                    (best, segment, entry) = (d, k, p);
                }
            }
        }
        let mut out = Vec::new();
        for s in distances {
            // Walk s metres from the entry along the way.
            let (mut k, mut at, mut left) = (segment, entry, s);
            loop {
                if k + 1 >= way.len() {
                    out.push(self.position);
                    break;
                }
                let next = way[k + 1];
                let length = (next - at).norm();
                if left <= length {
                    let dir = if length > 0.0 {
                        (next - at) / length
                    } else {
                        Vector2::zeros()
                    };
                    out.push(at + dir * left);
                    break;
                }
                left -= length;
                at = next;
                k += 1;
            }
        }
        out
    }
}
