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
    /// Segments of steady turn rate and linearly ramping speed: from `heading` and `speed` at
    /// t = 0, segment k turns at `turn_rate` for `duration` while the speed ramps linearly
    /// to its `end_speed` (turns either way, speed ramps, stops and starts). After the last
    /// segment the velocity holds.
    Segments {
        /// Heading at t = 0, rad (0 along +x).
        heading: f64,
        /// Speed at t = 0, m/s.
        speed: f64,
        /// The segments, in order.
        segments: Vec<Segment>,
    },
}

/// One part of [`Motion::Segments`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// How long it lasts, s (> 0).
    pub duration: f64,
    /// Turn rate, rad/s (positive turns left).
    pub turn_rate: f64,
    /// The speed at its end, m/s (>= 0), reached by a linear ramp from the previous one's.
    pub end_speed: f64,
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
            Self::Segments {
                heading,
                speed,
                segments,
            } => {
                let (mut heading, mut speed, mut start) = (*heading, *speed, 0.0);
                for segment in segments {
                    let elapsed = t - start;
                    if elapsed < segment.duration {
                        let into = elapsed.max(0.0);
                        let s = speed + (segment.end_speed - speed) * into / segment.duration;
                        let h = heading + segment.turn_rate * into;
                        return Vector2::new(h.cos(), h.sin()) * s;
                    }
                    heading += segment.turn_rate * segment.duration;
                    speed = segment.end_speed;
                    start += segment.duration;
                }
                Vector2::new(heading.cos(), heading.sin()) * speed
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
        if let Self::Segments {
            speed, segments, ..
        } = self
        {
            if *speed < 0.0 {
                return Some(("speed", "must be >= 0"));
            }
            if segments.iter().any(|s| s.duration <= 0.0) {
                return Some(("segments.duration", "must be > 0"));
            }
            if segments.iter().any(|s| s.end_speed < 0.0) {
                return Some(("segments.end_speed", "must be >= 0"));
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
            Self::Segments { heading, speed, .. } => {
                if !heading.is_finite() {
                    "heading"
                } else if !speed.is_finite() {
                    "speed"
                } else {
                    "segments"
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
            Self::Segments {
                heading,
                speed,
                segments,
            } => [*heading, *speed]
                .into_iter()
                .chain(
                    segments
                        .iter()
                        .flat_map(|s| [s.duration, s.turn_rate, s.end_speed]),
                )
                .all(f64::is_finite),
        }
    }
}
