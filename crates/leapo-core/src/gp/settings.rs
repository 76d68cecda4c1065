//! Settings of the hyperparameter fit.

use serde::{Deserialize, Serialize};

use super::{GpBounds, GpError, GpHyperparameters, GpHyperprior};
use crate::InvalidSetting;

/// How the GP hyperparameters are fitted at every new measurement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GpSettings {
    /// Start of the first fit, and the fallback start when the warm-started fit is poor.
    /// Default: [`GpHyperparameters::default`].
    pub initial: GpHyperparameters,
    /// Bounds of the fit. Default: [`GpBounds::default`].
    pub bounds: GpBounds,
    /// Prior on the hyperparameters: `Some` fits the MAP point, `None` maximum likelihood
    /// (`prior = "none"` in a settings file). Default `Some(`[`GpHyperprior::default`]`)`.
    #[serde(with = "crate::explicit_none")]
    pub prior: Option<GpHyperprior>,
    /// Largest number of quasi-Newton iterations per fit. Default 30.
    pub max_iterations: usize,
    /// The fit stops when the projected gradient of the NLL in log space is below this
    /// (∞-norm). Default 1e-2.
    pub gradient_tolerance: f64,
    /// Below this many points the marginal likelihood is degenerate: the start is kept
    /// instead of fitted. Default 8.
    pub min_points_to_fit: usize,
}

impl Default for GpSettings {
    fn default() -> Self {
        Self {
            initial: GpHyperparameters::default(),
            bounds: GpBounds::default(),
            prior: Some(GpHyperprior::default()),
            max_iterations: 30,
            gradient_tolerance: 1e-2,
            min_points_to_fit: 8,
        }
    }
}

impl GpSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GpError> {
        self.initial.validate("initial")?;
        self.bounds.validate()?;
        if let Some(prior) = &self.prior {
            prior.validate()?;
        }
        if self.max_iterations == 0 {
            return Err(InvalidSetting::new("max_iterations", 0, "must be at least 1").into());
        }
        if !(self.gradient_tolerance.is_finite() && self.gradient_tolerance > 0.0) {
            return Err(InvalidSetting::new(
                "gradient_tolerance",
                self.gradient_tolerance,
                "must be finite and > 0",
            )
            .into());
        }
        Ok(())
    }
}
