//! Noise-free obstacle velocity fields.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// An obstacle's noise-free velocity as a function of time, in m/s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Motion {
    /// v = `velocity`.
    Constant {
        /// m/s.
        velocity: [f64; 2],
    },
    /// vᵃ(t) = offsetᵃ + amplitudeᵃ cos(ω t + phaseᵃ), per axis a: circles (equal amplitudes,
    /// phases π/2 apart) and sine waves (a constant offset on one axis).
    Sinusoidal {
        /// Constant part, m/s.
        offset: [f64; 2],
        /// Amplitude, m/s.
        amplitude: [f64; 2],
        /// Angular frequency ω, rad/s.
        frequency: f64,
        /// Phase per axis, rad.
        phase: [f64; 2],
    },
}

impl Motion {
    /// The velocity at time `t` (seconds from the scenario's start).
    pub fn velocity(&self, t: f64) -> Vector2<f64> {
        match self {
            Self::Constant { velocity } => Vector2::new(velocity[0], velocity[1]),
            Self::Sinusoidal {
                offset,
                amplitude,
                frequency,
                phase,
            } => {
                Vector2::from_fn(|a, _| offset[a] + amplitude[a] * (frequency * t + phase[a]).cos())
            }
        }
    }

    /// Checks that every number is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            Self::Constant { velocity } => velocity.iter().all(|v| v.is_finite()),
            Self::Sinusoidal {
                offset,
                amplitude,
                frequency,
                phase,
            } => offset
                .iter()
                .chain(amplitude)
                .chain(phase)
                .chain(std::iter::once(frequency))
                .all(|v| v.is_finite()),
        }
    }
}
