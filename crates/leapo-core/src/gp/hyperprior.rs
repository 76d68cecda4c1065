//! A log-normal prior on the hyperparameters, turning the maximum-likelihood fit into a MAP fit.

use serde::{Deserialize, Serialize};

use super::{GpError, GpHyperparameters};
use crate::InvalidSetting;

/// Independent log-normal priors: log θ_j ~ N(log m_j, s_j²) for θ = (σ_f², ℓ, σ²).
///
/// Maximum likelihood on the 10-20 points after a detection puts ℓ at 0.7-1.1 s, too short for a
/// vehicle's velocity, and then follows the noise. The prior adds ½ Σ_j ((log θ_j − log m_j)/s_j)²
/// to the NLL: with few points the fit stays near the median, and the data pull it away only as
/// they accumulate. An infinite `log_std` leaves that hyperparameter to the likelihood alone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GpHyperprior {
    /// The medians m. Default σ_f² = 25 (m/s)², ℓ = 2 s, σ² = 1 (m/s)².
    pub median: GpHyperparameters,
    /// The standard deviations s of the logs, by hyperparameter (each a number, not a variance).
    /// Default 0.2 for σ_f² and σ² (a factor 1.2 either way within one s) and 0.1 for ℓ
    /// (1.8-2.2 s): nearly fixed hyperparameters, which predict better than a looser prior on
    /// the short windows after a detection (README, Table I).
    pub log_std: GpHyperparameters,
}

impl Default for GpHyperprior {
    fn default() -> Self {
        Self {
            median: GpHyperparameters {
                signal_variance: 25.0,
                length_scale: 2.0,
                noise_variance: 1.0,
            },
            log_std: GpHyperparameters {
                signal_variance: 0.2,
                length_scale: 0.1,
                noise_variance: 0.2,
            },
        }
    }
}

impl GpHyperprior {
    /// Checks that the medians are finite and positive and every spread is positive (∞ allowed).
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), GpError> {
        self.median.validate("prior.median")?;
        for (field, s) in [
            ("signal_variance", self.log_std.signal_variance),
            ("length_scale", self.log_std.length_scale),
            ("noise_variance", self.log_std.noise_variance),
        ] {
            if s.is_nan() || s <= 0.0 {
                return Err(InvalidSetting::new(
                    format!("prior.log_std.{field}"),
                    s,
                    "must be > 0 (infinity for no prior)",
                )
                .into());
            }
        }
        Ok(())
    }

    /// The negative log prior density (up to a constant) at log-space point `x` and its gradient.
    pub fn penalty(&self, x: &[f64; 3]) -> (f64, [f64; 3]) {
        let median = self.median.to_log();
        let spread = [
            self.log_std.signal_variance,
            self.log_std.length_scale,
            self.log_std.noise_variance,
        ];
        let mut value = 0.0;
        let gradient = std::array::from_fn(|i| {
            let precision = 1.0 / (spread[i] * spread[i]);
            let d = x[i] - median[i];
            value += 0.5 * precision * d * d;
            precision * d
        });
        (value, gradient)
    }
}
