//! The settings every predictor of a simulated run shares, and the predictor they build.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        Calibration, Predictor, PredictorChoice, PredictorError, PredictorPreset, Propagation,
    },
};

use crate::{
    predictor_kind::PredictorKind, scenario::ObstacleSpec, sim_predictor_choice::SimPredictorChoice,
};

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
        let catalogue = PredictorChoice::preset(
            Default::default(),
            PredictorPreset::Core,
            self.horizon,
            self.dt,
            self.confidence,
        );
        SimPredictorChoice::new(self.kind, catalogue)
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
