//! The confidence γ_i at each horizon step.

use serde::{Deserialize, Serialize};

use super::ChanceError;

/// γ_i for i = 1..H: constant, or decaying so that near steps are held to a higher confidence
/// than far ones (paper Sec. V-A: the far steps are planned again with more data).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ConfidenceSchedule {
    /// γ_i = γ for every step.
    Constant(f64),
    /// γ_i falls linearly from `first` at i = 1 to `last` at i = H.
    Linear {
        /// γ_1.
        first: f64,
        /// γ_H, at most `first`.
        last: f64,
    },
}

impl Default for ConfidenceSchedule {
    /// γ_i = 0.95, the paper's setting.
    fn default() -> Self {
        Self::Constant(0.95)
    }
}

fn check(field: &'static str, value: f64) -> Result<(), ChanceError> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(ChanceError::ConfidenceOutOfRange { field, value })
    }
}

impl ConfidenceSchedule {
    /// Checks that every level lies in (0, 1) and that a decaying schedule decays.
    ///
    /// # Errors
    /// [`ChanceError`] naming the bad level.
    pub fn validate(&self) -> Result<(), ChanceError> {
        match *self {
            Self::Constant(g) => check("confidence", g),
            Self::Linear { first, last } => {
                check("first", first)?;
                check("last", last)?;
                if last > first {
                    return Err(ChanceError::NotDecaying { first, last });
                }
                Ok(())
            }
        }
    }

    /// γ_i for step `i` in 1..=`horizon`.
    pub fn at(&self, i: usize, horizon: usize) -> f64 {
        match *self {
            Self::Constant(g) => g,
            Self::Linear { first, last } => {
                if horizon <= 1 {
                    first
                } else {
                    let s = (i.clamp(1, horizon) - 1) as f64 / (horizon - 1) as f64;
                    first + s * (last - first)
                }
            }
        }
    }
}
