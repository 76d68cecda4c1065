//! The squared-exponential covariance on scalar time.

/// Squared-exponential kernel k(t, t') = σ_f² exp(-(t - t')² / (2ℓ²)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SquaredExponential {
    /// Signal variance σ_f² (the prior variance of the latent function).
    pub signal_variance: f64,
    /// Length scale ℓ, in the unit of the time axis (seconds).
    pub length_scale: f64,
}

impl SquaredExponential {
    /// k(t, t').
    #[inline]
    pub fn eval(&self, t: f64, t_prime: f64) -> f64 {
        let d = (t - t_prime) / self.length_scale;
        self.signal_variance * (-0.5 * d * d).exp()
    }

    /// k(t, t') together with ∂k/∂log ℓ = k (t - t')² / ℓ²; ∂k/∂log σ_f² is k itself.
    #[inline]
    pub fn eval_with_log_length_derivative(&self, t: f64, t_prime: f64) -> (f64, f64) {
        let d = (t - t_prime) / self.length_scale;
        let k = self.signal_variance * (-0.5 * d * d).exp();
        (k, k * d * d)
    }
}
