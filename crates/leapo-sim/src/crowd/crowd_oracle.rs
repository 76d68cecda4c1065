//! The oracle among the crowd: it knows each person's future, read from the recording or from
//! a copy of the ORCA crowd rolled forward every period ([`super::OrcaCrowd::futures`]), so the
//! episodes it runs are the ceiling of any predictor (what is left is the planner's and the
//! task's).

use std::{
    collections::BTreeMap,
    sync::{Arc, RwLock},
};

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{ObservationWindow, Prediction, Predictor, PredictorError},
};
use nalgebra::Vector2;

use super::RecordedTrack;

/// Every present ORCA person's positions at iτ from now, i = 1..=H, by id: the episode writes
/// it each period, the oracles read it.
pub type SharedFutures = Arc<RwLock<BTreeMap<usize, Vec<Vector2<f64>>>>>;

/// Where the oracle reads the future.
#[derive(Debug, Clone)]
enum Future {
    /// A recorded track (frames `step` apart), whose recording time is `clock` plus the
    /// observations' times.
    Recorded {
        track: RecordedTrack,
        step: f64,
        clock: f64,
    },
    /// Person `id`'s entry of the shared futures.
    Simulated { id: usize, futures: SharedFutures },
}

/// Predicts a person's positions p̄_i = p(t + iτ) from their future, with zero variance (the
/// boxes are the person's disc); past a track's end, or without a future, the last position.
#[derive(Debug, Clone)]
pub struct CrowdOracle {
    future: Future,
    horizon: usize,
    dt: f64,
    window: ObservationWindow,
}

impl CrowdOracle {
    /// The oracle of `track` (frames `step` seconds apart), whose recording time is `clock`
    /// plus the observations' times; H = `horizon` steps of `dt` seconds.
    pub fn recorded(track: RecordedTrack, step: f64, clock: f64, horizon: usize, dt: f64) -> Self {
        Self::with(Future::Recorded { track, step, clock }, horizon, dt)
    }

    /// The oracle of ORCA person `id`, reading `futures`; H = `horizon` steps of `dt` seconds.
    pub fn simulated(id: usize, futures: SharedFutures, horizon: usize, dt: f64) -> Self {
        Self::with(Future::Simulated { id, futures }, horizon, dt)
    }

    fn with(future: Future, horizon: usize, dt: f64) -> Self {
        Self {
            future,
            horizon,
            dt,
            window: ObservationWindow::new(dt, 1),
        }
    }
}

impl Predictor for CrowdOracle {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t, p) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let times: Vec<f64> = (1..=self.horizon).map(|i| t + i as f64 * self.dt).collect();
        let mean = match &self.future {
            Future::Recorded { track, step, clock } => {
                let end = track.end(*step);
                times
                    .iter()
                    .map(|&ti| track.position_at((clock + ti).min(end), *step).unwrap_or(p))
                    .collect()
            }
            Future::Simulated { id, futures } => {
                let futures = futures
                    .read()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                match futures.get(id) {
                    Some(f) if f.len() == self.horizon => f.clone(),
                    _ => vec![p; self.horizon],
                }
            }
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
