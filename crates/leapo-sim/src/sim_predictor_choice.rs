//! The predictors a simulation can run: core's catalogue, and the oracle that reads the truth.

use leapo_core::{
    InvalidSetting,
    chance::ConfidenceSchedule,
    predictor::{Calibration, Predictor, PredictorChoice, PredictorError, Propagation},
};

use crate::{oracle::OraclePredictor, predictor_kind::PredictorKind, scenario::ObstacleSpec};

/// The complete settings of one simulated obstacle's predictor.
#[derive(Debug, Clone, PartialEq)]
pub enum SimPredictorChoice {
    /// A predictor of core's catalogue.
    Model(Box<PredictorChoice>),
    /// The oracle, which also needs the obstacle's true motion.
    Oracle {
        /// Horizon H.
        horizon: usize,
        /// Step τ, s.
        dt: f64,
        /// γ_i.
        confidence: ConfidenceSchedule,
    },
}

impl SimPredictorChoice {
    /// Predictor `kind` with the members' settings of `catalogue` (whose own kind gives way to
    /// `kind`); the oracle takes its horizon H, step τ and γ_i.
    pub fn new(kind: PredictorKind, catalogue: PredictorChoice) -> Self {
        match kind.model() {
            Some(model) => Self::Model(Box::new(PredictorChoice {
                kind: model,
                ..catalogue
            })),
            None => Self::Oracle {
                horizon: catalogue.horizon(),
                dt: catalogue.dt(),
                confidence: catalogue.confidence(),
            },
        }
    }

    /// Which predictor.
    pub fn kind(&self) -> PredictorKind {
        match self {
            Self::Model(choice) => PredictorKind::from(choice.kind),
            Self::Oracle { .. } => PredictorKind::Oracle,
        }
    }

    /// The same predictor with box calibration `calibration` (where it has one).
    pub fn with_calibration(self, calibration: Calibration) -> Self {
        self.map_model(|c| c.with_calibration(calibration))
    }

    /// The same predictor with variance propagation `propagation` (GP-based kinds).
    pub fn with_propagation(self, propagation: Propagation) -> Self {
        self.map_model(|c| c.with_propagation(propagation))
    }

    /// The same predictor with the GRU's initial weights drawn from `seed` (GP-based kinds).
    pub fn with_seed(self, seed: u64) -> Self {
        self.map_model(|c| c.with_seed(seed))
    }

    fn map_model(self, f: impl FnOnce(PredictorChoice) -> PredictorChoice) -> Self {
        match self {
            Self::Model(choice) => Self::Model(Box::new(f(*choice))),
            oracle @ Self::Oracle { .. } => oracle,
        }
    }

    /// A fresh predictor; `spec` is the obstacle's true motion, which only the oracle reads
    /// (`None` outside a simulation).
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting, or for the oracle without `spec`.
    pub fn build(&self, spec: Option<&ObstacleSpec>) -> Result<Box<dyn Predictor>, PredictorError> {
        match self {
            Self::Model(choice) => choice.build(),
            Self::Oracle {
                horizon,
                dt,
                confidence,
            } => {
                confidence.validate()?;
                let spec = spec.ok_or_else(|| {
                    PredictorError::from(InvalidSetting::new(
                        "predictor",
                        "oracle",
                        "needs the obstacle's true motion (simulation only)",
                    ))
                })?;
                Ok(Box::new(OraclePredictor::new(
                    spec.clone(),
                    *horizon,
                    *dt,
                    *confidence,
                )))
            }
        }
    }
}
