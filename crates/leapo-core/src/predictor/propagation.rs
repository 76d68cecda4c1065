//! From the posterior over future displacements to the distribution of future positions.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::PredictorError;

/// How per-step displacement uncertainty accumulates into position uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Propagation {
    /// The paper's (12): v_{i+1} = v_i + v(t_i) + σ², as if the steps were independent.
    Independent,
    /// Exact: v_i = 1ᵀ(Σ_{1..i} + σ²I)1 from the joint posterior covariance Σ of the future
    /// displacements. Positively correlated steps make this larger than `Independent`; it is the
    /// calibrated one (see the README's coverage table).
    #[default]
    Joint,
}

impl Propagation {
    /// Cumulative mean displacement and position variance at steps 1..H for one axis.
    ///
    /// `velocity_mean` and `velocity_covariance` are the GP posterior of the latent velocity at
    /// the H future step times, `noise_variance` its noise σ², `dt` the step: one step's
    /// displacement is the velocity times `dt`.
    ///
    /// # Errors
    /// [`PredictorError::CovarianceShape`] unless the covariance is H×H for a mean of length H.
    pub fn propagate_axis(
        &self,
        velocity_mean: &DVector<f64>,
        velocity_covariance: &DMatrix<f64>,
        noise_variance: f64,
        dt: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), PredictorError> {
        let h = velocity_mean.len();
        if velocity_covariance.shape() != (h, h) {
            return Err(PredictorError::CovarianceShape {
                expected: h,
                rows: velocity_covariance.nrows(),
                cols: velocity_covariance.ncols(),
            });
        }
        let mut mean = Vec::with_capacity(h);
        let mut variance = Vec::with_capacity(h);
        self.propagate_axis_with(
            velocity_mean.as_slice(),
            velocity_covariance.as_slice(),
            noise_variance,
            dt,
            |_, m, v| {
                mean.push(m);
                variance.push(v);
            },
        );
        Ok((mean, variance))
    }

    /// [`Self::propagate_axis`] on slices (the covariance H×H, symmetric), handing step i's
    /// mean displacement and variance to `emit(i, mean, variance)` for i = 0..H−1 in order.
    pub(crate) fn propagate_axis_with(
        &self,
        velocity_mean: &[f64],
        velocity_covariance: &[f64],
        noise_variance: f64,
        dt: f64,
        mut emit: impl FnMut(usize, f64, f64),
    ) {
        let h = velocity_mean.len();
        let covariance = |i: usize, j: usize| velocity_covariance[i + j * h];
        let dt2 = dt * dt;
        let (mut m, mut v) = (0.0, 0.0);
        for i in 0..h {
            m += velocity_mean[i] * dt;
            v += match self {
                Self::Independent => covariance(i, i) + noise_variance,
                // 1ᵀΣ_{1..i+1}1 − 1ᵀΣ_{1..i}1 = Σ_ii + 2 Σ_{j<i} Σ_ij.
                Self::Joint => {
                    let cross: f64 = (0..i).map(|j| covariance(i, j)).sum();
                    covariance(i, i) + 2.0 * cross + noise_variance
                }
            } * dt2;
            // A sum of covariance terms can round below zero; a variance cannot.
            emit(i, m, if v < 0.0 { 0.0 } else { v });
        }
    }
}
