//! Settings of the LEAP-O predictor.

use serde::{Deserialize, Serialize};

use super::{Calibration, LinearDynamicsSettings, PredictorError, Propagation, Symmetry};
use crate::{InvalidSetting, chance::ConfidenceSchedule, gp::GpSettings, gru::GruSettings, nested};

/// The prior mean of the GP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeanFunction {
    /// The constant mean ([`ConstantMean`]) until `gru_min_points` displacements, the GRU's
    /// output from then on (the paper's LEAP-O predictor).
    Gru,
    /// The constant mean ([`ConstantMean`]) throughout (the paper's GP baseline).
    Constant,
    /// The constant-mean GP until `gru_min_points` displacements; from then on a linear
    /// dynamics of a latent velocity learned online ([`super::LinearDynamics`], its Kalman
    /// filter's prediction), averaged with the constant-mean GP's by their recent misses. The
    /// default: the most accurate model-free mean on the paper scenarios (README, Table I).
    #[default]
    LinearDynamics,
}

/// The prior mean of the constant-mean GP (the prediction until n0, the GP baseline's
/// throughout, and the GRU's smoother).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConstantMean {
    /// Zero, the standard GP prior: away from the data the velocity reverts to rest, at the
    /// pace of the length scale. The default: on a turn the window's mean velocity points
    /// inside the turn, and the fitted constant pulls the extrapolation towards it (README,
    /// Table I: `gp` circle 0.69 m with zero, 0.73 m fitted, both with the default prior).
    #[default]
    Zero,
    /// A constant fitted by generalised least squares.
    Fitted,
}

/// Settings of [`super::ObstaclePredictor`], with the paper's values as defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PredictorSettings {
    /// Horizon H, in steps. Default 8. Not a settings-file field: whoever builds the
    /// predictor sets it (a navigator from its planner's H).
    #[serde(skip)]
    pub horizon: usize,
    /// Step τ between predicted positions, in seconds. Default 0.1. Not a settings-file field, as `horizon`.
    #[serde(skip)]
    pub dt: f64,
    /// Most displacements kept; older ones are dropped. Default 60.
    pub window: usize,
    /// n0: displacements needed before the learned mean (GRU or linear dynamics) replaces the
    /// constant mean. Default 9.
    pub gru_min_points: usize,
    /// The GP's prior mean. Default [`MeanFunction::LinearDynamics`]. Not read from settings
    /// files: there the predictor's kind decides it ([`super::PredictorChoice`]).
    #[serde(skip)]
    pub mean: MeanFunction,
    /// The constant-mean GP's constant. Default [`ConstantMean::Zero`].
    pub constant_mean: ConstantMean,
    /// Variance propagation. Default [`Propagation::Joint`].
    pub propagation: Propagation,
    /// γ_i for the boxes. Default constant 0.95.
    pub confidence: ConfidenceSchedule,
    /// How the boxes are sized from the variance. Default [`Calibration::default`].
    pub calibration: Calibration,
    /// Realised predictions per horizon step that weigh the constant-mean GP against the
    /// linear dynamics ([`MeanFunction::LinearDynamics`] averages the two). Default 25.
    pub model_window: usize,
    /// The hyperparameter fit.
    pub gp: GpSettings,
    /// The GRU and its online training.
    pub gru: GruSettings,
    /// The candidate linear dynamics (with [`MeanFunction::LinearDynamics`]), averaged by
    /// their recent misses when there are several. Default: the general dynamics of order 2
    /// alone ([`LinearDynamicsSettings::default`]); [`rotation_and_general_dynamics`] is the
    /// measured alternative (README, "What the default predictor is").
    pub linear_dynamics: Vec<LinearDynamicsSettings>,
}

impl Default for PredictorSettings {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            window: 60,
            gru_min_points: 9,
            mean: MeanFunction::default(),
            constant_mean: ConstantMean::default(),
            propagation: Propagation::default(),
            confidence: ConfidenceSchedule::default(),
            calibration: Calibration::default(),
            model_window: 25,
            gp: GpSettings::default(),
            gru: GruSettings::default(),
            linear_dynamics: vec![LinearDynamicsSettings::default()],
        }
    }
}

/// Candidates for [`PredictorSettings::linear_dynamics`], simplest first: the dynamics that
/// commute with rotations, of order 1 (2 coefficients: a turn and a speed change, learned from
/// a short window), and the general dynamics of order 2 (8 coefficients: also an oscillation
/// along one axis, learned from a longer one). More accurate than the default on the paper's
/// circle and two-obstacle scenarios, slightly less on the four held-out ones, and in the
/// closed loop no better (README): an option, not the default.
pub fn rotation_and_general_dynamics() -> Vec<LinearDynamicsSettings> {
    vec![
        LinearDynamicsSettings {
            order: 1,
            symmetry: Symmetry::Rotation,
            ..LinearDynamicsSettings::default()
        },
        LinearDynamicsSettings::default(),
    ]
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
        self.calibration.validate()?;
        if self.model_window < 5 {
            return Err(invalid(
                "model_window",
                self.model_window,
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
        if self.linear_dynamics.is_empty() {
            return Err(invalid(
                "linear_dynamics",
                "[]",
                "must hold at least one dynamics",
            ));
        }
        for (i, dynamics) in self.linear_dynamics.iter().enumerate() {
            let field = format!("linear_dynamics[{i}]");
            dynamics
                .validate()
                .map_err(nested(&field, PredictorError::InvalidSetting))?;
        }
        Ok(())
    }
}
