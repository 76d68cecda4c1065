//! Predictors that know an obstacle's future, the floor any learned one is held to: [`Oracle`]
//! reads a [`KnownFuture`] from the latest observation on; [`OraclePredictor`] is the
//! scenario's, from the true velocity field and noise.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{ObservationWindow, Prediction, Predictor, PredictorError},
};
use nalgebra::Vector2;

use crate::scenario::ObstacleSpec;

/// The means p̄_1..p̄_H of an obstacle's position and their per-axis variances.
pub type Moments = (Vec<Vector2<f64>>, Vec<Vector2<f64>>);

/// An obstacle's known future.
pub trait KnownFuture: std::fmt::Debug + Clone + Send {
    /// The obstacle's position at `times` (t + iτ, i = 1..=H, τ = `dt`) from its latest
    /// observation `last` = (t, p_t).
    fn predict_from(&self, last: (f64, Vector2<f64>), dt: f64, times: &[f64]) -> Moments;
}

/// A predictor that reads an obstacle's future from `F`: H steps of τ from the latest
/// observation, boxes at γ.
#[derive(Debug, Clone)]
pub struct Oracle<F> {
    future: F,
    horizon: usize,
    dt: f64,
    confidence: ConfidenceSchedule,
    window: ObservationWindow,
}

impl<F: KnownFuture> Oracle<F> {
    /// The oracle of `future`, H = `horizon` steps of `dt` seconds, boxes at `confidence`.
    pub fn with_future(future: F, horizon: usize, dt: f64, confidence: ConfidenceSchedule) -> Self {
        Self {
            future,
            horizon,
            dt,
            confidence,
            window: ObservationWindow::new(dt, 1),
        }
    }
}

impl<F: KnownFuture> Predictor for Oracle<F> {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let last = self.window.last().ok_or(PredictorError::NoObservations)?;
        let times: Vec<f64> = (1..=self.horizon)
            .map(|i| last.0 + i as f64 * self.dt)
            .collect();
        let (mean, variance) = self.future.predict_from(last, self.dt, &times);
        Prediction::new(times, mean, variance, &self.confidence)
    }

    fn reset(&mut self) {
        self.window.clear();
    }

    fn n_observations(&self) -> usize {
        self.window.observations()
    }

    fn horizon(&self) -> usize {
        self.horizon
    }
}

/// p̄_i = p_t + τ Σ_{k<i} v(t + kτ) with the true velocity field, and the true variance i τ² σ².
///
/// With the scenario's noise this is the exact predictive distribution, so its boxes hold the
/// truth with probability γ: a check on the coverage measure itself.
pub type OraclePredictor = Oracle<ObstacleSpec>;

impl Oracle<ObstacleSpec> {
    /// An oracle for the obstacle `spec`, with steps of `dt` seconds.
    pub fn new(
        spec: ObstacleSpec,
        horizon: usize,
        dt: f64,
        confidence: ConfidenceSchedule,
    ) -> Self {
        Self::with_future(spec, horizon, dt, confidence)
    }
}

impl KnownFuture for ObstacleSpec {
    fn predict_from(
        &self,
        (time, mut position): (f64, Vector2<f64>),
        dt: f64,
        times: &[f64],
    ) -> Moments {
        let step_variance = (dt * self.noise_std).powi(2);
        let mut mean = Vec::with_capacity(times.len());
        let mut variance = Vec::with_capacity(times.len());
        for i in 0..times.len() {
            position += self.motion.velocity(time + i as f64 * dt) * dt;
            mean.push(position);
            variance.push(Vector2::repeat((i + 1) as f64 * step_variance));
        }
        (mean, variance)
    }
}
