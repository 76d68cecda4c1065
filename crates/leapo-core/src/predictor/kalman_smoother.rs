//! Kalman filter and Rauch-Tung-Striebel smoother of a latent velocity state.

use nalgebra::{DMatrix, DVector, Vector2};

/// The linear-Gaussian model s_{k+1} = A s_k + c + q_k, y_k = C s_k + w_k, where the state s_k
/// stacks the latent velocity and its p − 1 lags (v_k, …, v_{k−p+1}, x then y each), C picks
/// v_k, q_k ~ N(0, q) on v_{k+1} only (the lags are shifted exactly) and w_k ~ N(0, r I).
///
/// [`Self::smooth`] runs the filter forwards and the smoother backwards over a window of
/// observed velocities y_0..y_{n−1}, keeping every step's filtered and smoothed moments and the
/// smoothed lag-one cross-covariances that EM needs. The buffers are kept between calls.
#[derive(Debug, Clone, Default)]
pub(crate) struct KalmanSmoother {
    /// m_{k|k} and P_{k|k}.
    filtered_mean: Vec<DVector<f64>>,
    filtered_covariance: Vec<DMatrix<f64>>,
    /// m_{k+1|k} and P_{k+1|k}, at index k + 1 (index 0 is the prior of s_0).
    predicted_mean: Vec<DVector<f64>>,
    predicted_covariance: Vec<DMatrix<f64>>,
    /// m_{k|n} and P_{k|n}.
    smoothed_mean: Vec<DVector<f64>>,
    smoothed_covariance: Vec<DMatrix<f64>>,
    /// Cov(s_{k+1}, s_k | y_{0..n−1}), at index k.
    smoothed_cross: Vec<DMatrix<f64>>,
    /// Log-likelihood of the window under the model of the last [`Self::smooth`].
    log_likelihood: f64,
}

/// The moments the model is run with.
pub(crate) struct StateSpaceModel<'a> {
    /// A, d × d.
    pub transition: &'a DMatrix<f64>,
    /// c, d.
    pub offset: &'a DVector<f64>,
    /// q, the variance per axis of the new velocity's innovation.
    pub process_noise: f64,
    /// r, the observation noise variance per axis.
    pub observation_noise: f64,
    /// Mean and covariance of s_0 before y_0.
    pub initial_mean: &'a DVector<f64>,
    pub initial_covariance: &'a DMatrix<f64>,
}

fn resize_vectors(v: &mut Vec<DVector<f64>>, n: usize, d: usize) {
    v.truncate(n);
    v.iter_mut().for_each(|x| {
        if x.len() != d {
            *x = DVector::zeros(d);
        }
    });
    v.resize_with(n, || DVector::zeros(d));
}

fn resize_matrices(v: &mut Vec<DMatrix<f64>>, n: usize, d: usize) {
    v.truncate(n);
    v.iter_mut().for_each(|x| {
        if x.shape() != (d, d) {
            *x = DMatrix::zeros(d, d);
        }
    });
    v.resize_with(n, || DMatrix::zeros(d, d));
}

/// The inverse of a symmetric positive semi-definite matrix, with a jitter if it is (nearly)
/// singular; `None` only for non-finite input.
fn spd_inverse(m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let scale = m.diagonal().iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let mut jitter = 0.0;
    for _ in 0..6 {
        let mut shifted = m.clone();
        for i in 0..m.nrows() {
            shifted[(i, i)] += jitter;
        }
        if let Some(factor) = shifted.cholesky() {
            return Some(factor.inverse());
        }
        jitter = if jitter == 0.0 {
            1e-12 * scale.max(1e-300)
        } else {
            jitter * 100.0
        };
    }
    None
}

impl KalmanSmoother {
    /// Filters and smooths `observed` (n ≥ 1). Returns false (moments unusable) if a covariance
    /// could not be inverted, which only non-finite input causes.
    pub(crate) fn smooth(
        &mut self,
        model: &StateSpaceModel<'_>,
        observed: &[Vector2<f64>],
    ) -> bool {
        let n = observed.len();
        let d = model.transition.nrows();
        resize_vectors(&mut self.filtered_mean, n, d);
        resize_matrices(&mut self.filtered_covariance, n, d);
        resize_vectors(&mut self.predicted_mean, n, d);
        resize_matrices(&mut self.predicted_covariance, n, d);
        resize_vectors(&mut self.smoothed_mean, n, d);
        resize_matrices(&mut self.smoothed_covariance, n, d);
        resize_matrices(&mut self.smoothed_cross, n.saturating_sub(1), d);
        let a = model.transition;
        let r = model.observation_noise;
        self.predicted_mean[0].copy_from(model.initial_mean);
        self.predicted_covariance[0].copy_from(model.initial_covariance);
        self.log_likelihood = 0.0;
        for (k, y) in observed.iter().enumerate() {
            let (m, p) = (&self.predicted_mean[k], &self.predicted_covariance[k]);
            // The innovation y − C m and its covariance C P Cᵀ + r I (2 × 2).
            let innovation = Vector2::new(y.x - m[0], y.y - m[1]);
            let s = nalgebra::Matrix2::new(p[(0, 0)] + r, p[(0, 1)], p[(1, 0)], p[(1, 1)] + r);
            let Some(s_inv) = s.try_inverse() else {
                return false;
            };
            let det = s.determinant();
            if !(det.is_finite() && det > 0.0) {
                return false;
            }
            self.log_likelihood -= 0.5
                * (innovation.dot(&(s_inv * innovation))
                    + det.ln()
                    + 2.0 * std::f64::consts::TAU.ln());
            // K = P Cᵀ S⁻¹, d × 2.
            let gain = p.columns(0, 2) * s_inv;
            let filtered_mean = m + &gain * innovation;
            let mut filtered_covariance = p - &gain * p.rows(0, 2);
            filtered_covariance = (&filtered_covariance + filtered_covariance.transpose()) * 0.5;
            if k + 1 < n {
                let mut next = a * &filtered_mean;
                next += model.offset;
                self.predicted_mean[k + 1] = next;
                let mut next_covariance = a * &filtered_covariance * a.transpose();
                next_covariance[(0, 0)] += model.process_noise;
                next_covariance[(1, 1)] += model.process_noise;
                self.predicted_covariance[k + 1] = next_covariance;
            }
            self.filtered_mean[k] = filtered_mean;
            self.filtered_covariance[k] = filtered_covariance;
        }
        self.smoothed_mean[n - 1].copy_from(&self.filtered_mean[n - 1]);
        self.smoothed_covariance[n - 1].copy_from(&self.filtered_covariance[n - 1]);
        for k in (0..n - 1).rev() {
            let Some(predicted_inverse) = spd_inverse(&self.predicted_covariance[k + 1]) else {
                return false;
            };
            // J_k = P_{k|k} Aᵀ P_{k+1|k}⁻¹.
            let j = &self.filtered_covariance[k] * a.transpose() * predicted_inverse;
            let mean = &self.filtered_mean[k]
                + &j * (&self.smoothed_mean[k + 1] - &self.predicted_mean[k + 1]);
            let covariance = &self.filtered_covariance[k]
                + &j * (&self.smoothed_covariance[k + 1] - &self.predicted_covariance[k + 1])
                    * j.transpose();
            self.smoothed_cross[k] = &self.smoothed_covariance[k + 1] * j.transpose();
            self.smoothed_mean[k] = mean;
            self.smoothed_covariance[k] = (&covariance + covariance.transpose()) * 0.5;
        }
        self.filtered_mean
            .iter()
            .chain(&self.smoothed_mean)
            .all(|m| m.iter().all(|v| v.is_finite()))
    }

    /// m_{k|n}, P_{k|n}.
    pub(crate) fn smoothed(&self, k: usize) -> (&DVector<f64>, &DMatrix<f64>) {
        (&self.smoothed_mean[k], &self.smoothed_covariance[k])
    }

    /// Cov(s_{k+1}, s_k | y_{0..n−1}).
    pub(crate) fn smoothed_cross(&self, k: usize) -> &DMatrix<f64> {
        &self.smoothed_cross[k]
    }

    /// The velocity part of m_{k|k−1}, k = 1..n−1.
    pub(crate) fn one_step_into(&self, out: &mut Vec<Vector2<f64>>) {
        out.clear();
        out.extend(
            self.predicted_mean
                .iter()
                .skip(1)
                .map(|m| Vector2::new(m[0], m[1])),
        );
    }

    /// m_{n−1|n−1}, P_{n−1|n−1}: the state after the last observation.
    pub(crate) fn filtered_end(&self) -> Option<(&DVector<f64>, &DMatrix<f64>)> {
        Some((self.filtered_mean.last()?, self.filtered_covariance.last()?))
    }

    /// log p(y_{0..n−1}) under the model of the last [`Self::smooth`].
    pub(crate) fn log_likelihood(&self) -> f64 {
        self.log_likelihood
    }
}
