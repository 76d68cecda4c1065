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
    /// The variance of step i is the model's, times the mean of the obstacle's last `window`
    /// normalised squared misses (miss² / claimed variance, per axis) of realised i-step
    /// predictions when that mean exceeds 1, once there are 5 of them; a step without enough
    /// yet borrows the nearest nearer step's factor. A model whose misses agree with its
    /// variance keeps its boxes; one that misses by more than it claims (a sudden turn, a
    /// mean that has not learned the motion yet) is widened by the ratio.
    MissRatio {
        /// Misses kept per horizon step (25 when not given).
        #[serde(default = "default_miss_window")]
        window: usize,
    },
}

impl Calibration {
    /// The misses kept per step, for the calibrations that keep them.
    pub(crate) fn window(&self) -> Option<usize> {
        match *self {
            Self::Model => None,
            Self::MissFloor { window } | Self::MissRatio { window } => Some(window),
        }
    }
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

/// Squared misses per horizon step and axis, most recent last, and the same normalised by the
/// variance the model claimed for them.
#[derive(Debug, Clone)]
pub(crate) struct MissStatistics {
    window: usize,
    squared: Vec<VecDeque<Vector2<f64>>>,
    normalised: Vec<VecDeque<Vector2<f64>>>,
}

impl MissStatistics {
    pub(crate) fn new(horizon: usize, window: usize) -> Self {
        Self {
            window,
            squared: vec![VecDeque::with_capacity(window + 1); horizon],
            normalised: vec![VecDeque::with_capacity(window + 1); horizon],
        }
    }

    /// Records the miss of a step-`i` (1-based) prediction, and its normalised square when the
    /// model's claimed variance of it is known and positive.
    pub(crate) fn record(&mut self, i: usize, miss: Vector2<f64>, claimed: Option<Vector2<f64>>) {
        let squared = miss.component_mul(&miss);
        let window = self.window;
        let keep = |buffer: &mut VecDeque<Vector2<f64>>, value| {
            buffer.push_back(value);
            if buffer.len() > window {
                buffer.pop_front();
            }
        };
        keep(&mut self.squared[i - 1], squared);
        if let Some(v) = claimed
            && v.x > 0.0
            && v.y > 0.0
        {
            keep(&mut self.normalised[i - 1], squared.component_div(&v));
        }
    }

    /// The model's variances of steps 1..H multiplied, in place, by the
    /// [`Calibration::MissRatio`] factor.
    pub(crate) fn scale(&self, variance: &mut [Vector2<f64>]) {
        for i in (1..=variance.len()).rev() {
            let factor = (1..=i).rev().find_map(|j| {
                let buffer = &self.normalised[j - 1];
                (buffer.len() >= MIN_MISSES)
                    .then(|| buffer.iter().sum::<Vector2<f64>>() / buffer.len() as f64)
            });
            if let Some(f) = factor {
                variance[i - 1] = Vector2::from_fn(|a, _| variance[i - 1][a] * f[a].max(1.0));
            }
        }
    }

    /// Applies `calibration` to the model's variances of steps 1..H.
    pub(crate) fn apply(&self, calibration: &Calibration, variance: &mut [Vector2<f64>]) {
        match calibration {
            Calibration::Model => {}
            Calibration::MissFloor { .. } => self.floor(variance),
            Calibration::MissRatio { .. } => self.scale(variance),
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
        self.squared
            .iter_mut()
            .chain(&mut self.normalised)
            .for_each(VecDeque::clear);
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
            m.record(1, Vector2::new(3.0, 0.5), None);
        }
        let f = floored(&m);
        // Step 1: its own mean squared miss on x (9 > 1); y keeps the larger model variance.
        assert_eq!(f[0], Vector2::new(9.0, 1.0));
        // Steps 2 and 3 borrow step 1's ratio 9 / 1 on x.
        assert_eq!(f[1], Vector2::new(18.0, 2.0));
        assert_eq!(f[2], Vector2::new(36.0, 4.0));
        // The window forgets old misses.
        for _ in 0..10 {
            m.record(1, Vector2::zeros(), None);
        }
        assert_eq!(floored(&m), model);
    }

    #[test]
    fn ratio_widens_only_a_model_that_misses_by_more_than_it_claims() {
        let model = [Vector2::new(1.0, 4.0), Vector2::new(2.0, 8.0)];
        let scaled = |m: &MissStatistics| {
            let mut v = model;
            m.scale(&mut v);
            v
        };
        let mut m = MissStatistics::new(2, 10);
        // No misses yet: the model.
        assert_eq!(scaled(&m), model);
        // Step 1 misses by 2 m on x with a claimed variance of 1 (ratio 4), and by 1 m on y
        // with a claimed 4 (ratio 1/4: a model that claims more than it misses keeps its box).
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(2.0, 1.0), Some(Vector2::new(1.0, 4.0)));
        }
        let v = scaled(&m);
        assert_eq!(v[0], Vector2::new(4.0, 4.0));
        // Step 2 has no misses yet and borrows step 1's factor.
        assert_eq!(v[1], Vector2::new(8.0, 8.0));
        // A miss without a claimed variance counts for the floor, not for the ratio.
        let mut unclaimed = MissStatistics::new(2, 10);
        for _ in 0..MIN_MISSES {
            unclaimed.record(1, Vector2::new(2.0, 1.0), None);
        }
        assert_eq!(scaled(&unclaimed), model);
        m.clear();
        assert_eq!(scaled(&m), model);
    }
}
