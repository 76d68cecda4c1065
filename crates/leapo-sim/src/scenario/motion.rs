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
    /// Piecewise-constant velocity (a sudden turn): `velocities[0]` until `switch_times[0]`,
    /// `velocities[k]` on [`switch_times[k−1]`, `switch_times[k]`), the last one after the last
    /// switch. Needs one more velocity than switch times, and increasing switch times.
    PiecewiseConstant {
        /// Times of the switches, s, increasing.
        switch_times: Vec<f64>,
        /// Velocities, m/s: one more than `switch_times`.
        velocities: Vec<[f64; 2]>,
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
            Self::PiecewiseConstant {
                switch_times,
                velocities,
            } => {
                let k = switch_times.iter().take_while(|&&s| t >= s).count();
                velocities
                    .get(k)
                    .or(velocities.last())
                    .map_or_else(Vector2::zeros, |v| Vector2::new(v[0], v[1]))
            }
        }
    }

    /// Why the motion cannot be simulated, naming the sub-field (relative to the motion), or
    /// `None` when it is valid.
    pub fn invalid(&self) -> Option<(&'static str, &'static str)> {
        if !self.is_finite() {
            return Some((self.first_non_finite(), "must be finite"));
        }
        if let Self::PiecewiseConstant {
            switch_times,
            velocities,
        } = self
        {
            if velocities.len() != switch_times.len() + 1 {
                return Some((
                    "velocities",
                    "must have exactly one more entry than switch_times",
                ));
            }
            if switch_times.windows(2).any(|w| w[1] <= w[0]) {
                return Some(("switch_times", "must be increasing"));
            }
        }
        None
    }

    fn first_non_finite(&self) -> &'static str {
        let fin = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Self::Constant { .. } => "velocity",
            Self::Sinusoidal {
                offset,
                amplitude,
                frequency,
                ..
            } => {
                if !fin(offset) {
                    "offset"
                } else if !fin(amplitude) {
                    "amplitude"
                } else if !frequency.is_finite() {
                    "frequency"
                } else {
                    "phase"
                }
            }
            Self::PiecewiseConstant { switch_times, .. } => {
                if !fin(switch_times) {
                    "switch_times"
                } else {
                    "velocities"
                }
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
            Self::PiecewiseConstant {
                switch_times,
                velocities,
            } => switch_times
                .iter()
                .chain(velocities.iter().flatten())
                .all(|v| v.is_finite()),
        }
    }
}
