//! A predictor that knows the obstacle's noise-free motion: the floor any learned one is held to.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{ObservationWindow, Prediction, Predictor, PredictorError},
};
use nalgebra::Vector2;

use crate::scenario::ObstacleSpec;

/// p̄_i = p_t + τ Σ_{k<i} v(t + kτ) with the true velocity field, and the true variance i τ² σ².
///
/// With the scenario's noise this is the exact predictive distribution, so its boxes hold the
/// truth with probability γ: a check on the coverage measure itself.
#[derive(Debug, Clone)]
pub struct OraclePredictor {
    spec: ObstacleSpec,
    horizon: usize,
    dt: f64,
    confidence: ConfidenceSchedule,
    window: ObservationWindow,
}

impl OraclePredictor {
    /// An oracle for the obstacle `spec`, with steps of `dt` seconds.
    pub fn new(
        spec: ObstacleSpec,
        horizon: usize,
        dt: f64,
        confidence: ConfidenceSchedule,
    ) -> Self {
        Self {
            spec,
            horizon,
            dt,
            confidence,
            window: ObservationWindow::new(dt, 1),
        }
    }
}

impl Predictor for OraclePredictor {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t, p) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let step_variance = (self.dt * self.spec.noise_std).powi(2);
        let mut mean = Vec::with_capacity(self.horizon);
        let mut variance = Vec::with_capacity(self.horizon);
        let mut position = p;
        for i in 0..self.horizon {
            position += self.spec.motion.velocity(t + i as f64 * self.dt) * self.dt;
            mean.push(position);
            variance.push(Vector2::repeat((i + 1) as f64 * step_variance));
        }
        let times = (1..=self.horizon).map(|i| t + i as f64 * self.dt).collect();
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
