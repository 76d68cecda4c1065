//! Kalman filter and Rauch-Tung-Striebel smoother of a latent velocity state.

use nalgebra::{DMatrix, DVector, Vector2};

/// The linear-Gaussian model s_{k+1} = A s_k + c + q_k, y_k = C s_k + w_k, where the state s_k
/// stacks the latent velocity and its p − 1 lags (v_k, …, v_{k−p+1}, x then y each), C picks
/// v_k, q_k ~ N(0, q) on v_{k+1} only (the lags are shifted exactly) and w_k ~ N(0, r I).
///
/// [`Self::smooth`] runs the filter forwards and the smoother backwards over a window of
/// observed velocities y_0..y_{n−1}, keeping every step's filtered and smoothed moments and the
/// smoothed lag-one cross-covariances that EM needs. The buffers are kept between calls: once
/// the window stops growing, a call allocates nothing.
#[derive(Debug, Clone, Default)]
pub(crate) struct KalmanSmoother {
    /// m_{k|k} and P_{k|k}.
    filtered_mean: Vec<DVector<f64>>,
    filtered_covariance: Vec<DMatrix<f64>>,
    /// m_{k|k−1} and P_{k|k−1} (index 0 is the prior of s_0).
    predicted_mean: Vec<DVector<f64>>,
    predicted_covariance: Vec<DMatrix<f64>>,
    /// m_{k|n} and P_{k|n}.
    smoothed_mean: Vec<DVector<f64>>,
    smoothed_covariance: Vec<DMatrix<f64>>,
    /// Cov(s_{k+1}, s_k | y_{0..n−1}), at index k.
    smoothed_cross: Vec<DMatrix<f64>>,
    /// Scratch: Aᵀ, the gain, Jᵀ, a factorisation buffer, two products and a difference.
    transition_transpose: DMatrix<f64>,
    gain: DMatrix<f64>,
    gain_transpose: DMatrix<f64>,
    factor: DMatrix<f64>,
    product: DMatrix<f64>,
    difference: DMatrix<f64>,
    mean_difference: DVector<f64>,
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

fn resize_matrix(m: &mut DMatrix<f64>, rows: usize, cols: usize) {
    if m.shape() != (rows, cols) {
        *m = DMatrix::zeros(rows, cols);
    }
}

fn resize_matrices(v: &mut Vec<DMatrix<f64>>, n: usize, d: usize) {
    v.truncate(n);
    v.iter_mut().for_each(|x| resize_matrix(x, d, d));
    v.resize_with(n, || DMatrix::zeros(d, d));
}

/// (M + Mᵀ)/2 in place: rounding must not make a covariance asymmetric.
fn symmetrise(m: &mut DMatrix<f64>) {
    for i in 0..m.nrows() {
        for j in 0..i {
            let v = 0.5 * (m[(i, j)] + m[(j, i)]);
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
    }
}

impl KalmanSmoother {
    /// Filters and smooths `observed` (n ≥ 1). Returns false (moments unusable) if a covariance
    /// could not be factorised, which only non-finite input causes.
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
        resize_matrix(&mut self.transition_transpose, d, d);
        resize_matrix(&mut self.gain, d, 2);
        resize_matrix(&mut self.gain_transpose, d, d);
        resize_matrix(&mut self.factor, d, d);
        resize_matrix(&mut self.product, d, d);
        resize_matrix(&mut self.difference, d, d);
        if self.mean_difference.len() != d {
            self.mean_difference = DVector::zeros(d);
        }
        let a = model.transition;
        a.transpose_to(&mut self.transition_transpose);
        let r = model.observation_noise;
        self.predicted_mean[0].copy_from(model.initial_mean);
        self.predicted_covariance[0].copy_from(model.initial_covariance);
        self.log_likelihood = 0.0;
        for (k, y) in observed.iter().enumerate() {
            if !self.update(k, *y, r) {
                return false;
            }
            if k + 1 < n {
                let (filtered, predicted) =
                    (&self.filtered_mean[k], &mut self.predicted_mean[k + 1]);
                a.mul_to(filtered, predicted);
                *predicted += model.offset;
                a.mul_to(&self.filtered_covariance[k], &mut self.product);
                let next = &mut self.predicted_covariance[k + 1];
                self.product.mul_to(&self.transition_transpose, next);
                next[(0, 0)] += model.process_noise;
                next[(1, 1)] += model.process_noise;
            }
        }
        self.smoothed_mean[n - 1].copy_from(&self.filtered_mean[n - 1]);
        self.smoothed_covariance[n - 1].copy_from(&self.filtered_covariance[n - 1]);
        for k in (0..n - 1).rev() {
            if !self.smooth_step(k, a) {
                return false;
            }
        }
        self.filtered_mean
            .iter()
            .chain(&self.smoothed_mean)
            .all(|m| m.iter().all(|v| v.is_finite()))
    }

    /// The measurement update of step k with y_k: m_{k|k}, P_{k|k} from m_{k|k−1}, P_{k|k−1}.
    fn update(&mut self, k: usize, y: Vector2<f64>, r: f64) -> bool {
        let d = self.gain.nrows();
        let (m, p) = (&self.predicted_mean[k], &self.predicted_covariance[k]);
        // The innovation y − C m and its covariance C P Cᵀ + r I (2 × 2).
        let innovation = Vector2::new(y.x - m[0], y.y - m[1]);
        let s = nalgebra::Matrix2::new(p[(0, 0)] + r, p[(0, 1)], p[(1, 0)], p[(1, 1)] + r);
        let det = s.determinant();
        let Some(s_inv) = s.try_inverse() else {
            return false;
        };
        if !(det.is_finite() && det > 0.0) {
            return false;
        }
        self.log_likelihood -= 0.5
            * (innovation.dot(&(s_inv * innovation)) + det.ln() + 2.0 * std::f64::consts::TAU.ln());
        // K = P Cᵀ S⁻¹ (d × 2); m += K ν; P −= K C P.
        for i in 0..d {
            for j in 0..2 {
                self.gain[(i, j)] = p[(i, 0)] * s_inv[(0, j)] + p[(i, 1)] * s_inv[(1, j)];
            }
        }
        let (mean, covariance) = (&mut self.filtered_mean[k], &mut self.filtered_covariance[k]);
        for i in 0..d {
            mean[i] = m[i] + self.gain[(i, 0)] * innovation.x + self.gain[(i, 1)] * innovation.y;
            for j in 0..d {
                covariance[(i, j)] =
                    p[(i, j)] - self.gain[(i, 0)] * p[(0, j)] - self.gain[(i, 1)] * p[(1, j)];
            }
        }
        symmetrise(covariance);
        true
    }

    /// The RTS step at k from the smoothed moments of k + 1.
    fn smooth_step(&mut self, k: usize, a: &DMatrix<f64>) -> bool {
        // Jᵀ = P_{k+1|k}⁻¹ A P_{k|k} (both covariances symmetric), by a Cholesky solve in the
        // kept buffer.
        let Some(cholesky) = self.factorise(k + 1, 0.0).or_else(|| {
            // Rounding can leave a covariance of tiny innovations just short of definite.
            let scale = self.predicted_covariance[k + 1].diagonal().amax();
            self.factorise(k + 1, 1e-9 * scale.max(f64::MIN_POSITIVE))
        }) else {
            return false;
        };
        a.mul_to(&self.filtered_covariance[k], &mut self.gain_transpose);
        cholesky.solve_mut(&mut self.gain_transpose);
        self.factor = cholesky.unpack();
        let jt = &self.gain_transpose;
        // m_{k|n} = m_{k|k} + J (m_{k+1|n} − m_{k+1|k}).
        self.mean_difference.copy_from(&self.smoothed_mean[k + 1]);
        self.mean_difference -= &self.predicted_mean[k + 1];
        let mean = &mut self.smoothed_mean[k];
        jt.tr_mul_to(&self.mean_difference, mean);
        *mean += &self.filtered_mean[k];
        // P_{k|n} = P_{k|k} + J (P_{k+1|n} − P_{k+1|k}) Jᵀ.
        self.difference.copy_from(&self.smoothed_covariance[k + 1]);
        self.difference -= &self.predicted_covariance[k + 1];
        jt.tr_mul_to(&self.difference, &mut self.product);
        let covariance = &mut self.smoothed_covariance[k];
        self.product.mul_to(jt, covariance);
        *covariance += &self.filtered_covariance[k];
        symmetrise(covariance);
        // Cov(s_{k+1}, s_k) = P_{k+1|n} Jᵀ.
        self.smoothed_covariance[k + 1].mul_to(jt, &mut self.smoothed_cross[k]);
        true
    }

    /// The Cholesky factor of P_{k|k−1} + jitter I, in the kept buffer (`None`, and the buffer
    /// lost, if it is not positive definite).
    fn factorise(
        &mut self,
        k: usize,
        jitter: f64,
    ) -> Option<nalgebra::Cholesky<f64, nalgebra::Dyn>> {
        resize_matrix(&mut self.factor, self.gain.nrows(), self.gain.nrows());
        self.factor.copy_from(&self.predicted_covariance[k]);
        for i in 0..self.factor.nrows() {
            self.factor[(i, i)] += jitter;
        }
        std::mem::replace(&mut self.factor, DMatrix::zeros(0, 0)).cholesky()
    }

    /// m_{k|n}, P_{k|n}.
    pub(crate) fn smoothed(&self, k: usize) -> (&DVector<f64>, &DMatrix<f64>) {
        (&self.smoothed_mean[k], &self.smoothed_covariance[k])
    }

    /// Cov(s_{k+1}, s_k | y_{0..n−1}).
    pub(crate) fn smoothed_cross(&self, k: usize) -> &DMatrix<f64> {
        &self.smoothed_cross[k]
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
