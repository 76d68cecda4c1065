//! Predictions waiting for the truth: how a predictor learns from its own misses.

use std::collections::VecDeque;

use nalgebra::Vector2;

/// The predictions of the last H periods, each scored step by step as the positions it predicted
/// are observed.
#[derive(Debug, Clone)]
pub(crate) struct PendingPredictions {
    dt: f64,
    horizon: usize,
    /// (time made, mean of steps 1..H, the model's variance of them or nothing), oldest first.
    pending: VecDeque<(f64, Kept)>,
    /// Buffers of predictions that are over, for the next ones.
    spare: Vec<Kept>,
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

    /// Keeps (a copy of) a prediction made at `time`, with the variance its model claimed for
    /// it (empty when there is none).
    pub(crate) fn push(&mut self, time: f64, mean: &[Vector2<f64>], variance: &[Vector2<f64>]) {
        let mut kept = self.spare.pop().unwrap_or_default();
        kept.mean.clear();
        kept.mean.extend_from_slice(mean);
        kept.variance.clear();
        kept.variance.extend_from_slice(variance);
        self.pending.push_back((time, kept));
    }

    /// Scores every kept prediction that predicted `time` (within a quarter step):
    /// `score(i, miss, claimed variance)` for its step i (1-based). Drops predictions that are
    /// over.
    pub(crate) fn realize(
        &mut self,
        time: f64,
        position: Vector2<f64>,
        mut score: impl FnMut(usize, Vector2<f64>, Option<Vector2<f64>>),
    ) {
        for (made, kept) in &self.pending {
            let steps = (time - made) / self.dt;
            let i = steps.round();
            if (steps - i).abs() < 0.25 && i >= 1.0 && i <= self.horizon as f64 {
                let i = i as usize;
                score(
                    i,
                    position - kept.mean[i - 1],
                    kept.variance.get(i - 1).copied(),
                );
            }
        }
        // Observation times increase, so the predictions that are over are the oldest.
        let over = (self.horizon as f64 + 0.5) * self.dt;
        while let Some((made, _)) = self.pending.front()
            && time - made >= over
        {
            if let Some((_, kept)) = self.pending.pop_front() {
                self.spare.push(kept);
            }
        }
    }

    pub(crate) fn clear(&mut self) {
        self.spare
            .extend(self.pending.drain(..).map(|(_, kept)| kept));
    }
}

/// One kept prediction's buffers.
#[derive(Debug, Clone, Default)]
struct Kept {
    mean: Vec<Vector2<f64>>,
    variance: Vec<Vector2<f64>>,
}
