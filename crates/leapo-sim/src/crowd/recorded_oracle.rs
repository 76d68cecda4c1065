//! The oracle among recorded people: it reads each person's future from the recording, so the
//! episodes it runs are the ceiling of any predictor (what is left is the planner's and the
//! task's).

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{ObservationWindow, Prediction, Predictor, PredictorError},
};
use nalgebra::Vector2;

use super::RecordedTrack;

/// Predicts a recorded person's positions p̄_i = p(t + iτ) from their track, with zero
/// variance (the boxes are the person's disc); past the track's end, the last recorded position.
#[derive(Debug, Clone)]
pub struct RecordedOracle {
    track: RecordedTrack,
    step: f64,
    clock: f64,
    horizon: usize,
    dt: f64,
    window: ObservationWindow,
}

impl RecordedOracle {
    /// The oracle of `track` (frames `step` seconds apart), whose recording time is `clock`
    /// plus the observations' times; H = `horizon` steps of `dt` seconds.
    pub fn new(track: RecordedTrack, step: f64, clock: f64, horizon: usize, dt: f64) -> Self {
        Self {
            track,
            step,
            clock,
            horizon,
            dt,
            window: ObservationWindow::new(dt, 1),
        }
    }
}

impl Predictor for RecordedOracle {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t, p) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let end = self.track.end(self.step);
        let times: Vec<f64> = (1..=self.horizon).map(|i| t + i as f64 * self.dt).collect();
        let mean = times
            .iter()
            .map(|&ti| {
                self.track
                    .position_at((self.clock + ti).min(end), self.step)
                    .unwrap_or(p)
            })
            .collect();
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
