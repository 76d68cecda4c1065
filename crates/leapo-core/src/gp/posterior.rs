//! Exact GP regression on scalar time: the marginal likelihood, its gradient and the posterior.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

use super::{GpError, GpHyperparameters};

const LN_2PI: f64 = 1.837_877_066_409_345_5;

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
    factor: Cholesky<f64, Dyn>,
    alpha: DVector<f64>,
    fitted_mean: FittedMean,
    nll: f64,
    jitter: f64,
}

/// The fitted part of the prior mean: intercept + slope (t − origin).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct FittedMean {
    origin: f64,
    intercept: f64,
    slope: f64,
}

impl FittedMean {
    fn at(&self, t: f64) -> f64 {
        self.intercept + self.slope * (t - self.origin)
    }
}

struct Conditioned {
    factor: Cholesky<f64, Dyn>,
    jitter: f64,
    residual: DVector<f64>,
    alpha: DVector<f64>,
    fitted_mean: FittedMean,
}

fn check_data(times: &[f64], targets: &[f64], prior: PriorMean<'_>) -> Result<(), GpError> {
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
    }
    Ok(())
}

/// Cholesky of `a`, adding diagonal jitter (1e-10 to 1e-4 of the mean diagonal) when needed.
fn factorize(a: DMatrix<f64>) -> Result<(Cholesky<f64, Dyn>, f64), GpError> {
    let n = a.nrows();
    if let Some(f) = Cholesky::new(a.clone()) {
        return Ok((f, 0.0));
    }
    let scale = (a.trace() / n.max(1) as f64).abs().max(f64::MIN_POSITIVE);
    let mut jitter = 1e-10 * scale;
    while jitter <= 1e-4 * scale {
        let mut b = a.clone();
        for i in 0..n {
            b[(i, i)] += jitter;
        }
        if let Some(f) = Cholesky::new(b) {
            return Ok((f, jitter));
        }
        jitter *= 100.0;
    }
    Err(GpError::NotPositiveDefinite {
        n,
        jitter: jitter / 100.0,
    })
}

/// L⁻¹ for a lower-triangular `l` with a positive diagonal (only its lower triangle is read).
fn lower_triangular_inverse(l: &DMatrix<f64>) -> DMatrix<f64> {
    let n = l.nrows();
    let mut inv = DMatrix::zeros(n, n);
    for j in 0..n {
        inv[(j, j)] = 1.0 / l[(j, j)];
        for i in j + 1..n {
            let s: f64 = (j..i).map(|k| l[(i, k)] * inv[(k, j)]).sum();
            inv[(i, j)] = -s / l[(i, i)];
        }
    }
    inv
}

/// The kernel matrix K_tt and, when asked for, ∂K_tt/∂log ℓ.
///
/// On a uniform time grid (the usual case: one observation per period) K_tt is Toeplitz, so each
/// lag's value is computed once instead of once per pair.
fn kernel_matrices(
    times: &[f64],
    h: &GpHyperparameters,
    with_length_derivative: bool,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = times.len();
    let kernel = h.kernel();
    let mut k = DMatrix::zeros(n, n);
    let mut dk = DMatrix::zeros(if with_length_derivative { n } else { 0 }, n);
    let step = if n > 1 { times[1] - times[0] } else { 0.0 };
    let uniform = times
        .windows(2)
        .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-9 * step.abs());
    let lags: Vec<(f64, f64)> = if uniform {
        (0..n)
            .map(|lag| kernel.eval_with_log_length_derivative(lag as f64 * step, 0.0))
            .collect()
    } else {
        Vec::new()
    };
    for j in 0..n {
        for i in j..n {
            let (kij, dl) = if uniform {
                lags[i - j]
            } else {
                kernel.eval_with_log_length_derivative(times[i], times[j])
            };
            k[(i, j)] = kij;
            k[(j, i)] = kij;
            if with_length_derivative {
                dk[(i, j)] = dl;
                dk[(j, i)] = dl;
            }
        }
    }
    (k, dk)
}

fn condition(
    times: &[f64],
    kernel_matrix: &DMatrix<f64>,
    targets: &[f64],
    prior: PriorMean<'_>,
    noise_variance: f64,
) -> Result<Conditioned, GpError> {
    let n = targets.len();
    let mut a = kernel_matrix.clone();
    for i in 0..n {
        a[(i, i)] += noise_variance;
    }
    let (factor, jitter) = factorize(a)?;
    let y = DVector::from_column_slice(targets);
    let fitted_mean = match prior {
        PriorMean::Given(_) => FittedMean::default(),
        _ if n == 0 => FittedMean::default(),
        PriorMean::FittedLinear if n >= 2 => {
            // Generalised least squares β = (HᵀK⁻¹H)⁻¹HᵀK⁻¹y with H = [1, t − t_last].
            let origin = times[n - 1];
            let s = DVector::from_iterator(n, times.iter().map(|t| t - origin));
            let k_inv_ones = factor.solve(&DVector::from_element(n, 1.0));
            let k_inv_s = factor.solve(&s);
            let (m11, m12, m22) = (k_inv_ones.sum(), k_inv_s.sum(), s.dot(&k_inv_s));
            let (b1, b2) = (k_inv_ones.dot(&y), k_inv_s.dot(&y));
            let det = m11 * m22 - m12 * m12;
            if det > 1e-12 * m11 * m22 {
                FittedMean {
                    origin,
                    intercept: (m22 * b1 - m12 * b2) / det,
                    slope: (m11 * b2 - m12 * b1) / det,
                }
            } else {
                FittedMean {
                    origin,
                    intercept: b1 / m11,
                    slope: 0.0,
                }
            }
        }
        PriorMean::FittedConstant | PriorMean::FittedLinear => {
            let k_inv_ones = factor.solve(&DVector::from_element(n, 1.0));
            FittedMean {
                intercept: k_inv_ones.dot(&y) / k_inv_ones.sum(),
                ..FittedMean::default()
            }
        }
    };
    let residual = match prior {
        PriorMean::Given(m) => y - DVector::from_column_slice(m),
        _ => DVector::from_iterator(n, (0..n).map(|i| y[i] - fitted_mean.at(times[i]))),
    };
    let alpha = factor.solve(&residual);
    Ok(Conditioned {
        factor,
        jitter,
        residual,
        alpha,
        fitted_mean,
    })
}

fn nll_of(c: &Conditioned) -> f64 {
    let n = c.alpha.len() as f64;
    let log_det_half: f64 = c.factor.l_dirty().diagonal().iter().map(|d| d.ln()).sum();
    0.5 * c.residual.dot(&c.alpha) + log_det_half + 0.5 * n * LN_2PI
}

/// The negative log marginal likelihood and its analytic gradient.
///
/// With a fitted prior mean the mean's coefficients are profiled out, so the gradient is that of
/// the profile likelihood (exact, by the envelope theorem).
///
/// # Errors
/// [`GpError::InvalidData`] for mismatched lengths or non-finite values;
/// [`GpError::NotPositiveDefinite`] if even jitter cannot factor the covariance.
pub fn negative_log_marginal_likelihood(
    times: &[f64],
    targets: &[f64],
    prior: PriorMean<'_>,
    hyperparameters: &GpHyperparameters,
) -> Result<NllEvaluation, GpError> {
    check_data(times, targets, prior)?;
    let (kse, dkl) = kernel_matrices(times, hyperparameters, true);
    let c = condition(times, &kse, targets, prior, hyperparameters.noise_variance)?;
    let nll = nll_of(&c);
    // ∂NLL/∂θ = ½ tr((K⁻¹ − ααᵀ) ∂K/∂θ), summed over the lower triangle (everything is
    // symmetric) with K⁻¹ = L⁻ᵀL⁻¹ formed from L⁻¹: a third of the work of a general inverse.
    let n = targets.len();
    let l_inv = lower_triangular_inverse(c.factor.l_dirty());
    let alpha = &c.alpha;
    let mut gradient = [0.0; 3];
    for j in 0..n {
        for i in j..n {
            let k_inv_ij: f64 = (i..n).map(|k| l_inv[(k, i)] * l_inv[(k, j)]).sum();
            let w = k_inv_ij - alpha[i] * alpha[j];
            let weight = if i == j { 0.5 } else { 1.0 };
            gradient[0] += weight * w * kse[(i, j)];
            gradient[1] += weight * w * dkl[(i, j)];
            if i == j {
                gradient[2] += 0.5 * hyperparameters.noise_variance * w;
            }
        }
    }
    Ok(NllEvaluation { nll, gradient })
}

impl GpPosterior {
    /// Conditions the GP with `hyperparameters` on `(times, targets)`.
    ///
    /// # Errors
    /// [`GpError::InvalidSettings`] for non-positive hyperparameters, otherwise as
    /// [`negative_log_marginal_likelihood`].
    pub fn new(
        times: &[f64],
        targets: &[f64],
        prior: PriorMean<'_>,
        hyperparameters: GpHyperparameters,
    ) -> Result<Self, GpError> {
        hyperparameters.validate("hyperparameters")?;
        check_data(times, targets, prior)?;
        let (kse, _) = kernel_matrices(times, &hyperparameters, false);
        let c = condition(times, &kse, targets, prior, hyperparameters.noise_variance)?;
        let nll = nll_of(&c);
        Ok(Self {
            hyperparameters,
            times: times.to_vec(),
            factor: c.factor,
            alpha: c.alpha,
            fitted_mean: c.fitted_mean,
            nll,
            jitter: c.jitter,
        })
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

    fn cross_covariance(&self, test_times: &[f64]) -> DMatrix<f64> {
        let k = self.hyperparameters.kernel();
        DMatrix::from_fn(self.times.len(), test_times.len(), |i, j| {
            k.eval(self.times[i], test_times[j])
        })
    }

    /// Posterior mean (8) at `test_times`: m(h) + K_htᵀ(K_tt + σ²I)⁻¹ r, m the fitted prior mean.
    pub fn mean(&self, test_times: &[f64]) -> DVector<f64> {
        let kth = self.cross_covariance(test_times);
        let mut mean = kth.transpose() * &self.alpha;
        for (m, t) in mean.iter_mut().zip(test_times) {
            *m += self.fitted_mean.at(*t);
        }
        mean
    }

    /// Posterior variance (9) of the latent function at `test_times` (no noise), clamped at 0.
    pub fn variance(&self, test_times: &[f64]) -> DVector<f64> {
        let prior = self.hyperparameters.signal_variance;
        let v = self.whitened_cross_covariance(test_times);
        DVector::from_fn(test_times.len(), |j, _| {
            (prior - v.column(j).norm_squared()).max(0.0)
        })
    }

    /// Joint posterior covariance K_hh − K_htᵀ(K_tt + σ²I)⁻¹K_th of the latent function, symmetric.
    pub fn covariance(&self, test_times: &[f64]) -> DMatrix<f64> {
        let k = self.hyperparameters.kernel();
        let v = self.whitened_cross_covariance(test_times);
        let m = test_times.len();
        let mut c = DMatrix::from_fn(m, m, |i, j| k.eval(test_times[i], test_times[j]));
        c -= v.transpose() * &v;
        // Exact symmetry and a non-negative diagonal, whatever the rounding.
        for i in 0..m {
            c[(i, i)] = c[(i, i)].max(0.0);
            for j in 0..i {
                let s = 0.5 * (c[(i, j)] + c[(j, i)]);
                c[(i, j)] = s;
                c[(j, i)] = s;
            }
        }
        c
    }

    /// L⁻¹K_th, L the Cholesky factor of K_tt + σ²I.
    fn whitened_cross_covariance(&self, test_times: &[f64]) -> DMatrix<f64> {
        let mut kth = self.cross_covariance(test_times);
        if !self.times.is_empty() {
            // L is lower triangular with a positive diagonal, so this solve cannot fail.
            let solved = self.factor.l_dirty().solve_lower_triangular_mut(&mut kth);
            debug_assert!(solved);
        }
        kth
    }
}
