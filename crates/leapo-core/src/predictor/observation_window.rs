//! The data an obstacle predictor keeps since detection.

use nalgebra::Vector2;

use super::PredictorError;
use crate::InvalidSetting;

/// The largest |x| or |y| of an observed position \[m\] (10⁹ m, far beyond any map): beyond it,
/// displacements and their squares lose precision or overflow, and predictions would not be finite.
pub const MAX_ABS_POSITION: f64 = 1e9;

/// Checks one observation against the previous one's time: [`PredictorError::NonFiniteTime`],
/// [`PredictorError::NonFinitePosition`], [`PredictorError::PositionOutOfRange`] or
/// [`PredictorError::NonIncreasingTime`].
pub(crate) fn check_observation(
    time: f64,
    position: Vector2<f64>,
    previous: Option<f64>,
) -> Result<(), PredictorError> {
    if !time.is_finite() {
        return Err(PredictorError::NonFiniteTime { time });
    }
    if !(position.x.is_finite() && position.y.is_finite()) {
        return Err(PredictorError::NonFinitePosition {
            x: position.x,
            y: position.y,
        });
    }
    if position.x.abs() > MAX_ABS_POSITION || position.y.abs() > MAX_ABS_POSITION {
        return Err(PredictorError::PositionOutOfRange {
            x: position.x,
            y: position.y,
            limit: MAX_ABS_POSITION,
        });
    }
    match previous {
        Some(previous) if time <= previous => {
            Err(PredictorError::NonIncreasingTime { previous, time })
        }
        _ => Ok(()),
    }
}

/// The obstacle's displacements since detection, capped at a window of the most recent ones.
///
/// A displacement z_τ = p_{τ'} − p_τ is stored with the time τ of its start, rescaled to one
/// nominal step τ_s (z · τ_s / (τ' − τ)), so that an observation that arrives late or a missed one
/// does not read as a jump in speed.
#[derive(Debug, Clone)]
pub struct ObservationWindow {
    dt: f64,
    capacity: usize,
    last: Option<(f64, Vector2<f64>)>,
    times: Vec<f64>,
    displacements: Vec<Vector2<f64>>,
    observations: usize,
}

impl ObservationWindow {
    /// An empty window of at most `capacity` displacements, nominal step `dt`.
    pub fn new(dt: f64, capacity: usize) -> Self {
        Self {
            dt,
            capacity,
            last: None,
            times: Vec::with_capacity(capacity + 1),
            displacements: Vec::with_capacity(capacity + 1),
            observations: 0,
        }
    }

    /// Adds an observation.
    ///
    /// # Errors
    /// [`PredictorError::NonFinitePosition`], [`PredictorError::PositionOutOfRange`] (beyond
    /// [`MAX_ABS_POSITION`]), [`PredictorError::NonFiniteTime`],
    /// [`PredictorError::NonIncreasingTime`], [`PredictorError::UnrepresentableDisplacement`],
    /// or [`PredictorError::InvalidSetting`] for a window made with a `dt` that is not finite
    /// and > 0; the window is unchanged then.
    ///
    /// ```
    /// use leapo_core::predictor::{ObservationWindow, PredictorError};
    /// use nalgebra::Vector2;
    ///
    /// let mut window = ObservationWindow::new(0.1, 2);
    /// window.push(0.0, Vector2::new(0.0, 0.0))?;
    /// // A late observation (0.2 s after the last) is rescaled to one 0.1 s step.
    /// window.push(0.2, Vector2::new(0.4, 0.0))?;
    /// assert!((window.displacements()[0].x - 0.2).abs() < 1e-12);
    /// assert!(matches!(
    ///     window.push(0.1, Vector2::new(0.5, 0.0)),
    ///     Err(PredictorError::NonIncreasingTime { .. })
    /// ));
    /// assert_eq!(window.observations(), 2);
    /// # Ok::<(), PredictorError>(())
    /// ```
    pub fn push(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(InvalidSetting::new("dt", self.dt, "must be finite and > 0").into());
        }
        check_observation(time, position, self.last.map(|(t0, _)| t0))?;
        if let Some((t0, p0)) = self.last {
            let displacement = (position - p0) * (self.dt / (time - t0));
            if !(displacement.x.is_finite() && displacement.y.is_finite()) {
                return Err(PredictorError::UnrepresentableDisplacement { previous: t0, time });
            }
            self.times.push(t0);
            self.displacements.push(displacement);
            if self.times.len() > self.capacity {
                self.times.remove(0);
                self.displacements.remove(0);
            }
        }
        self.last = Some((time, position));
        self.observations += 1;
        Ok(())
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.last = None;
        self.times.clear();
        self.displacements.clear();
        self.observations = 0;
    }

    /// Positions observed since the last clear.
    pub fn observations(&self) -> usize {
        self.observations
    }

    /// The latest observation (time, position).
    pub fn last(&self) -> Option<(f64, Vector2<f64>)> {
        self.last
    }

    /// Start times of the stored displacements, oldest first.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The stored displacements per nominal step, oldest first.
    pub fn displacements(&self) -> &[Vector2<f64>] {
        &self.displacements
    }

    /// The nominal step τ_s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
}
