//! Constant-velocity baseline whose variance is learned from its own past misses.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::{
    ObservationWindow, Prediction, Predictor, PredictorError, calibration::MissStatistics,
    pending_predictions::PendingPredictions,
};
use crate::{InvalidSetting, chance::ConfidenceSchedule};

/// Settings of [`ConstantVelocityPredictor`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ConstantVelocitySettings {
    /// Horizon H. Default 8. Not a settings-file field: whoever builds the
    /// predictor sets it (a navigator from its planner's H).
    #[serde(skip)]
    pub horizon: usize,
    /// Step τ, seconds. Default 0.1. Not a settings-file field, as `horizon`.
    #[serde(skip)]
    pub dt: f64,
    /// The velocity is the mean of this many latest displacements. Default 1 (the literature's
    /// constant-velocity model).
    pub velocity_window: usize,
    /// Past misses kept per horizon step for the variance. Default 100.
    pub error_window: usize,
    /// Until a step has 5 recorded misses its standard deviation per axis is
    /// `prior_speed_std` · i τ: an unknown speed change of this size. Default 2 m/s.
    pub prior_speed_std: f64,
    /// Smallest standard deviation per axis at step i, as `min_std` · i: data that repeats a
    /// position exactly (a person standing still) would otherwise give zero misses, a zero-size
    /// box and an infinite likelihood. Default 0.01 m.
    pub min_std: f64,
    /// γ_i for the boxes. Default constant 0.95.
    pub confidence: ConfidenceSchedule,
}

impl Default for ConstantVelocitySettings {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            velocity_window: 1,
            error_window: 100,
            prior_speed_std: 2.0,
            min_std: 0.01,
            confidence: ConfidenceSchedule::default(),
        }
    }
}

impl ConstantVelocitySettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] or [`PredictorError::Chance`] naming the bad field.
    pub fn validate(&self) -> Result<(), PredictorError> {
        let bad = |field, value: &dyn std::fmt::Display, reason: &str| {
            Err(InvalidSetting::new(field, value, reason).into())
        };
        if self.horizon == 0 {
            return bad("horizon", &self.horizon, "must be at least 1 step");
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", &self.dt, "must be finite and > 0");
        }
        if self.velocity_window == 0 {
            return bad(
                "velocity_window",
                &self.velocity_window,
                "must be at least 1",
            );
        }
        if self.error_window == 0 {
            return bad("error_window", &self.error_window, "must be at least 1");
        }
        if !(self.prior_speed_std.is_finite() && self.prior_speed_std > 0.0) {
            return bad(
                "prior_speed_std",
                &self.prior_speed_std,
                "must be finite and > 0",
            );
        }
        if !(self.min_std.is_finite() && self.min_std >= 0.0) {
            return bad("min_std", &self.min_std, "must be finite and >= 0");
        }
        self.confidence.validate()?;
        Ok(())
    }
}

/// p̄_i = p_t + i v̂, v̂ the mean of the latest displacements; the variance of step i is the mean
/// squared miss of its own past i-step predictions.
#[derive(Debug, Clone)]
///
/// ```
/// use leapo_core::predictor::{ConstantVelocityPredictor, ConstantVelocitySettings, Predictor};
/// use nalgebra::Vector2;
///
/// let mut cv = ConstantVelocityPredictor::new(ConstantVelocitySettings::default())?;
/// for k in 0..5 {
///     let t = k as f64 * 0.1;
///     cv.observe(t, Vector2::new(1.5 * t, 2.0))?; // 1.5 m/s along x
/// }
/// let prediction = cv.predict()?;
/// assert_eq!(prediction.len(), cv.horizon());
/// // p̄_i = p_t + i v̂ τ: 8 steps of 0.1 s from x = 0.6.
/// assert!((prediction.mean()[7].x - (0.6 + 8.0 * 0.15)).abs() < 1e-9);
/// assert!((prediction.mean()[7].y - 2.0).abs() < 1e-12);
/// # Ok::<(), leapo_core::predictor::PredictorError>(())
/// ```
pub struct ConstantVelocityPredictor {
    settings: ConstantVelocitySettings,
    window: ObservationWindow,
    /// Predictions not yet fully scored.
    pending: PendingPredictions,
    misses: MissStatistics,
}

impl ConstantVelocityPredictor {
    /// A predictor with no data.
    ///
    /// # Errors
    /// As [`ConstantVelocitySettings::validate`].
    pub fn new(settings: ConstantVelocitySettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        Ok(Self {
            window: ObservationWindow::new(settings.dt, settings.velocity_window),
            pending: PendingPredictions::new(settings.dt, settings.horizon),
            misses: MissStatistics::new(settings.horizon, settings.error_window),
            settings,
        })
    }

    fn mean_now(&self) -> Option<Vec<Vector2<f64>>> {
        let (_, p) = self.window.last()?;
        let d = self.window.displacements();
        let velocity = if d.is_empty() {
            Vector2::zeros()
        } else {
            d.iter().sum::<Vector2<f64>>() / d.len() as f64
        };
        Some(
            (1..=self.settings.horizon)
                .map(|i| p + velocity * i as f64)
                .collect(),
        )
    }
}

impl Predictor for ConstantVelocityPredictor {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)?;
        let misses = &mut self.misses;
        self.pending
            .realize(time, position, |i, miss, _| misses.record(i, miss, None));
        if let Some(mean) = self.mean_now() {
            self.pending.push(time, &mean, &[]);
        }
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t, _) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let mean = self.mean_now().ok_or(PredictorError::NoObservations)?;
        let s = &self.settings;
        let variance = (1..=s.horizon)
            .map(|i| {
                let floor = (s.min_std * i as f64).powi(2);
                self.misses
                    .mean_squared(i)
                    .unwrap_or_else(|| {
                        let sd = s.prior_speed_std * i as f64 * s.dt;
                        Vector2::repeat(sd * sd)
                    })
                    .map(|v| v.max(floor))
            })
            .collect();
        let times = (1..=s.horizon).map(|i| t + i as f64 * s.dt).collect();
        Prediction::new(times, mean, variance, &s.confidence)
    }

    fn reset(&mut self) {
        self.window.clear();
        self.pending.clear();
        self.misses.clear();
    }

    fn n_observations(&self) -> usize {
        self.window.observations()
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }
}
