//! The robot's footprint: a rectangle about its reference point, as a polytope, or a disc.

use nalgebra::{Matrix4x2, Rotation2, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use super::{RobotError, RobotState};
use crate::InvalidSetting;

/// The robot's footprint, the polytope P = {z : A z <= b} of (2) in the body frame with
/// A = [1 0; −1 0; 0 1; 0 −1] and b = (half_length, half_length, half_width, half_width),
/// placed in the world as M(s) = R(θ) P + p (3).
///
/// A disc robot ([`Self::disc`]) is the disc of radius `half_length` inscribed in that square:
/// the planner keeps it at its distance from every box, a convex function of its position alone
/// (see [`crate::planner::PlannerConfig::exact_obstacles`]), rather than the square's.
///
/// `Default` is the paper's 5 m x 2 m rectangle, b = (2.5, 2.5, 1, 1), centred on p.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotShape {
    /// Half of the length along the body x axis \[m\], > 0 (a disc's radius).
    pub half_length: f64,
    /// Half of the width along the body y axis \[m\], > 0 (a disc's radius).
    pub half_width: f64,
    /// Whether the footprint is the disc of radius `half_length` = `half_width` (default
    /// false: the rectangle).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub disc: bool,
}

impl Default for RobotShape {
    fn default() -> Self {
        Self {
            half_length: 2.5,
            half_width: 1.0,
            disc: false,
        }
    }
}

impl RobotShape {
    /// The disc of radius `radius`.
    ///
    /// ```
    /// use leapo_core::robot::RobotShape;
    /// let crowdnav = RobotShape::disc(0.3);
    /// assert!(crowdnav.validate().is_ok());
    /// assert_eq!(crowdnav.bounding_radius(), 0.3);
    /// let square = RobotShape { disc: false, ..crowdnav };
    /// assert!((square.bounding_radius() - 0.3 * 2f64.sqrt()).abs() < 1e-12);
    /// ```
    pub fn disc(radius: f64) -> Self {
        Self {
            half_length: radius,
            half_width: radius,
            disc: true,
        }
    }

    /// The radius of the smallest disc about p that holds the footprint \[m\]: a disc's radius,
    /// a rectangle's half diagonal.
    pub fn bounding_radius(&self) -> f64 {
        if self.disc {
            self.half_length
        } else {
            self.half_length.hypot(self.half_width)
        }
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// [`RobotError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), RobotError> {
        for (field, value) in [
            ("half_length", self.half_length),
            ("half_width", self.half_width),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(InvalidSetting::new(field, value, "must be finite and > 0").into());
            }
        }
        if self.disc && self.half_width != self.half_length {
            return Err(InvalidSetting::new(
                "half_width",
                self.half_width,
                "must equal half_length (the radius) for a disc",
            )
            .into());
        }
        Ok(())
    }

    /// The facet normals A of (2) (also the obstacle box's E).
    pub fn facet_normals() -> Matrix4x2<f64> {
        Matrix4x2::new(1.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, -1.0)
    }

    /// The facet offsets b of (2).
    pub fn facet_offsets(&self) -> Vector4<f64> {
        Vector4::new(
            self.half_length,
            self.half_length,
            self.half_width,
            self.half_width,
        )
    }

    /// The footprint's outline in the world at `state`, counter-clockwise, for drawing: a
    /// rectangle's [`corners`](Self::corners); a disc's circle as a regular polygon of
    /// [`DISC_OUTLINE_POINTS`](Self::DISC_OUTLINE_POINTS) vertices on it, the first straight
    /// ahead.
    ///
    /// ```
    /// use leapo_core::robot::{RobotShape, RobotState};
    /// let at = RobotState::new(1.0, 2.0, 0.5, 0.0);
    /// let outline = RobotShape::disc(0.3).outline(&at);
    /// assert_eq!(outline.len(), RobotShape::DISC_OUTLINE_POINTS);
    /// assert!(outline.iter().all(|p| ((p - at.position()).norm() - 0.3).abs() < 1e-12));
    /// assert_eq!(RobotShape::default().outline(&at).len(), 4);
    /// ```
    pub fn outline(&self, state: &RobotState) -> Vec<Vector2<f64>> {
        if !self.disc {
            return self.corners(state).to_vec();
        }
        let n = Self::DISC_OUTLINE_POINTS;
        (0..n)
            .map(|k| {
                let a = state.theta + std::f64::consts::TAU * k as f64 / n as f64;
                state.position() + self.half_length * Vector2::new(a.cos(), a.sin())
            })
            .collect()
    }

    /// Vertices of a disc's [`outline`](Self::outline).
    pub const DISC_OUTLINE_POINTS: usize = 32;

    /// The corners of the rectangle in the world at `state`, counter-clockwise starting
    /// rear-right (a disc's: of the square around it).
    pub fn corners(&self, state: &RobotState) -> [Vector2<f64>; 4] {
        let r = Rotation2::new(state.theta);
        let p = state.position();
        let (l, w) = (self.half_length, self.half_width);
        [
            p + r * Vector2::new(-l, -w),
            p + r * Vector2::new(l, -w),
            p + r * Vector2::new(l, w),
            p + r * Vector2::new(-l, w),
        ]
    }
}
