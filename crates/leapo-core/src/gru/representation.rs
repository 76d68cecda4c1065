//! How displacements are presented to the network, and how its outputs are read back.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// The coordinates the GRU reads and predicts in. All are divided by the scale s (metres per
/// step), so the network sees numbers of order 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Representation {
    /// z / s, x and y as observed.
    Cartesian,
    /// z / s rotated by −φ, φ the direction of the mean of the last 5 displacements: a turning
    /// obstacle presents the same picture at every update, so warm-started training accumulates
    /// instead of chasing ever new directions (on raw noisy data this halved the rollout error
    /// against `Cartesian`).
    HeadingFrame,
    /// (‖z_k‖ / s, (∠z_k − ∠z_{k−1}) / 0.1 rad): speed and turn per step, invariant to where
    /// and which way the obstacle moves. With the residual output the untrained network predicts
    /// constant speed and turn rate, and training learns how they change.
    SpeedTurn,
}

/// Turn per step that reads as 1 to the network.
const TURN_SCALE: f64 = 0.1;

/// Largest normalised output magnitude read back; a last guard so that even a badly trained
/// network never yields an infinite or NaN prediction.
const OUTPUT_LIMIT: f64 = 1e3;

/// Number of latest displacements whose mean sets the heading φ of [`Representation::HeadingFrame`].
const HEADING_STEPS: usize = 5;

/// A representation fixed for one window: its scale and, for the heading frame, its rotation.
pub(crate) struct Encoding {
    representation: Representation,
    scale: f64,
    cos: f64,
    sin: f64,
}

fn guard(v: f64) -> f64 {
    if v.is_finite() {
        v.clamp(-OUTPUT_LIMIT, OUTPUT_LIMIT)
    } else {
        0.0
    }
}

fn wrap(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (angle + PI).rem_euclid(TAU) - PI
}

impl Encoding {
    pub(crate) fn new(representation: Representation, window: &[Vector2<f64>], scale: f64) -> Self {
        let heading = if representation == Representation::HeadingFrame {
            let recent = &window[window.len().saturating_sub(HEADING_STEPS)..];
            let mean: Vector2<f64> = recent.iter().sum();
            // atan2(0, 0) = 0: no motion, no rotation.
            mean.y.atan2(mean.x)
        } else {
            0.0
        };
        let (sin, cos) = heading.sin_cos();
        Self {
            representation,
            scale,
            cos,
            sin,
        }
    }

    /// The network's inputs for the sequence `z`, into `out` (cleared first).
    pub(crate) fn encode_into(&self, z: &[Vector2<f64>], out: &mut Vec<Vector2<f64>>) {
        out.clear();
        match self.representation {
            Representation::Cartesian | Representation::HeadingFrame => {
                out.extend(z.iter().map(|z| {
                    Vector2::new(
                        self.cos * z.x + self.sin * z.y,
                        self.cos * z.y - self.sin * z.x,
                    ) / self.scale
                }))
            }
            Representation::SpeedTurn => {
                // Below a hundredth of the scale the direction is noise: no turn is read there.
                let moving = |z: &Vector2<f64>| z.norm() > 0.01 * self.scale;
                out.extend((0..z.len()).map(|k| {
                    let turn = match k.checked_sub(1) {
                        Some(j) if moving(&z[k]) && moving(&z[j]) => {
                            wrap(z[k].y.atan2(z[k].x) - z[j].y.atan2(z[j].x)) / TURN_SCALE
                        }
                        _ => 0.0,
                    };
                    Vector2::new(z[k].norm() / self.scale, turn)
                }))
            }
        }
    }

    /// The displacement after `previous` that the network's output `y` stands for, in metres per
    /// step; non-finite outputs read as 0 and the rest are clamped, so no NaN escapes.
    pub(crate) fn decode_next(&self, previous: &Vector2<f64>, y: &Vector2<f64>) -> Vector2<f64> {
        let (a, b) = (guard(y.x), guard(y.y));
        match self.representation {
            Representation::Cartesian | Representation::HeadingFrame => {
                Vector2::new(self.cos * a - self.sin * b, self.sin * a + self.cos * b) * self.scale
            }
            Representation::SpeedTurn => {
                let heading = previous.y.atan2(previous.x) + b * TURN_SCALE;
                Vector2::new(heading.cos(), heading.sin()) * (a.max(0.0) * self.scale)
            }
        }
    }
}
