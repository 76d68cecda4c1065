//! Choosing a simulated obstacle's predictor by name.

use leapo_core::predictor;
use serde::{Deserialize, Serialize};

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
