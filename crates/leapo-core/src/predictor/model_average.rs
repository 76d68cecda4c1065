//! Averaging two predictive models by how well each has predicted the obstacle lately.

use nalgebra::Vector2;

use super::{calibration::MissStatistics, pending_predictions::PendingPredictions};

/// Weights of K models that predict the same obstacle, from their recent realised misses.
///
/// Each model's likelihood is that of its own last `window` realised i-step misses under a
/// zero-mean Gaussian with their mean square as the variance (the profile likelihood, which
/// needs no trust in a model's own variance): L_m = −Σ_i (N_i / 2H) ln MSE_{m,i}. The H steps
/// of one prediction share most of their error, so one prediction counts as one observation,
/// not H. Only predictions that every model made are scored, so the comparison is paired.
/// w_m ∝ exp(L_m); equal weights until every model has misses at some step.
#[derive(Debug, Clone)]
pub(crate) struct ModelAverage {
    horizon: usize,
    models: Vec<(PendingPredictions, MissStatistics)>,
    weights: Vec<f64>,
}

impl ModelAverage {
    pub(crate) fn new(models: usize, dt: f64, horizon: usize, window: usize) -> Self {
        Self {
            horizon,
            models: (0..models)
                .map(|_| {
                    (
                        PendingPredictions::new(dt, horizon),
                        MissStatistics::new(horizon, window),
                    )
                })
                .collect(),
            weights: vec![1.0 / models as f64; models],
        }
    }

    /// Scores the kept predictions of every model against the position observed at `time`.
    pub(crate) fn realize(&mut self, time: f64, position: Vector2<f64>) {
        for (pending, misses) in &mut self.models {
            pending.realize(time, position, |i, miss, _| misses.record(i, miss, None));
        }
    }

    /// Keeps model `model`'s prediction made at `time`.
    pub(crate) fn push(&mut self, model: usize, time: f64, mean: &[Vector2<f64>]) {
        self.models[model].0.push(time, mean, &[]);
    }

    /// The models' weights (summing to 1) from the misses so far.
    pub(crate) fn weights(&mut self) -> &[f64] {
        let h = self.horizon as f64;
        // The log-likelihoods accumulate in the weights' buffer, then become the weights.
        self.weights.iter_mut().for_each(|w| *w = 0.0);
        for i in 1..=self.horizon {
            if self
                .models
                .iter()
                .any(|(_, misses)| misses.mean_squared(i).is_none())
            {
                continue;
            }
            for (l, (_, misses)) in self.weights.iter_mut().zip(&self.models) {
                let Some(mean_squared) = misses.mean_squared(i) else {
                    continue;
                };
                let mse = 0.5 * (mean_squared.x + mean_squared.y);
                // A model that has predicted exactly would get all the weight at once; a floor
                // far below any noise keeps the logarithm finite.
                *l -= misses.count(i) as f64 / (2.0 * h) * mse.max(1e-12).ln();
            }
        }
        let best = self
            .weights
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        self.weights.iter_mut().for_each(|w| *w = (*w - best).exp());
        let total: f64 = self.weights.iter().sum();
        self.weights.iter_mut().for_each(|w| *w /= total);
        &self.weights
    }

    pub(crate) fn clear(&mut self) {
        for (pending, misses) in &mut self.models {
            pending.clear();
            misses.clear();
        }
        let k = self.weights.len() as f64;
        self.weights.iter_mut().for_each(|w| *w = 1.0 / k);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both models predict standing still at the origin; the obstacle is observed at `miss[m]`
    /// from model m's point of view, so model m's misses have that size.
    fn scored(misses: [f64; 2], predictions: usize) -> Vec<f64> {
        let (dt, horizon) = (0.1, 3);
        let mut average = ModelAverage::new(2, dt, horizon, 25);
        for k in 0..predictions {
            let t = k as f64 * dt;
            // The truth is at 0; model m predicted ±misses[m], alternating sign.
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            average.realize(t, Vector2::zeros());
            for (m, miss) in misses.iter().enumerate() {
                average.push(m, t, &[Vector2::new(sign * miss, 0.0); 3]);
            }
        }
        average.weights().to_vec()
    }

    #[test]
    fn equal_weights_until_both_have_misses_then_the_smaller_misses_win() {
        let early = scored([1.0, 0.5], 3);
        assert_eq!(early, vec![0.5, 0.5]);
        let later = scored([1.0, 0.5], 30);
        assert!((later.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(later[1] > 0.99, "{later:?}");
        // Equal misses: equal weights.
        let tied = scored([0.7, 0.7], 30);
        assert!((tied[0] - 0.5).abs() < 1e-12, "{tied:?}");
    }

    #[test]
    fn clear_forgets_the_evidence() {
        let mut average = ModelAverage::new(2, 0.1, 2, 10);
        for k in 0..20 {
            let t = k as f64 * 0.1;
            average.realize(t, Vector2::zeros());
            average.push(0, t, &[Vector2::new(1.0, 1.0); 2]);
            average.push(1, t, &[Vector2::new(0.1, 0.1); 2]);
        }
        assert!(average.weights()[1] > 0.9);
        average.clear();
        assert_eq!(average.weights(), &[0.5, 0.5]);
    }
}
