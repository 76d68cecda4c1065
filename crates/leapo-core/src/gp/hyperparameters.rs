//! GP hyperparameters and their bounds.

use serde::{Deserialize, Serialize};

use super::{GpError, SquaredExponential};
use crate::InvalidSetting;

/// Hyperparameters of one axis' GP: squared-exponential kernel plus Gaussian noise.
///
/// The GP models the obstacle's velocity along one axis (displacement per step divided by the
/// step), so the variances are in (m/s)² and the length scale in seconds, whatever the step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GpHyperparameters {
    /// Signal variance σ_f², (m/s)².
    pub signal_variance: f64,
    /// Length scale ℓ, seconds.
    pub length_scale: f64,
    /// Noise variance σ², (m/s)².
    pub noise_variance: f64,
}

impl Default for GpHyperparameters {
    /// σ_f² = 25 (m/s)², ℓ = 1 s, σ² = 1 (m/s)²: the start of every first fit, the fallback
    /// start, and the prior while there are too few points to fit. σ_f = 5 m/s says "it may be
    /// moving at a few m/s in any direction", so the first boxes after a detection are wide.
    fn default() -> Self {
        Self {
            signal_variance: 25.0,
            length_scale: 1.0,
            noise_variance: 1.0,
        }
    }
}

impl GpHyperparameters {
    /// The kernel these hyperparameters define.
    pub fn kernel(&self) -> SquaredExponential {
        SquaredExponential {
            signal_variance: self.signal_variance,
            length_scale: self.length_scale,
        }
    }

    /// (log σ_f², log ℓ, log σ²): the space the fit works in.
    pub fn to_log(&self) -> [f64; 3] {
        [
            self.signal_variance.ln(),
            self.length_scale.ln(),
            self.noise_variance.ln(),
        ]
    }

    /// Inverse of [`Self::to_log`].
    pub fn from_log(x: &[f64; 3]) -> Self {
        Self {
            signal_variance: x[0].exp(),
            length_scale: x[1].exp(),
            noise_variance: x[2].exp(),
        }
    }

    /// Checks that every value is finite and positive.
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self, name: &'static str) -> Result<(), GpError> {
        for (field, v) in [
            ("signal_variance", self.signal_variance),
            ("length_scale", self.length_scale),
            ("noise_variance", self.noise_variance),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(InvalidSetting::new(
                    format!("{name}.{field}"),
                    v,
                    "must be finite and > 0",
                )
                .into());
            }
        }
        Ok(())
    }
}

/// Box bounds on the hyperparameters; the fit stays inside them (in log space).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GpBounds {
    /// Smallest allowed values.
    pub lower: GpHyperparameters,
    /// Largest allowed values.
    pub upper: GpHyperparameters,
}

impl Default for GpBounds {
    /// σ_f² ∈ [1e-4, 1e3] (m/s)², ℓ ∈ [0.1, 100] s, σ² ∈ [1e-4, 1e2] (m/s)².
    fn default() -> Self {
        Self {
            lower: GpHyperparameters {
                signal_variance: 1e-4,
                length_scale: 0.1,
                noise_variance: 1e-4,
            },
            upper: GpHyperparameters {
                signal_variance: 1e3,
                length_scale: 100.0,
                noise_variance: 1e2,
            },
        }
    }
}

impl GpBounds {
    /// Checks that both ends are valid and `lower <= upper` field by field.
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] naming the bad field.
    pub fn validate(&self) -> Result<(), GpError> {
        self.lower.validate("bounds.lower")?;
        self.upper.validate("bounds.upper")?;
        let names = ["signal_variance", "length_scale", "noise_variance"];
        let values = |h: &GpHyperparameters| [h.signal_variance, h.length_scale, h.noise_variance];
        let (lo, hi) = (values(&self.lower), values(&self.upper));
        for i in 0..3 {
            if lo[i] > hi[i] {
                return Err(InvalidSetting::new(
                    format!("bounds.lower.{}", names[i]),
                    lo[i],
                    format!("exceeds bounds.upper.{} = {}", names[i], hi[i]),
                )
                .into());
            }
        }
        Ok(())
    }

    /// Projects `h` into the box.
    ///
    /// Never panics: on bounds that fail [`Self::validate`] (inverted, NaN) each value is taken
    /// to at least its lower and then to at most its upper bound, skipping a NaN bound.
    pub fn clamp(&self, h: GpHyperparameters) -> GpHyperparameters {
        // `f64::clamp` panics on inverted or NaN bounds; max/min ignore a NaN operand.
        let project = |v: f64, lo: f64, hi: f64| v.max(lo).min(hi);
        GpHyperparameters {
            signal_variance: project(
                h.signal_variance,
                self.lower.signal_variance,
                self.upper.signal_variance,
            ),
            length_scale: project(
                h.length_scale,
                self.lower.length_scale,
                self.upper.length_scale,
            ),
            noise_variance: project(
                h.noise_variance,
                self.lower.noise_variance,
                self.upper.noise_variance,
            ),
        }
    }
}
