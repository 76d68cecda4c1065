//! Predictions waiting for the truth: how a predictor learns from its own misses.

use std::collections::VecDeque;

use nalgebra::Vector2;

/// Observations at most this many steps apart are interpolated for the steps between them.
const MAX_INTERPOLATED_GAP: f64 = 4.0;

/// The predictions of the last H periods, each scored step by step as the positions it predicted
/// are observed. A step that falls between two observations (observed less often than every
/// step, e.g. every 0.25 s with steps of 0.1 s) is scored against the position interpolated
/// between them, so that every step learns from its misses, not only those that fall on an
/// observation.
#[derive(Debug, Clone)]
pub(crate) struct PendingPredictions {
    dt: f64,
    horizon: usize,
    /// (time made, mean of steps 1..H, the model's variance of them or nothing), oldest first.
    pending: VecDeque<(f64, Kept)>,
    /// Buffers of predictions that are over, for the next ones.
    spare: Vec<Kept>,
    /// The previous observation (time, position).
    previous: Option<(f64, Vector2<f64>)>,
}

impl PendingPredictions {
    pub(crate) fn new(dt: f64, horizon: usize) -> Self {
        Self {
            dt,
            horizon,
            pending: VecDeque::with_capacity(horizon + 1),
            spare: Vec::with_capacity(horizon + 1),
            previous: None,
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

    /// Scores every kept prediction that predicted `time` (within a quarter step), and the
    /// steps that fell between the previous observation and this one (when they are at most
    /// [`MAX_INTERPOLATED_GAP`] steps apart) against the position interpolated between the two:
    /// `score(i, miss, claimed variance)` for its step i (1-based). Drops predictions that are
    /// over.
    pub(crate) fn realize(
        &mut self,
        time: f64,
        position: Vector2<f64>,
        mut score: impl FnMut(usize, Vector2<f64>, Option<Vector2<f64>>),
    ) {
        let tolerance = 0.25 * self.dt;
        let between = self
            .previous
            .filter(|(t, _)| time - t <= MAX_INTERPOLATED_GAP * self.dt);
        for (made, kept) in &self.pending {
            let mut score_step = |i: usize, truth: Vector2<f64>| {
                if let Some(mean) = kept.mean.get(i - 1) {
                    score(i, truth - mean, kept.variance.get(i - 1).copied());
                }
            };
            let steps = (time - made) / self.dt;
            let i = steps.round();
            if (steps - i).abs() < 0.25 && i >= 1.0 && i <= self.horizon as f64 {
                score_step(i as usize, position);
            }
            let Some((t0, p0)) = between else {
                continue;
            };
            // Only the steps between the two observations, not all H.
            let first = ((t0 - made) / self.dt).floor().max(0.0) as usize + 1;
            let last = (((time - made) / self.dt).ceil() as usize).min(self.horizon);
            for i in first..=last {
                let at = made + i as f64 * self.dt;
                if at > t0 + tolerance && at < time - tolerance {
                    score_step(i, p0 + (position - p0) * ((at - t0) / (time - t0)));
                }
            }
        }
        self.previous = Some((time, position));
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
        self.previous = None;
    }
}

/// One kept prediction's buffers.
#[derive(Debug, Clone, Default)]
struct Kept {
    mean: Vec<Vector2<f64>>,
    variance: Vec<Vector2<f64>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The (step, miss along x) scores of a prediction made at 0 of 1 m/s along x, steps of
    /// 0.1 s, while the truth moves at 2 m/s and is observed at `times`.
    fn scores(times: &[f64]) -> Vec<(usize, f64)> {
        let mut pending = PendingPredictions::new(0.1, 8);
        let mut out = Vec::new();
        let truth = |t: f64| Vector2::new(2.0 * t, 0.0);
        pending.realize(0.0, truth(0.0), |_, _, _| {
            unreachable!("nothing is pending")
        });
        let mean: Vec<_> = (1..=8).map(|i| Vector2::new(0.1 * i as f64, 0.0)).collect();
        pending.push(0.0, &mean, &[]);
        for &t in times {
            pending.realize(t, truth(t), |i, miss, _| out.push((i, miss.x)));
        }
        out.sort_by_key(|s| s.0);
        out
    }

    fn close(a: &[(usize, f64)], b: &[(usize, f64)]) -> bool {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| x.0 == y.0 && (x.1 - y.1).abs() < 1e-12)
    }

    #[test]
    fn every_step_is_scored_once_whether_observed_at_it_or_between_observations() {
        // The truth's miss at step i is 0.1 i, observed or interpolated (it moves linearly).
        let want: Vec<_> = (1..=5).map(|i| (i, 0.1 * i as f64)).collect();
        // Every 0.25 s: steps 1-2 and 3-4 between observations, step 5 on one.
        assert!(close(&scores(&[0.25, 0.5]), &want));
        // Every step: each on its own observation.
        assert!(close(&scores(&[0.1, 0.2, 0.3, 0.4, 0.5]), &want));
    }

    #[test]
    fn a_gap_longer_than_four_steps_is_not_interpolated() {
        // Step 5 is observed; steps 1-4 lie in a gap of 5 steps.
        assert!(close(&scores(&[0.5]), &[(5, 0.5)]));
    }
}
