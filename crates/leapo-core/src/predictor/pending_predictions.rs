//! Predictions waiting for the truth: how a predictor learns from its own misses.

use std::collections::VecDeque;

use nalgebra::Vector2;

/// The predictions of the last H periods, each scored step by step as the positions it predicted
/// are observed.
#[derive(Debug, Clone)]
pub(crate) struct PendingPredictions {
    dt: f64,
    horizon: usize,
    /// (time made, mean of steps 1..H), oldest first.
    pending: VecDeque<(f64, Vec<Vector2<f64>>)>,
    /// Buffers of predictions that are over, for the next ones.
    spare: Vec<Vec<Vector2<f64>>>,
}

impl PendingPredictions {
    pub(crate) fn new(dt: f64, horizon: usize) -> Self {
        Self {
            dt,
            horizon,
            pending: VecDeque::with_capacity(horizon + 1),
            spare: Vec::with_capacity(horizon + 1),
        }
    }

    /// Keeps (a copy of) a prediction made at `time`.
    pub(crate) fn push(&mut self, time: f64, mean: &[Vector2<f64>]) {
        let mut kept = self.spare.pop().unwrap_or_default();
        kept.clear();
        kept.extend_from_slice(mean);
        self.pending.push_back((time, kept));
    }

    /// Scores every kept prediction that predicted `time` (within a quarter step):
    /// `score(i, miss)` for its step i (1-based). Drops predictions that are over.
    pub(crate) fn realize(
        &mut self,
        time: f64,
        position: Vector2<f64>,
        mut score: impl FnMut(usize, Vector2<f64>),
    ) {
        for (made, mean) in &self.pending {
            let steps = (time - made) / self.dt;
            let i = steps.round();
            if (steps - i).abs() < 0.25 && i >= 1.0 && i <= self.horizon as f64 {
                let i = i as usize;
                score(i, position - mean[i - 1]);
            }
        }
        // Observation times increase, so the predictions that are over are the oldest.
        let over = (self.horizon as f64 + 0.5) * self.dt;
        while let Some((made, _)) = self.pending.front()
            && time - made >= over
        {
            if let Some((_, mean)) = self.pending.pop_front() {
                self.spare.push(mean);
            }
        }
    }

    pub(crate) fn clear(&mut self) {
        self.spare
            .extend(self.pending.drain(..).map(|(_, mean)| mean));
    }
}
