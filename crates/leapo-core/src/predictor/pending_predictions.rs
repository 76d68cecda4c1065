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
}

impl PendingPredictions {
    pub(crate) fn new(dt: f64, horizon: usize) -> Self {
        Self {
            dt,
            horizon,
            pending: VecDeque::with_capacity(horizon + 1),
        }
    }

    /// Keeps a prediction made at `time`.
    pub(crate) fn push(&mut self, time: f64, mean: Vec<Vector2<f64>>) {
        self.pending.push_back((time, mean));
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
        let over = (self.horizon as f64 + 0.5) * self.dt;
        self.pending.retain(|(made, _)| time - made < over);
    }

    pub(crate) fn clear(&mut self) {
        self.pending.clear();
    }
}
