//! Choosing a predictor by name.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        Calibration, ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
        CoordinatedTurnSettings, MeanFunction, ObstaclePredictor, Predictor, PredictorBank,
        PredictorBankSettings, PredictorError, PredictorSettings, PredictorStats, Propagation,
    },
};
use serde::{Deserialize, Serialize};

use crate::{AnyPredictorSettings, OraclePredictor, scenario::ObstacleSpec};

/// The predictors the simulator can run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PredictorKind {
    /// LEAP-O with the learned linear dynamics of the velocity, averaged with the GP.
    Lds,
    /// LEAP-O: GP whose mean is the online GRU.
    Gru,
    /// The paper's baseline: GP with a constant mean ([`leapo_core::predictor::ConstantMean`]).
    Gp,
    /// Constant velocity, variance from its own past misses.
    Cv,
    /// Coordinated-turn extended Kalman filter (knows that vehicles turn at a steady rate).
    Ct,
    /// Knows the noise-free motion (simulation only).
    Oracle,
    /// `lds`, `ct` and `cv` mixed by their model probabilities ([`PredictorBank`]).
    Bank,
}

impl PredictorKind {
    /// Every kind, in report order.
    pub const ALL: [Self; 7] = [
        Self::Lds,
        Self::Gru,
        Self::Gp,
        Self::Cv,
        Self::Ct,
        Self::Oracle,
        Self::Bank,
    ];

    /// Its name on the command line and in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }
}

/// What every predictor of a run shares.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictorConfig {
    /// Which predictor.
    pub kind: PredictorKind,
    /// Horizon H.
    pub horizon: usize,
    /// Step τ, s.
    pub dt: f64,
    /// Variance propagation (GP-based kinds).
    pub propagation: Propagation,
    /// γ_i.
    pub confidence: ConfidenceSchedule,
    /// Box calibration (GP-based kinds and the coordinated-turn filter).
    pub calibration: Calibration,
    /// Seed of the GRU's initial weights.
    pub seed: u64,
}

impl PredictorConfig {
    /// The complete settings of the configured predictor: the core defaults with the shared
    /// values set.
    pub fn settings(&self) -> AnyPredictorSettings {
        let leapo = |mean| {
            let mut s = PredictorSettings {
                horizon: self.horizon,
                dt: self.dt,
                mean,
                propagation: self.propagation,
                confidence: self.confidence,
                calibration: self.calibration,
                ..PredictorSettings::default()
            };
            s.gru.seed = self.seed;
            AnyPredictorSettings::Gp(Box::new(s))
        };
        let ct = CoordinatedTurnSettings {
            horizon: self.horizon,
            dt: self.dt,
            confidence: self.confidence,
            calibration: self.calibration,
            ..CoordinatedTurnSettings::default()
        };
        let cv = ConstantVelocitySettings {
            horizon: self.horizon,
            dt: self.dt,
            confidence: self.confidence,
            ..ConstantVelocitySettings::default()
        };
        match self.kind {
            PredictorKind::Lds => leapo(MeanFunction::LinearDynamics),
            PredictorKind::Gru => leapo(MeanFunction::Gru),
            PredictorKind::Gp => leapo(MeanFunction::Constant),
            PredictorKind::Cv => AnyPredictorSettings::Cv(cv),
            PredictorKind::Ct => AnyPredictorSettings::Ct(ct),
            PredictorKind::Oracle => AnyPredictorSettings::Oracle {
                horizon: self.horizon,
                dt: self.dt,
                confidence: self.confidence,
            },
            PredictorKind::Bank => {
                let AnyPredictorSettings::Gp(lds) = leapo(MeanFunction::LinearDynamics) else {
                    unreachable!("leapo() makes GP-based settings")
                };
                AnyPredictorSettings::Bank(Box::new(PredictorBankSettings {
                    horizon: self.horizon,
                    dt: self.dt,
                    confidence: self.confidence,
                    calibration: self.calibration,
                    lds: *lds,
                    ct,
                    cv,
                    ..PredictorBankSettings::default()
                }))
            }
        }
    }

    /// A fresh predictor for obstacle `spec`: its true motion, which only the oracle reads
    /// (`None` outside a simulation).
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting, or for the oracle without `spec`.
    pub fn build(&self, spec: Option<&ObstacleSpec>) -> Result<Box<dyn Predictor>, PredictorError> {
        self.settings().build(spec)
    }

    /// As [`Self::build`], as a [`SimPredictor`] that also reports the model's statistics.
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting.
    pub fn build_sim(
        &self,
        spec: Option<&ObstacleSpec>,
    ) -> Result<Box<dyn SimPredictor>, PredictorError> {
        self.settings().build_sim(spec)
    }
}

/// A [`Predictor`] that can also say what its last update did (for run records).
pub trait SimPredictor: Predictor {
    /// The model's statistics after the last update, where the predictor has any.
    fn model_stats(&self) -> Option<PredictorStats> {
        None
    }
}

impl SimPredictor for ObstaclePredictor {
    fn model_stats(&self) -> Option<PredictorStats> {
        self.stats().copied()
    }
}

impl SimPredictor for ConstantVelocityPredictor {}

impl SimPredictor for CoordinatedTurnPredictor {}

impl SimPredictor for OraclePredictor {}

impl SimPredictor for PredictorBank {}
