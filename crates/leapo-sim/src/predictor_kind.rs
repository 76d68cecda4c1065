//! Choosing a simulated obstacle's predictor by name.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{self, Calibration, Predictor, PredictorError, PredictorPreset, Propagation},
};
use serde::{Deserialize, Serialize};

use crate::{SimPredictorChoice, scenario::ObstacleSpec};

/// The predictors the simulator can run: core's catalogue
/// ([`leapo_core::predictor::PredictorKind`]) and the oracle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PredictorKind {
    /// [`predictor::PredictorKind::Lds`].
    Lds,
    /// [`predictor::PredictorKind::Gru`].
    Gru,
    /// [`predictor::PredictorKind::Gp`].
    Gp,
    /// [`predictor::PredictorKind::Cv`].
    Cv,
    /// [`predictor::PredictorKind::Ct`].
    Ct,
    /// [`predictor::PredictorKind::Bank`].
    Bank,
    /// Knows the noise-free motion (simulation only).
    Oracle,
}

impl PredictorKind {
    /// Every kind, in report order.
    pub const ALL: [Self; 7] = [
        Self::Lds,
        Self::Gru,
        Self::Gp,
        Self::Cv,
        Self::Ct,
        Self::Bank,
        Self::Oracle,
    ];

    /// Its name on the command line and in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }

    /// The catalogue's predictor of this name (`None` for the oracle).
    pub fn model(self) -> Option<predictor::PredictorKind> {
        predictor::PredictorKind::ALL
            .into_iter()
            .find(|&kind| Self::from(kind) == self)
    }
}

impl From<predictor::PredictorKind> for PredictorKind {
    fn from(kind: predictor::PredictorKind) -> Self {
        match kind {
            predictor::PredictorKind::Lds => Self::Lds,
            predictor::PredictorKind::Gru => Self::Gru,
            predictor::PredictorKind::Gp => Self::Gp,
            predictor::PredictorKind::Cv => Self::Cv,
            predictor::PredictorKind::Ct => Self::Ct,
            predictor::PredictorKind::Bank => Self::Bank,
        }
    }
}

/// What every predictor of a simulated run shares.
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
    /// The complete settings of the configured predictor: the core preset with the shared
    /// values set.
    pub fn settings(&self) -> SimPredictorChoice {
        SimPredictorChoice::preset(
            self.kind,
            PredictorPreset::Core,
            self.horizon,
            self.dt,
            self.confidence,
        )
        .with_propagation(self.propagation)
        .with_calibration(self.calibration)
        .with_seed(self.seed)
    }

    /// A fresh predictor for obstacle `spec`: its true motion, which only the oracle reads
    /// (`None` outside a simulation).
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting, or for the oracle without `spec`.
    pub fn build(&self, spec: Option<&ObstacleSpec>) -> Result<Box<dyn Predictor>, PredictorError> {
        self.settings().build(spec)
    }
}
