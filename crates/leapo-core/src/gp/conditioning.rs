//! The GP conditioned on its data at one hyperparameter point (the factor, residual, NLL and its
//! gradient), in buffers that are reused from one evaluation to the next: a fit evaluates many
//! points, and once the buffers have grown to the data size nothing is allocated.
//!
//! Matrices are n×n with stride n in flat `f64` slices, oriented so that every inner loop is a
//! contiguous dot product or axpy: K_tt and ∂K_tt/∂log ℓ are full, L (the Cholesky factor) is
//! stored row by row, L⁻¹ and K⁻¹ column by column (lower triangles only); the dense linear algebra
//! on them is in `dense_cholesky.rs`.

use super::dense_cholesky::{cholesky_rows, cholesky_solve, invert_factor, restride_lower};
use super::{GpError, GpHyperparameters, PriorMean};
use crate::dot_product::dot;

const LN_2PI: f64 = 1.837_877_066_409_345_5;

/// Relative spread of the time steps within which the grid counts as uniform: K_tt is then a
/// Toeplitz matrix that depends on the number of points and the step only, not on where the window
/// starts, so a factor can be reused as the window slides.
const UNIFORM_TOLERANCE: f64 = 1e-9;

/// The fitted part of the prior mean: intercept + slope (t − origin).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FittedMean {
    origin: f64,
    intercept: f64,
    slope: f64,
}

impl FittedMean {
    pub(crate) fn at(&self, t: f64) -> f64 {
        self.intercept + self.slope * (t - self.origin)
    }
}

/// What a factor was computed for: the same key means the same matrix K_tt + σ²I.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FactorKey {
    hyperparameters: GpHyperparameters,
    n: usize,
    /// The grid step when the times are uniform; `None` for other grids, which are never reused.
    step: Option<f64>,
}

impl FactorKey {
    fn matches(&self, other: &FactorKey) -> bool {
        self.hyperparameters == other.hyperparameters
            && self.n == other.n
            && match (self.step, other.step) {
                (Some(a), Some(b)) => (a - b).abs() <= UNIFORM_TOLERANCE * a.abs(),
                _ => false,
            }
    }
}

/// The factor of K = K_tt + σ²I and, once conditioned, the data's residual, α = K⁻¹r and NLL.
#[derive(Debug, Clone, Default)]
pub(crate) struct Conditioning {
    key: Option<FactorKey>,
    /// Kernel value and ∂/∂log ℓ per lag, on a uniform grid.
    lags: Vec<(f64, f64)>,
    kernel: Vec<f64>,
    length_derivative: Vec<f64>,
    lower: Vec<f64>,
    jitter: f64,
    log_det_half: f64,
    l_inverse: Vec<f64>,
    k_inverse: Vec<f64>,
    /// Whether `k_inverse` belongs to the current factor (it is formed only for a gradient).
    has_inverse: bool,
    residual: Vec<f64>,
    alpha: Vec<f64>,
    /// K⁻¹1, t − t_last and K⁻¹(t − t_last), for the generalised least squares of a fitted mean;
    /// the first two are also K⁻¹e_0 and its reversal for the Toeplitz gradient.
    scratch: [Vec<f64>; 3],
    /// q v_q for those two, q = 0..n−1.
    lag_weighted: [Vec<f64>; 2],
    fitted_mean: FittedMean,
    nll: f64,
}

/// Whether `times` is uniform, and its step if so (0 for fewer than two points).
fn uniform_step(times: &[f64]) -> Option<f64> {
    let step = if times.len() > 1 {
        times[1] - times[0]
    } else {
        0.0
    };
    times
        .windows(2)
        .all(|w| ((w[1] - w[0]) - step).abs() <= UNIFORM_TOLERANCE * step.abs())
        .then_some(step)
}

impl Conditioning {
    /// Drops the factor, so that the next evaluation computes a new one.
    pub(crate) fn forget(&mut self) {
        self.key = None;
    }

    /// L, by rows with stride n.
    pub(crate) fn lower(&self) -> &[f64] {
        &self.lower
    }

    pub(crate) fn residual(&self) -> &[f64] {
        &self.residual
    }

    pub(crate) fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    pub(crate) fn fitted_mean(&self) -> FittedMean {
        self.fitted_mean
    }

    pub(crate) fn jitter(&self) -> f64 {
        self.jitter
    }

    pub(crate) fn nll(&self) -> f64 {
        self.nll
    }

    /// Factors K_tt + σ²I at `h` and conditions it on the data; returns the NLL. The factor is
    /// kept when it is already that of the same matrix (same hyperparameters, same number of
    /// points on the same uniform grid), so re-evaluating a point costs O(n²), not O(n³).
    ///
    /// The data must have passed `check_data`.
    ///
    /// # Errors
    /// [`GpError::NotPositiveDefinite`] if even jitter cannot factor the covariance.
    pub(crate) fn evaluate(
        &mut self,
        times: &[f64],
        targets: &[f64],
        prior: PriorMean<'_>,
        h: &GpHyperparameters,
    ) -> Result<f64, GpError> {
        self.factor(times, h)?;
        self.condition(times, targets, prior);
        if !self.nll.is_finite() {
            return Err(GpError::NotFinite {
                quantity: "negative log likelihood",
            });
        }
        Ok(self.nll)
    }

    fn factor(&mut self, times: &[f64], h: &GpHyperparameters) -> Result<(), GpError> {
        let key = FactorKey {
            hyperparameters: *h,
            n: times.len(),
            step: uniform_step(times),
        };
        if self.key.is_some_and(|k| k.matches(&key)) {
            return Ok(());
        }
        // The factor of the same kernel on the same uniform grid with fewer points (the window
        // has grown since) is the leading block of this one, row for row: only the new rows need
        // computing. Not after jitter, which a fresh factor might not need.
        let shared_rows = match self.key {
            Some(old)
                if old.n < key.n
                    && self.jitter == 0.0
                    && old.matches(&FactorKey { n: old.n, ..key }) =>
            {
                old.n
            }
            _ => 0,
        };
        // A failure below leaves buffers that belong to no key.
        self.key = None;
        self.has_inverse = false;
        self.kernel_matrices(times, h, key.step);
        if shared_rows > 0 {
            restride_lower(&mut self.lower, shared_rows, key.n);
            if self.cholesky_rows(key.n, shared_rows, h.noise_variance) {
                self.key = Some(key);
                return Ok(());
            }
        }
        self.cholesky_with_jitter(key.n, h.noise_variance)?;
        self.key = Some(key);
        Ok(())
    }

    /// K_tt and ∂K_tt/∂log ℓ; on a uniform grid each lag's value is computed once.
    fn kernel_matrices(&mut self, times: &[f64], h: &GpHyperparameters, step: Option<f64>) {
        let n = times.len();
        let kernel = h.kernel();
        self.kernel.resize(n * n, 0.0);
        self.length_derivative.resize(n * n, 0.0);
        if let Some(step) = step {
            self.lags.clear();
            self.lags.extend(
                (0..n).map(|lag| kernel.eval_with_log_length_derivative(lag as f64 * step, 0.0)),
            );
        }
        for i in 0..n {
            for j in 0..=i {
                let (k, d) = match step {
                    Some(_) => self.lags[i - j],
                    None => kernel.eval_with_log_length_derivative(times[i], times[j]),
                };
                self.kernel[i * n + j] = k;
                self.kernel[j * n + i] = k;
                self.length_derivative[i * n + j] = d;
                self.length_derivative[j * n + i] = d;
            }
        }
    }

    /// [`cholesky_rows`] of rows `from`.. into `lower`, keeping ½ log det; false when a pivot
    /// is not positive.
    fn cholesky_rows(&mut self, n: usize, from: usize, diagonal: f64) -> bool {
        match cholesky_rows(
            &mut self.lower,
            &self.kernel,
            n,
            from,
            diagonal,
            self.log_det_half,
        ) {
            Some(log_det_half) => {
                self.log_det_half = log_det_half;
                true
            }
            None => false,
        }
    }

    /// Cholesky of K_tt + σ²I, adding diagonal jitter (1e-10 to 1e-4 of the mean diagonal) when
    /// needed.
    fn cholesky_with_jitter(&mut self, n: usize, noise_variance: f64) -> Result<(), GpError> {
        self.lower.resize(n * n, 0.0);
        self.jitter = 0.0;
        if self.cholesky_rows(n, 0, noise_variance) {
            return Ok(());
        }
        let trace: f64 = (0..n)
            .map(|i| self.kernel[i * n + i] + noise_variance)
            .sum();
        let scale = (trace / n.max(1) as f64).abs().max(f64::MIN_POSITIVE);
        let mut jitter = 1e-10 * scale;
        while jitter <= 1e-4 * scale {
            self.jitter = jitter;
            if self.cholesky_rows(n, 0, noise_variance + jitter) {
                return Ok(());
            }
            jitter *= 100.0;
        }
        Err(GpError::NotPositiveDefinite {
            n,
            jitter: jitter / 100.0,
        })
    }

    /// The fitted mean, the residual r, α = K⁻¹r and the NLL, given the factor.
    fn condition(&mut self, times: &[f64], targets: &[f64], prior: PriorMean<'_>) {
        let n = targets.len();
        let [k_inv_ones, s, k_inv_s] = &mut self.scratch;
        self.fitted_mean = match prior {
            PriorMean::Given(_) => FittedMean::default(),
            _ if n == 0 => FittedMean::default(),
            PriorMean::FittedLinear if n >= 2 => {
                // Generalised least squares β = (HᵀK⁻¹H)⁻¹HᵀK⁻¹y with H = [1, t − t_last].
                let origin = times[n - 1];
                k_inv_ones.clear();
                k_inv_ones.resize(n, 1.0);
                cholesky_solve(&self.lower, k_inv_ones);
                s.clear();
                s.extend(times.iter().map(|t| t - origin));
                k_inv_s.clear();
                k_inv_s.extend_from_slice(s);
                cholesky_solve(&self.lower, k_inv_s);
                let (m11, m12, m22) = (
                    k_inv_ones.iter().sum::<f64>(),
                    k_inv_s.iter().sum::<f64>(),
                    dot(s, k_inv_s),
                );
                let (b1, b2) = (dot(k_inv_ones, targets), dot(k_inv_s, targets));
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
                k_inv_ones.clear();
                k_inv_ones.resize(n, 1.0);
                cholesky_solve(&self.lower, k_inv_ones);
                FittedMean {
                    intercept: dot(k_inv_ones, targets) / k_inv_ones.iter().sum::<f64>(),
                    ..FittedMean::default()
                }
            }
        };
        self.residual.clear();
        match prior {
            PriorMean::Given(m) => self
                .residual
                .extend(targets.iter().zip(m).map(|(y, m)| y - m)),
            _ => self.residual.extend(
                targets
                    .iter()
                    .zip(times)
                    .map(|(y, t)| y - self.fitted_mean.at(*t)),
            ),
        }
        self.alpha.clear();
        self.alpha.extend_from_slice(&self.residual);
        cholesky_solve(&self.lower, &mut self.alpha);
        self.nll =
            0.5 * dot(&self.residual, &self.alpha) + self.log_det_half + 0.5 * n as f64 * LN_2PI;
    }

    /// ∂NLL/∂(log σ_f², log ℓ, log σ²) at the conditioned point: ½ tr((K⁻¹ − ααᵀ) ∂K/∂θ).
    pub(crate) fn gradient(&mut self) -> [f64; 3] {
        match self.key {
            None => [0.0; 3],
            Some(FactorKey { step: Some(_), .. }) => self.toeplitz_gradient(),
            Some(FactorKey { step: None, .. }) => self.dense_gradient(),
        }
    }

    /// The gradient on a uniform grid in O(n²). K and every ∂K/∂θ are Toeplitz there, so
    /// tr(W ∂K) = Σ_m c_m ∂k_m (S_m − A_m) over lags m (c_0 = 1, else 2), with S_m and A_m the
    /// sums of the m-th subdiagonal of K⁻¹ and of ααᵀ. By the Gohberg–Semencul formula
    /// K⁻¹ = (L(x)L(x)ᵀ − L(b)L(b)ᵀ) / x_0, where x = K⁻¹e_0, b = (0, x_{n−1}, …, x_1) and L(v) is
    /// the lower-triangular Toeplitz matrix with first column v, and the m-th subdiagonal of
    /// L(v)L(v)ᵀ sums to Σ_q (n − m − q) v_q v_{q+m}: no O(n³) inverse is needed.
    fn toeplitz_gradient(&mut self) -> [f64; 3] {
        let Some(key) = self.key else {
            return [0.0; 3];
        };
        let n = key.n;
        let [x, b, _] = &mut self.scratch;
        x.clear();
        x.resize(n, 0.0);
        if n > 0 {
            x[0] = 1.0;
        }
        cholesky_solve(&self.lower, x);
        b.clear();
        b.extend((0..n).map(|q| if q == 0 { 0.0 } else { x[n - q] }));
        // Σ_q (n − m − q) v_q v_{q+m} = (n − m) Σ_q v_q v_{q+m} − Σ_q (q v_q) v_{q+m}: two
        // contiguous dot products.
        let [qx, qb] = &mut self.lag_weighted;
        for (v, qv) in [(&*x, &mut *qx), (&*b, &mut *qb)] {
            qv.clear();
            qv.extend(v.iter().enumerate().map(|(q, v)| q as f64 * v));
        }
        let weighted_lag_sum = |v: &[f64], qv: &[f64], m: usize| -> f64 {
            (n - m) as f64 * dot(&v[..n - m], &v[m..]) - dot(&qv[..n - m], &v[m..])
        };
        let alpha = &self.alpha;
        let mut gradient = [0.0; 3];
        for m in 0..n {
            let s = (weighted_lag_sum(x, qx, m) - weighted_lag_sum(b, qb, m)) / x[0];
            let a = dot(&alpha[m..], &alpha[..n - m]);
            let c = if m == 0 { 0.5 } else { 1.0 };
            let (k, dk) = self.lags[m];
            gradient[0] += c * k * (s - a);
            gradient[1] += c * dk * (s - a);
            if m == 0 {
                gradient[2] = 0.5 * key.hyperparameters.noise_variance * (s - a);
            }
        }
        gradient
    }

    /// The gradient on any grid, summed over the lower triangle (everything is symmetric).
    /// K⁻¹ = L⁻ᵀL⁻¹ is formed from L⁻¹ (a third of the work of a general inverse) once per
    /// factor.
    fn dense_gradient(&mut self) -> [f64; 3] {
        let Some(key) = self.key else {
            return [0.0; 3];
        };
        let n = key.n;
        if !self.has_inverse {
            invert_factor(&self.lower, n, &mut self.l_inverse, &mut self.k_inverse);
            self.has_inverse = true;
        }
        let alpha = &self.alpha;
        let mut gradient = [0.0; 3];
        for j in 0..n {
            // Column j below the diagonal; the kernels are symmetric, so their row j is the same.
            let k_inverse = &self.k_inverse[j * n + j..(j + 1) * n];
            let kernel = &self.kernel[j * n + j..(j + 1) * n];
            let derivative = &self.length_derivative[j * n + j..(j + 1) * n];
            let w = |i: usize| k_inverse[i] - alpha[j + i] * alpha[j];
            let (mut g0, mut g1) = (0.0, 0.0);
            for i in 1..n - j {
                g0 += w(i) * kernel[i];
                g1 += w(i) * derivative[i];
            }
            gradient[0] += 0.5 * w(0) * kernel[0] + g0;
            gradient[1] += 0.5 * w(0) * derivative[0] + g1;
            gradient[2] += 0.5 * key.hyperparameters.noise_variance * w(0);
        }
        gradient
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A factor extended from a smaller window on the same grid is the fresh factor, bit for bit.
    #[test]
    fn extended_factor_is_the_fresh_one() {
        let times: Vec<f64> = (0..40).map(|i| 1.0 + 0.1 * i as f64).collect();
        let targets: Vec<f64> = times.iter().map(|t| (2.0 * t).sin()).collect();
        let h = GpHyperparameters {
            signal_variance: 3.0,
            length_scale: 0.8,
            noise_variance: 0.2,
        };
        let mut grown = Conditioning::default();
        for n in [5, 6, 20, 40] {
            let nll = grown
                .evaluate(&times[..n], &targets[..n], PriorMean::FittedConstant, &h)
                .unwrap();
            let mut fresh = Conditioning::default();
            let expected = fresh
                .evaluate(&times[..n], &targets[..n], PriorMean::FittedConstant, &h)
                .unwrap();
            assert_eq!(nll, expected, "n {n}");
            for i in 0..n {
                assert_eq!(
                    grown.lower()[i * n..i * n + i + 1],
                    fresh.lower()[i * n..i * n + i + 1],
                    "n {n}, row {i}"
                );
            }
        }
    }

    /// The O(n²) Toeplitz gradient agrees with the one from the explicit inverse, from
    /// well-conditioned to nearly singular covariances (long length scale, tiny noise). Both
    /// round differently: near singularity the terms of the traces reach 10⁷ and cancel to O(1),
    /// so they agree to less there (at σ_f² = 10³, ℓ = 100, σ² = 10⁻⁴, n = 9 a 60-digit
    /// computation puts both within 5e-6 relative of the exact value).
    #[test]
    fn toeplitz_gradient_matches_the_dense_one() {
        let times: Vec<f64> = (0..60).map(|i| 3.0 + 0.1 * i as f64).collect();
        let targets: Vec<f64> = times
            .iter()
            .enumerate()
            .map(|(i, t)| 4.0 * (0.8 * t).cos() + 0.3 * ((7 * i) % 5) as f64)
            .collect();
        for (sf2, l, sn2, tolerance) in [
            (2.0, 0.7, 0.3, 1e-10),
            (25.0, 1.0, 1.0, 1e-10),
            (1e-4, 0.1, 1e2, 1e-10),
            (1e3, 100.0, 1e-4, 1e-5),
            (1e3, 3.0, 1e-4, 1e-5),
        ] {
            let h = GpHyperparameters {
                signal_variance: sf2,
                length_scale: l,
                noise_variance: sn2,
            };
            for n in [1, 2, 9, 60] {
                let mut c = Conditioning::default();
                c.evaluate(&times[..n], &targets[..n], PriorMean::FittedConstant, &h)
                    .unwrap();
                let toeplitz = c.toeplitz_gradient();
                let dense = c.dense_gradient();
                for k in 0..3 {
                    let err = (toeplitz[k] - dense[k]).abs();
                    assert!(
                        err <= tolerance * dense[k].abs().max(1.0),
                        "h {h:?}, n {n}, component {k}: {} vs {}",
                        toeplitz[k],
                        dense[k]
                    );
                }
            }
        }
    }
}
