//! Building a predictor of any kind from its resolved settings: the one builder behind
//! [`PredictorConfig::build`](crate::PredictorConfig::build) and `eval-tracks`.

use leapo_core::{
    InvalidSetting,
    chance::ConfidenceSchedule,
    predictor::{
        ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
        CoordinatedTurnSettings, ObstaclePredictor, Predictor, PredictorBank,
        PredictorBankSettings, PredictorError, PredictorSettings,
    },
};

use crate::{OraclePredictor, SimPredictor, scenario::ObstacleSpec};

/// The complete settings of one predictor, of any kind the simulator runs.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyPredictorSettings {
    /// LEAP-O or the GP baseline ([`ObstaclePredictor`]; the mean function tells them apart).
    Gp(Box<PredictorSettings>),
    /// Constant velocity.
    Cv(ConstantVelocitySettings),
    /// Coordinated turn.
    Ct(CoordinatedTurnSettings),
    /// The bank of `lds`, `ct` and `cv`.
    Bank(Box<PredictorBankSettings>),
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

impl AnyPredictorSettings {
    /// A fresh predictor; `spec` is the obstacle's true motion, which only the oracle reads
    /// (`None` outside a simulation).
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting, or for the oracle without `spec`.
    pub fn build(&self, spec: Option<&ObstacleSpec>) -> Result<Box<dyn Predictor>, PredictorError> {
        Ok(match self.build_concrete(spec)? {
            Built::Gp(p) => p,
            Built::Cv(p) => Box::new(p),
            Built::Ct(p) => Box::new(p),
            Built::Bank(p) => p,
            Built::Oracle(p) => Box::new(p),
        })
    }

    /// As [`Self::build`], as a [`SimPredictor`] that also reports the model's statistics.
    ///
    /// # Errors
    /// As [`Self::build`].
    pub fn build_sim(
        &self,
        spec: Option<&ObstacleSpec>,
    ) -> Result<Box<dyn SimPredictor>, PredictorError> {
        Ok(match self.build_concrete(spec)? {
            Built::Gp(p) => p,
            Built::Cv(p) => Box::new(p),
            Built::Ct(p) => Box::new(p),
            Built::Bank(p) => p,
            Built::Oracle(p) => Box::new(p),
        })
    }

    fn build_concrete(&self, spec: Option<&ObstacleSpec>) -> Result<Built, PredictorError> {
        Ok(match self {
            Self::Gp(s) => Built::Gp(Box::new(ObstaclePredictor::new(PredictorSettings::clone(
                s,
            ))?)),
            Self::Cv(s) => Built::Cv(ConstantVelocityPredictor::new(s.clone())?),
            Self::Ct(s) => Built::Ct(CoordinatedTurnPredictor::new(s.clone())?),
            Self::Bank(s) => Built::Bank(Box::new(PredictorBank::new(
                PredictorBankSettings::clone(s),
            )?)),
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
                Built::Oracle(OraclePredictor::new(
                    spec.clone(),
                    *horizon,
                    *dt,
                    *confidence,
                ))
            }
        })
    }
}

/// A built predictor, before it is boxed as the trait the caller asked for.
enum Built {
    Gp(Box<ObstaclePredictor>),
    Cv(ConstantVelocityPredictor),
    Ct(CoordinatedTurnPredictor),
    Bank(Box<PredictorBank>),
    Oracle(OraclePredictor),
}
