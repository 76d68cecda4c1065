//! Online calibration of the boxes from the predictor's own misses.

use std::collections::VecDeque;

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// How the γ-boxes are sized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Calibration {
    /// d_i = Φ⁻¹((1 + √γ_i)/2) √v_i exactly as Prop. 5.1, trusting the model's variance.
    Model,
    /// The variance of step i is at least the mean squared miss (per axis) of the obstacle's
    /// last `window` realised i-step predictions, once there are 5 of them; a step without
    /// enough yet borrows the nearest nearer step's ratio of misses to model variance. It only
    /// ever widens the boxes: a model that has been missing by more than it claimed is not
    /// trusted until its misses shrink.
    MissFloor {
        /// Misses kept per horizon step (25 when not given).
        #[serde(default = "default_miss_window")]
        window: usize,
    },
}

fn default_miss_window() -> usize {
    25
}

impl Default for Calibration {
    /// `MissFloor { window: 25 }`: the model variance alone under-covers, most of all soon after
    /// a detection and when the GRU takes over (README, coverage table).
    fn default() -> Self {
        Self::MissFloor {
            window: default_miss_window(),
        }
    }
}

/// Misses needed before a step's statistics are used.
pub(crate) const MIN_MISSES: usize = 5;

/// Squared misses per horizon step and axis, most recent last.
#[derive(Debug, Clone)]
pub(crate) struct MissStatistics {
    window: usize,
    squared: Vec<VecDeque<Vector2<f64>>>,
}

impl MissStatistics {
    pub(crate) fn new(horizon: usize, window: usize) -> Self {
        Self {
            window,
            squared: vec![VecDeque::with_capacity(window + 1); horizon],
        }
    }

    /// Records the miss of a step-`i` (1-based) prediction.
    pub(crate) fn record(&mut self, i: usize, miss: Vector2<f64>) {
        let buffer = &mut self.squared[i - 1];
        buffer.push_back(miss.component_mul(&miss));
        if buffer.len() > self.window {
            buffer.pop_front();
        }
    }

    /// The mean squared miss of step `i`, once it has [`MIN_MISSES`].
    pub(crate) fn mean_squared(&self, i: usize) -> Option<Vector2<f64>> {
        let buffer = &self.squared[i - 1];
        (buffer.len() >= MIN_MISSES)
            .then(|| buffer.iter().sum::<Vector2<f64>>() / buffer.len() as f64)
    }

    /// Misses kept for step `i`.
    pub(crate) fn count(&self, i: usize) -> usize {
        self.squared[i - 1].len()
    }

    /// The model's variances of steps 1..H raised, in place, to the [`Calibration::MissFloor`]
    /// floor.
    pub(crate) fn floor(&self, variance: &mut [Vector2<f64>]) {
        // Step i reads the model variance of steps j <= i, so going down leaves those unraised.
        for i in (1..=variance.len()).rev() {
            let nearest = (1..=i)
                .rev()
                .find_map(|j| self.mean_squared(j).map(|m| (j, m)));
            let Some((j, misses)) = nearest else {
                continue;
            };
            let (vi, vj) = (variance[i - 1], variance[j - 1]);
            variance[i - 1] = Vector2::from_fn(|a, _| {
                let floor = if j == i || vj[a] <= 0.0 {
                    misses[a]
                } else {
                    misses[a] * vi[a] / vj[a]
                };
                vi[a].max(floor)
            });
        }
    }

    pub(crate) fn clear(&mut self) {
        self.squared.iter_mut().for_each(VecDeque::clear);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_uses_own_misses_then_borrows_then_trusts_the_model() {
        let mut m = MissStatistics::new(3, 10);
        let model = [
            Vector2::new(1.0, 1.0),
            Vector2::new(2.0, 2.0),
            Vector2::new(4.0, 4.0),
        ];
        let floored = |m: &MissStatistics| {
            let mut v = model;
            m.floor(&mut v);
            v
        };
        // No misses yet: the model.
        assert_eq!(floored(&m), model);
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(3.0, 0.5));
        }
        let f = floored(&m);
        // Step 1: its own mean squared miss on x (9 > 1); y keeps the larger model variance.
        assert_eq!(f[0], Vector2::new(9.0, 1.0));
        // Steps 2 and 3 borrow step 1's ratio 9 / 1 on x.
        assert_eq!(f[1], Vector2::new(18.0, 2.0));
        assert_eq!(f[2], Vector2::new(36.0, 4.0));
        // The window forgets old misses.
        for _ in 0..10 {
            m.record(1, Vector2::zeros());
        }
        assert_eq!(floored(&m), model);
    }
}
