//! Exact GP regression on scalar time: the marginal likelihood, its gradient and the posterior.

use nalgebra::{DMatrix, DVector};

use super::{
    GpError, GpHyperparameters,
    conditioning::{Conditioning, FittedMean},
    dense_cholesky::forward_solve,
};
use crate::dot_product::dot;

/// The prior mean of the GP at the training times.
#[derive(Debug, Clone, Copy)]
pub enum PriorMean<'a> {
    /// A constant, fitted to the data by generalised least squares and profiled out of the
    /// likelihood; it is also the prior mean at test times.
    FittedConstant,
    /// A straight line a + b (t − t_last), fitted and profiled out the same way (a constant with
    /// fewer than 2 points): follows a trend, so the posterior does not lag behind it at the
    /// latest data.
    FittedLinear,
    /// Given values at the training times (for example the GRU's one-step predictions); the caller
    /// adds its own prior mean at test times to [`GpPosterior::mean`].
    Given(&'a [f64]),
}

/// NLL = ½ rᵀK⁻¹r + ½ log det K + n/2 log 2π and its gradient in (log σ_f², log ℓ, log σ²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NllEvaluation {
    /// The negative log marginal likelihood.
    pub nll: f64,
    /// ∂NLL/∂(log σ_f², log ℓ, log σ²).
    pub gradient: [f64; 3],
}

/// A GP conditioned on data: the posterior of the latent function at any test times.
#[derive(Debug, Clone)]
pub struct GpPosterior {
    hyperparameters: GpHyperparameters,
    times: Vec<f64>,
    /// The Cholesky factor L of K_tt + σ²I, by rows with stride n.
    lower: Vec<f64>,
    /// r = z − m(t) at the training times, m the fitted or given prior mean.
    residual: Vec<f64>,
    alpha: Vec<f64>,
    fitted_mean: FittedMean,
    nll: f64,
    jitter: f64,
}

/// The largest |value| of a time, target or prior-mean value the GP accepts (10¹⁰⁰): beyond it,
/// squares and products in the likelihood overflow.
pub const MAX_ABS_DATA: f64 = 1e100;

pub(crate) fn check_data(
    times: &[f64],
    targets: &[f64],
    prior: PriorMean<'_>,
) -> Result<(), GpError> {
    if times.len() != targets.len() {
        return Err(GpError::InvalidData {
            reason: format!("{} times but {} targets", times.len(), targets.len()),
        });
    }
    if let PriorMean::Given(m) = prior
        && m.len() != targets.len()
    {
        return Err(GpError::InvalidData {
            reason: format!(
                "{} prior-mean values for {} targets",
                m.len(),
                targets.len()
            ),
        });
    }
    let given = match prior {
        PriorMean::Given(m) => m,
        PriorMean::FittedConstant | PriorMean::FittedLinear => &[],
    };
    for (name, values) in [("time", times), ("target", targets), ("prior mean", given)] {
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(GpError::InvalidData {
                reason: format!("{name} {i} is not finite ({})", values[i]),
            });
        }
        if let Some(i) = values.iter().position(|v| v.abs() > MAX_ABS_DATA) {
            return Err(GpError::InvalidData {
                reason: format!(
                    "{name} {i} ({}) is beyond ±{MAX_ABS_DATA:e}, the largest magnitude the GP accepts",
                    values[i]
                ),
            });
        }
    }
    Ok(())
}

/// The negative log marginal likelihood and its analytic gradient.
///
/// With a fitted prior mean the mean's coefficients are profiled out, so the gradient is that of
/// the profile likelihood (exact, by the envelope theorem).
///
/// # Errors
/// [`GpError::InvalidSetting`] for hyperparameters that are not finite and > 0;
/// [`GpError::InvalidData`] for mismatched lengths, non-finite values or values beyond
/// [`MAX_ABS_DATA`]; [`GpError::NotPositiveDefinite`] if even jitter cannot factor the
/// covariance; [`GpError::NotFinite`] if the result overflows.
pub fn negative_log_marginal_likelihood(
    times: &[f64],
    targets: &[f64],
    prior: PriorMean<'_>,
    hyperparameters: &GpHyperparameters,
) -> Result<NllEvaluation, GpError> {
    hyperparameters.validate("hyperparameters")?;
    check_data(times, targets, prior)?;
    let mut c = Conditioning::default();
    let nll = c.evaluate(times, targets, prior, hyperparameters)?;
    let gradient = c.gradient();
    if !gradient.iter().all(|g| g.is_finite()) {
        return Err(GpError::NotFinite {
            quantity: "gradient of the negative log likelihood",
        });
    }
    Ok(NllEvaluation { nll, gradient })
}

impl GpPosterior {
    /// Conditions the GP with `hyperparameters` on `(times, targets)`.
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] for non-positive hyperparameters, otherwise as
    /// [`negative_log_marginal_likelihood`].
    pub fn new(
        times: &[f64],
        targets: &[f64],
        prior: PriorMean<'_>,
        hyperparameters: GpHyperparameters,
    ) -> Result<Self, GpError> {
        hyperparameters.validate("hyperparameters")?;
        check_data(times, targets, prior)?;
        let mut c = Conditioning::default();
        c.evaluate(times, targets, prior, &hyperparameters)?;
        let mut posterior = Self::prior(hyperparameters);
        posterior.assign(&c, times, hyperparameters);
        Ok(posterior)
    }

    /// The posterior with no data: the prior.
    pub(crate) fn prior(hyperparameters: GpHyperparameters) -> Self {
        Self {
            hyperparameters,
            times: Vec::new(),
            lower: Vec::new(),
            residual: Vec::new(),
            alpha: Vec::new(),
            fitted_mean: FittedMean::default(),
            nll: 0.0,
            jitter: 0.0,
        }
    }

    /// Becomes the posterior that `c` (conditioned on data at `times` with `hyperparameters`)
    /// describes, reusing its own buffers.
    pub(crate) fn assign(
        &mut self,
        c: &Conditioning,
        times: &[f64],
        hyperparameters: GpHyperparameters,
    ) {
        self.hyperparameters = hyperparameters;
        self.times.clear();
        self.times.extend_from_slice(times);
        self.lower.clear();
        self.lower
            .extend_from_slice(&c.lower()[..times.len() * times.len()]);
        self.residual.clear();
        self.residual.extend_from_slice(c.residual());
        self.alpha.clear();
        self.alpha.extend_from_slice(c.alpha());
        self.fitted_mean = c.fitted_mean();
        self.nll = c.nll();
        self.jitter = c.jitter();
    }

    /// The hyperparameters it was conditioned with.
    pub fn hyperparameters(&self) -> &GpHyperparameters {
        &self.hyperparameters
    }

    /// The negative log marginal likelihood of the data.
    pub fn nll(&self) -> f64 {
        self.nll
    }

    /// Diagonal jitter that the Cholesky factorisation needed (0 when none).
    pub fn jitter(&self) -> f64 {
        self.jitter
    }

    /// Number of training points.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether it holds no data (the posterior is the prior).
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The fitted part of the prior mean at time `t` (0 with [`PriorMean::Given`]).
    pub fn fitted_mean(&self, t: f64) -> f64 {
        self.fitted_mean.at(t)
    }

    /// Posterior mean (8) at `test_times`: m(h) + K_htᵀ(K_tt + σ²I)⁻¹ r, m the fitted prior mean.
    pub fn mean(&self, test_times: &[f64]) -> DVector<f64> {
        let mut mean = DVector::zeros(test_times.len());
        self.mean_into(test_times, mean.as_mut_slice());
        mean
    }

    /// [`Self::mean`] written into `out` (as long as `test_times`).
    pub(crate) fn mean_into(&self, test_times: &[f64], out: &mut [f64]) {
        let k = self.hyperparameters.kernel();
        for (m, &h) in out.iter_mut().zip(test_times) {
            let cross: f64 = self
                .times
                .iter()
                .zip(&self.alpha)
                .map(|(&t, a)| k.eval(t, h) * a)
                .sum();
            *m = cross + self.fitted_mean.at(h);
        }
    }

    /// [`Self::mean`] at the training times, into `out`, in O(n): there K_tt α = r − (σ² + jitter) α,
    /// as (K_tt + (σ² + jitter) I) α = r, so no kernel value is needed.
    pub(crate) fn mean_at_training_times_into(&self, out: &mut [f64]) {
        let diagonal = self.hyperparameters.noise_variance + self.jitter;
        for (((m, &t), r), a) in out
            .iter_mut()
            .zip(&self.times)
            .zip(&self.residual)
            .zip(&self.alpha)
        {
            *m = self.fitted_mean.at(t) + (r - diagonal * a);
        }
    }

    /// Posterior variance (9) of the latent function at `test_times` (no noise), clamped at 0.
    pub fn variance(&self, test_times: &[f64]) -> DVector<f64> {
        let prior = self.hyperparameters.signal_variance;
        let mut v = Vec::new();
        self.whitened_cross_covariance(test_times, &mut v);
        let n = self.times.len();
        DVector::from_fn(test_times.len(), |j, _| {
            let column = &v[j * n..(j + 1) * n];
            (prior - dot(column, column)).max(0.0)
        })
    }

    /// Joint posterior covariance K_hh − K_htᵀ(K_tt + σ²I)⁻¹K_th of the latent function, symmetric.
    pub fn covariance(&self, test_times: &[f64]) -> DMatrix<f64> {
        let m = test_times.len();
        let mut c = DMatrix::zeros(m, m);
        self.covariance_into(test_times, &mut Vec::new(), c.as_mut_slice());
        c
    }

    /// [`Self::covariance`] written into `out` (m×m, m = `test_times.len()`), with `whitened` as
    /// scratch for L⁻¹K_th.
    pub(crate) fn covariance_into(
        &self,
        test_times: &[f64],
        whitened: &mut Vec<f64>,
        out: &mut [f64],
    ) {
        let k = self.hyperparameters.kernel();
        self.whitened_cross_covariance(test_times, whitened);
        let (n, m) = (self.times.len(), test_times.len());
        // vᵢᵀvⱼ is computed once per pair, so the result is exactly symmetric; the diagonal is
        // kept non-negative whatever the rounding.
        for i in 0..m {
            let vi = &whitened[i * n..(i + 1) * n];
            for j in 0..=i {
                let vj = &whitened[j * n..(j + 1) * n];
                let c = k.eval(test_times[i], test_times[j]) - dot(vi, vj);
                let c = if i == j { c.max(0.0) } else { c };
                out[i * m + j] = c;
                out[j * m + i] = c;
            }
        }
    }

    /// L⁻¹K_th by columns (one per test time) into `v`, L the Cholesky factor of K_tt + σ²I.
    fn whitened_cross_covariance(&self, test_times: &[f64], v: &mut Vec<f64>) {
        let k = self.hyperparameters.kernel();
        v.clear();
        for &h in test_times {
            let start = v.len();
            v.extend(self.times.iter().map(|&t| k.eval(t, h)));
            forward_solve(&self.lower, &mut v[start..]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_at_training_times_is_the_mean_there() {
        let times: Vec<f64> = (0..40)
            .map(|i| 0.1 * i as f64 + 0.01 * (i % 3) as f64)
            .collect();
        let targets: Vec<f64> = times
            .iter()
            .enumerate()
            .map(|(i, t)| 3.0 * (1.3 * t).sin() + 0.4 * ((7 * i) % 5) as f64)
            .collect();
        let given: Vec<f64> = times.iter().map(|t| 0.5 * t).collect();
        for h in [(2.0, 0.7, 0.3), (25.0, 1.0, 1.0), (1e3, 3.0, 1e-4)] {
            let h = GpHyperparameters {
                signal_variance: h.0,
                length_scale: h.1,
                noise_variance: h.2,
            };
            for prior in [
                PriorMean::FittedConstant,
                PriorMean::FittedLinear,
                PriorMean::Given(&given),
            ] {
                let p = GpPosterior::new(&times, &targets, prior, h).unwrap();
                let expected = p.mean(&times);
                let mut got = vec![0.0; times.len()];
                p.mean_at_training_times_into(&mut got);
                // Both forms are exact up to the rounding of α, which K_tt amplifies: allow a
                // few ulps of Σ_j |k_ij α_j|.
                let alpha = p.alpha.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
                let tolerance =
                    64.0 * f64::EPSILON * times.len() as f64 * h.signal_variance * alpha + 1e-12;
                for (g, e) in got.iter().zip(expected.iter()) {
                    assert!((g - e).abs() <= tolerance, "{h:?}: {g} vs {e}");
                }
            }
        }
    }
}
