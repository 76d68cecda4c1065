//! The Adam optimiser with global gradient-norm clipping.

use super::error::GruError;
use crate::InvalidSetting;

/// Exponential decay rate β1 of the first-moment estimate.
const BETA1: f64 = 0.9;
/// Exponential decay rate β2 of the second-moment estimate.
const BETA2: f64 = 0.999;
/// ε added to √v̂ to avoid division by zero.
const EPSILON: f64 = 1e-8;

/// Adam (Kingma & Ba 2015) with β1 = 0.9, β2 = 0.999, ε = 1e-8, on a flat
/// parameter vector. Before each step the gradient g is scaled to norm
/// `gradient_clip` if ‖g‖ is larger. The moments and step count persist
/// across calls, so training on successive data windows warm-starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Adam {
    learning_rate: f64,
    gradient_clip: f64,
    m: Vec<f64>,
    v: Vec<f64>,
    steps: u64,
}

impl Adam {
    /// An optimiser for `num_params` parameters with step size
    /// `learning_rate` and clipping norm `gradient_clip` (`f64::INFINITY`
    /// disables clipping).
    ///
    /// Fails with [`GruError::InvalidSetting`] unless `learning_rate` is
    /// finite and positive and `gradient_clip` is positive.
    pub fn new(
        num_params: usize,
        learning_rate: f64,
        gradient_clip: f64,
    ) -> Result<Self, GruError> {
        if !(learning_rate.is_finite() && learning_rate > 0.0) {
            return Err(InvalidSetting::new(
                "learning_rate",
                learning_rate,
                "must be finite and positive",
            )
            .into());
        }
        if gradient_clip.is_nan() || gradient_clip <= 0.0 {
            return Err(InvalidSetting::new(
                "gradient_clip",
                gradient_clip,
                "must be positive (infinity disables clipping)",
            )
            .into());
        }
        Ok(Self {
            learning_rate,
            gradient_clip,
            m: vec![0.0; num_params],
            v: vec![0.0; num_params],
            steps: 0,
        })
    }

    /// The step size.
    pub fn learning_rate(&self) -> f64 {
        self.learning_rate
    }

    /// Number of steps taken since creation or the last [`reset`](Self::reset).
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Forgets the moments and the step count (as after divergence).
    pub fn reset(&mut self) {
        self.m.fill(0.0);
        self.v.fill(0.0);
        self.steps = 0;
    }

    /// One Adam step: clips `grad` in place, then with t the new step count
    /// m ← β1 m + (1 − β1) g, v ← β2 v + (1 − β2) g², and
    /// θ ← θ − lr · m̂ / (√v̂ + ε), where m̂ = m / (1 − β1ᵗ), v̂ = v / (1 − β2ᵗ).
    /// Returns ‖g‖ before clipping.
    ///
    /// Fails with [`GruError::LengthMismatch`] if `params` or `grad` is not
    /// as long as the optimiser's state. The caller should not pass a
    /// non-finite gradient: it would poison the moments.
    pub fn step(&mut self, params: &mut [f64], grad: &mut [f64]) -> Result<f64, GruError> {
        for (what, len) in [("params", params.len()), ("grad", grad.len())] {
            if len != self.m.len() {
                return Err(GruError::LengthMismatch {
                    what,
                    expected: self.m.len(),
                    actual: len,
                });
            }
        }
        let norm = grad.iter().map(|g| g * g).sum::<f64>().sqrt();
        if norm > self.gradient_clip {
            let scale = self.gradient_clip / norm;
            grad.iter_mut().for_each(|g| *g *= scale);
        }
        self.steps += 1;
        // powi takes i32; beyond that the corrections are 1 anyway.
        let t = i32::try_from(self.steps).unwrap_or(i32::MAX);
        let step_size = self.learning_rate / (1.0 - BETA1.powi(t));
        let v_correction = 1.0 / (1.0 - BETA2.powi(t));
        for (((p, g), m), v) in params
            .iter_mut()
            .zip(grad.iter())
            .zip(&mut self.m)
            .zip(&mut self.v)
        {
            *m = BETA1 * *m + (1.0 - BETA1) * g;
            *v = BETA2 * *v + (1.0 - BETA2) * g * g;
            *p -= step_size * *m / ((*v * v_correction).sqrt() + EPSILON);
        }
        Ok(norm)
    }
}
