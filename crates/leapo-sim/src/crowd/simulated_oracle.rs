//! The oracle among ORCA people: each period the episode rolls a copy of the crowd forward
//! ([`super::OrcaCrowd::futures`]) and every person's oracle reads its own future from there.

use std::{
    collections::BTreeMap,
    sync::{Arc, RwLock},
};

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{ObservationWindow, Prediction, Predictor, PredictorError},
};
use nalgebra::Vector2;

use crate::SimPredictor;

/// Every present person's positions at iτ from now, i = 1..=H, by id.
pub type SharedFutures = Arc<RwLock<BTreeMap<usize, Vec<Vector2<f64>>>>>;

/// Predicts a simulated person's positions from the shared futures, with zero variance (the
/// boxes are the person's disc); a person without a future holds their last position.
#[derive(Debug, Clone)]
pub struct SimulatedOracle {
    id: usize,
    futures: SharedFutures,
    horizon: usize,
    dt: f64,
    window: ObservationWindow,
}

impl SimulatedOracle {
    /// The oracle of person `id`, reading `futures`; H = `horizon` steps of `dt` seconds.
    pub fn new(id: usize, futures: SharedFutures, horizon: usize, dt: f64) -> Self {
        Self {
            id,
            futures,
            horizon,
            dt,
            window: ObservationWindow::new(dt, 1),
        }
    }
}

impl Predictor for SimulatedOracle {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t, p) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let times: Vec<f64> = (1..=self.horizon).map(|i| t + i as f64 * self.dt).collect();
        let futures = self
            .futures
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let mean = match futures.get(&self.id) {
            Some(f) if f.len() == self.horizon => f.clone(),
            _ => vec![p; self.horizon],
        };
        let variance = vec![Vector2::zeros(); self.horizon];
        // With zero variance every γ gives the same (empty) inflation.
        Prediction::new(times, mean, variance, &ConfidenceSchedule::Constant(0.95))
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

impl SimPredictor for SimulatedOracle {}
