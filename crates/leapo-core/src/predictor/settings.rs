//! Settings of the LEAP-O predictor.

use serde::{Deserialize, Serialize};

use super::{Calibration, LinearDynamicsSettings, PredictorError, Propagation};
use crate::{InvalidSetting, chance::ConfidenceSchedule, gp::GpSettings, gru::GruSettings, nested};

/// The prior mean of the GP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeanFunction {
    /// A fitted constant until `gru_min_points` displacements, the GRU's output from then on
    /// (the paper's LEAP-O predictor).
    Gru,
    /// A fitted constant throughout (the paper's GP baseline).
    Constant,
    /// A fitted constant until `gru_min_points` displacements, then a linear dynamics of the
    /// velocity learned online ([`super::LinearDynamics`]): the default, more accurate than the
    /// GRU on every paper scenario and a quarter of its cost (README, Table I).
    #[default]
    LinearDynamics,
}

/// Settings of [`super::ObstaclePredictor`], with the paper's values as defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PredictorSettings {
    /// Horizon H, in steps. Default 8.
    pub horizon: usize,
    /// Step τ between predicted positions, in seconds. Default 0.1.
    pub dt: f64,
    /// Most displacements kept; older ones are dropped. Default 60.
    pub window: usize,
    /// n0: displacements needed before the learned mean (GRU or linear dynamics) replaces the
    /// constant mean. Default 9.
    pub gru_min_points: usize,
    /// The GP's prior mean. Default [`MeanFunction::LinearDynamics`].
    pub mean: MeanFunction,
    /// Variance propagation. Default [`Propagation::Joint`].
    pub propagation: Propagation,
    /// γ_i for the boxes. Default constant 0.95.
    pub confidence: ConfidenceSchedule,
    /// How the boxes are sized from the variance. Default [`Calibration::default`].
    pub calibration: Calibration,
    /// The hyperparameter fit.
    pub gp: GpSettings,
    /// The GRU and its online training.
    pub gru: GruSettings,
    /// The linear dynamics (with [`MeanFunction::LinearDynamics`]).
    pub linear_dynamics: LinearDynamicsSettings,
}

impl Default for PredictorSettings {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            window: 60,
            gru_min_points: 9,
            mean: MeanFunction::default(),
            propagation: Propagation::default(),
            confidence: ConfidenceSchedule::default(),
            calibration: Calibration::default(),
            gp: GpSettings::default(),
            gru: GruSettings::default(),
            linear_dynamics: LinearDynamicsSettings::default(),
        }
    }
}

fn invalid(
    field: &str,
    value: impl std::fmt::Display,
    reason: impl Into<String>,
) -> PredictorError {
    InvalidSetting::new(field, value, reason).into()
}

impl PredictorSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`PredictorError`] naming the first bad field.
    pub fn validate(&self) -> Result<(), PredictorError> {
        if self.horizon == 0 {
            return Err(invalid("horizon", self.horizon, "must be at least 1 step"));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(invalid("dt", self.dt, "must be finite and > 0"));
        }
        if self.window < 2 {
            return Err(invalid(
                "window",
                self.window,
                "must keep at least 2 displacements",
            ));
        }
        if self.mean != MeanFunction::Constant {
            if self.gru_min_points < 3 {
                return Err(invalid(
                    "gru_min_points",
                    self.gru_min_points,
                    "the learned mean needs at least 3 displacements",
                ));
            }
            if self.gru_min_points > self.window {
                return Err(invalid(
                    "gru_min_points",
                    self.gru_min_points,
                    format!(
                        "exceeds the window of {} displacements, so the learned mean would never run",
                        self.window
                    ),
                ));
            }
        }
        if let Calibration::MissFloor { window } = self.calibration
            && window < 5
        {
            return Err(invalid(
                "calibration.window",
                window,
                "must keep at least 5 misses",
            ));
        }
        self.confidence.validate()?;
        self.gp
            .validate()
            .map_err(nested("gp", PredictorError::InvalidSetting))?;
        self.gru
            .validate()
            .map_err(nested("gru", PredictorError::InvalidSetting))?;
        self.linear_dynamics
            .validate()
            .map_err(nested("linear_dynamics", PredictorError::InvalidSetting))?;
        Ok(())
    }
}
