//! Settings of the online GRU trainer.

use super::error::GruError;
use super::representation::Representation;
use crate::InvalidSetting;

/// Largest accepted `hidden` or `dense` width; guards against absurd
/// allocations from a mistyped configuration.
pub const MAX_WIDTH: usize = 1024;

/// Settings of [`OnlineGru`](super::OnlineGru) and its network.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GruSettings {
    /// Hidden-state size H_s of the GRU cell. Default 16.
    pub hidden: usize,
    /// Width D of the tanh dense layer after the cell. Default 16.
    pub dense: usize,
    /// Adam learning rate (step size in normalised parameter units). Default
    /// 0.002: with 5 epochs per update, larger steps fit the noise of the
    /// overlapping windows and predict worse.
    pub learning_rate: f64,
    /// Adam steps (full passes over the data window) per call to `update`.
    /// Default 5 (10 at half the learning rate is no better).
    pub epochs_per_update: usize,
    /// Largest Euclidean norm of the gradient fed to Adam; longer gradients
    /// are scaled down to this norm. `f64::INFINITY` disables clipping. Default 1.0.
    pub gradient_clip: f64,
    /// Seed of the ChaCha8 generator used for the initial parameters. Default 0.
    pub seed: u64,
    /// Residual output y_k = x_k + W_o d_k + b_o, so the network learns the
    /// change of displacement rather than the displacement: untrained, it
    /// continues the last input. Default `true`: the predictor feeds the GRU
    /// GP-smoothed displacements, where this predicted better (circle, 20
    /// seeds: mean table RMSE 0.98 m against 1.08 m without); on raw noisy
    /// displacements the skip passes the noise through and is worse.
    pub residual: bool,
    /// The coordinates the network reads and predicts in. Default
    /// [`Representation::HeadingFrame`].
    pub representation: Representation,
    /// Floor of the normalisation scale s, in metres per step; keeps s > 0
    /// for a standing obstacle. Default 1e-3.
    pub min_scale: f64,
}

impl Default for GruSettings {
    fn default() -> Self {
        Self {
            hidden: 16,
            dense: 16,
            learning_rate: 0.002,
            epochs_per_update: 5,
            gradient_clip: 1.0,
            seed: 0,
            residual: true,
            representation: Representation::HeadingFrame,
            min_scale: 1e-3,
        }
    }
}

impl GruSettings {
    /// Checks every field; the error names the first bad one.
    ///
    /// Requires 1 ≤ `hidden`, `dense` ≤ [`MAX_WIDTH`], a finite positive
    /// `learning_rate`, `epochs_per_update` ≥ 1, a positive (possibly infinite)
    /// `gradient_clip` and a finite positive `min_scale`.
    pub fn validate(&self) -> Result<(), GruError> {
        let bad = |field, value: &dyn std::fmt::Display, reason| {
            Err(InvalidSetting::new(field, value, reason).into())
        };
        if self.hidden == 0 || self.hidden > MAX_WIDTH {
            return bad("hidden", &self.hidden, "must be between 1 and MAX_WIDTH");
        }
        if self.dense == 0 || self.dense > MAX_WIDTH {
            return bad("dense", &self.dense, "must be between 1 and MAX_WIDTH");
        }
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return bad(
                "learning_rate",
                &self.learning_rate,
                "must be finite and positive",
            );
        }
        if self.epochs_per_update == 0 {
            return bad(
                "epochs_per_update",
                &self.epochs_per_update,
                "must be at least 1",
            );
        }
        if self.gradient_clip.is_nan() || self.gradient_clip <= 0.0 {
            return bad(
                "gradient_clip",
                &self.gradient_clip,
                "must be positive (infinity disables clipping)",
            );
        }
        if !(self.min_scale.is_finite() && self.min_scale > 0.0) {
            return bad("min_scale", &self.min_scale, "must be finite and positive");
        }
        Ok(())
    }
}
