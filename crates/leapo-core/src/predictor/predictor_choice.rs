//! The predictor catalogue: every predictor by name, with its settings, and one way to build it.

use serde::{Deserialize, Serialize};

use super::{
    Calibration, ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
    CoordinatedTurnSettings, MeanFunction, ObstaclePredictor, Predictor, PredictorBank,
    PredictorBankSettings, PredictorError, PredictorPreset, PredictorSettings, Propagation,
    pedestrian_ct_settings, pedestrian_cv_settings, pedestrian_settings,
};
use crate::{chance::ConfidenceSchedule, nested};

/// The predictors of the catalogue, by name: what `--predictor` and `kind = "..."` accept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PredictorKind {
    /// LEAP-O with the learned linear dynamics of the velocity as the GP's mean
    /// ([`MeanFunction::LinearDynamics`]); the default.
    #[default]
    Lds,
    /// LEAP-O as the paper states it: the GP's mean is the online GRU ([`MeanFunction::Gru`]).
    Gru,
    /// The paper's baseline: the GP with a constant mean ([`MeanFunction::Constant`]).
    Gp,
    /// Constant velocity, its variance from its own past misses.
    Cv,
    /// The coordinated-turn extended Kalman filter (a steady turn rate in its state).
    Ct,
    /// `lds`, `ct` and `cv` mixed by their model probabilities ([`PredictorBank`]).
    Bank,
}

impl PredictorKind {
    /// Every kind, in report order.
    pub const ALL: [Self; 6] = [
        Self::Lds,
        Self::Gru,
        Self::Gp,
        Self::Cv,
        Self::Ct,
        Self::Bank,
    ];
}

/// The chosen member's settings (a GP-based kind's with the mean function it sets).
enum Member<'a> {
    Gp(&'a PredictorSettings, MeanFunction),
    Cv(&'a ConstantVelocitySettings),
    Ct(&'a CoordinatedTurnSettings),
    Bank(&'a PredictorBankSettings),
}

/// The predictor of every track, with its complete settings: the catalogue's members' settings
/// side by side and the `kind` that picks one, so that a settings file says `kind = "ct"` and
/// tunes any member (`[predictor.ct]`, `[predictor.leapo.gp.initial]`) by its full path.
/// [`PredictorChoice::preset`] gives the bank's members the same settings as the others.
///
/// For the GP-based kinds (`lds`, `gru`, `gp`) the kind decides the mean function. Horizon H and
/// step τ are not file fields: a [`Navigator`](crate::runtime::Navigator) sets its planner's
/// ([`Self::with_timing`]).
///
/// ```
/// use leapo_core::{
///     chance::ConfidenceSchedule,
///     predictor::{PredictorChoice, PredictorKind, PredictorPreset},
/// };
/// let gamma = ConfidenceSchedule::Constant(0.99);
/// let choice = PredictorChoice::preset(PredictorKind::Ct, PredictorPreset::Core, 8, 0.1, gamma);
/// assert_eq!(choice.kind, PredictorKind::Ct);
/// let predictor = choice.build()?;
/// assert_eq!(predictor.horizon(), 8);
/// assert_eq!(choice.confidence(), gamma);
/// # Ok::<(), leapo_core::predictor::PredictorError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PredictorChoice {
    /// Which predictor runs. Default [`PredictorKind::Lds`].
    pub kind: PredictorKind,
    /// LEAP-O's GP predictor, for `lds`, `gru` and `gp` (its `mean` is the kind's).
    pub leapo: PredictorSettings,
    /// Constant velocity, for `cv`.
    pub cv: ConstantVelocitySettings,
    /// The coordinated-turn filter, for `ct`.
    pub ct: CoordinatedTurnSettings,
    /// The bank, for `bank`, with its own members' settings (`[predictor.bank.lds]`, ...).
    pub bank: PredictorBankSettings,
}

impl Default for PredictorChoice {
    /// [`PredictorKind::default`] with the core settings.
    fn default() -> Self {
        let core = PredictorSettings::default();
        Self::preset(
            PredictorKind::default(),
            PredictorPreset::Core,
            core.horizon,
            core.dt,
            core.confidence,
        )
    }
}

impl PredictorChoice {
    /// Predictor `kind`, every member with the settings of `preset` at horizon `horizon`, step
    /// `dt` and confidence γ_i = `confidence`: the one place that maps a predictor's name to
    /// its settings.
    pub fn preset(
        kind: PredictorKind,
        preset: PredictorPreset,
        horizon: usize,
        dt: f64,
        confidence: ConfidenceSchedule,
    ) -> Self {
        let (leapo, cv, ct) = match preset {
            PredictorPreset::Core => (
                PredictorSettings::default(),
                ConstantVelocitySettings::default(),
                CoordinatedTurnSettings::default(),
            ),
            PredictorPreset::Pedestrian => (
                pedestrian_settings(dt, horizon, confidence),
                pedestrian_cv_settings(dt, horizon, confidence),
                pedestrian_ct_settings(dt, horizon, confidence),
            ),
        };
        let bank = PredictorBankSettings {
            lds: leapo.clone(),
            ct: ct.clone(),
            cv: cv.clone(),
            ..PredictorBankSettings::default()
        };
        Self {
            kind,
            leapo,
            cv,
            ct,
            bank,
        }
        .with_timing(horizon, dt)
        .with_confidence(confidence)
    }

    /// The settings of the GP-based predictor with the kind's mean function, for a GP-based
    /// kind.
    pub fn gp_settings(&self) -> Option<PredictorSettings> {
        match self.member() {
            Member::Gp(settings, mean) => Some(PredictorSettings {
                mean,
                ..settings.clone()
            }),
            _ => None,
        }
    }

    /// The chosen kind's settings: the one map from a kind to its member.
    fn member(&self) -> Member<'_> {
        let gp = |mean| Member::Gp(&self.leapo, mean);
        match self.kind {
            PredictorKind::Lds => gp(MeanFunction::LinearDynamics),
            PredictorKind::Gru => gp(MeanFunction::Gru),
            PredictorKind::Gp => gp(MeanFunction::Constant),
            PredictorKind::Cv => Member::Cv(&self.cv),
            PredictorKind::Ct => Member::Ct(&self.ct),
            PredictorKind::Bank => Member::Bank(&self.bank),
        }
    }

    /// Horizon H, in steps.
    pub fn horizon(&self) -> usize {
        self.leapo.horizon
    }

    /// Step τ, s.
    pub fn dt(&self) -> f64 {
        self.leapo.dt
    }

    /// γ_i of the boxes of the chosen predictor.
    pub fn confidence(&self) -> ConfidenceSchedule {
        match self.member() {
            Member::Gp(settings, _) => settings.confidence,
            Member::Cv(settings) => settings.confidence,
            Member::Ct(settings) => settings.confidence,
            Member::Bank(settings) => settings.confidence,
        }
    }

    /// The same predictors with horizon `horizon` and step `dt`.
    pub fn with_timing(mut self, horizon: usize, dt: f64) -> Self {
        (self.leapo.horizon, self.leapo.dt) = (horizon, dt);
        (self.cv.horizon, self.cv.dt) = (horizon, dt);
        (self.ct.horizon, self.ct.dt) = (horizon, dt);
        (self.bank.horizon, self.bank.dt) = (horizon, dt);
        // The bank sets its members' from its own when it is built; set here too, so that
        // equal settings compare equal.
        (self.bank.lds.horizon, self.bank.lds.dt) = (horizon, dt);
        (self.bank.cv.horizon, self.bank.cv.dt) = (horizon, dt);
        (self.bank.ct.horizon, self.bank.ct.dt) = (horizon, dt);
        self
    }

    /// The same predictors with γ_i = `confidence`.
    pub fn with_confidence(mut self, confidence: ConfidenceSchedule) -> Self {
        self.leapo.confidence = confidence;
        self.cv.confidence = confidence;
        self.ct.confidence = confidence;
        self.bank.confidence = confidence;
        self
    }

    /// The same predictors with box calibration `calibration` (constant velocity has none: its
    /// variance is its own misses).
    pub fn with_calibration(mut self, calibration: Calibration) -> Self {
        self.leapo.calibration = calibration;
        self.ct.calibration = calibration;
        self.bank.calibration = calibration;
        self
    }

    /// The same predictors with variance propagation `propagation` (GP-based kinds).
    pub fn with_propagation(mut self, propagation: Propagation) -> Self {
        self.leapo.propagation = propagation;
        self.bank.lds.propagation = propagation;
        self
    }

    /// The same predictors with the GRU's initial weights drawn from `seed` (GP-based kinds).
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.leapo.gru.seed = seed;
        self.bank.lds.gru.seed = seed;
        self
    }

    /// Checks the settings of the chosen predictor.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), PredictorError> {
        self.build().map(drop)
    }

    /// A fresh predictor of the chosen kind, holding no data.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] naming the first bad field by its path in these
    /// settings (`leapo.window`, `ct.velocity_noise`).
    pub fn build(&self) -> Result<Box<dyn Predictor>, PredictorError> {
        let invalid = |path| nested(path, PredictorError::InvalidSetting);
        Ok(match self.member() {
            Member::Gp(settings, mean) => {
                let settings = PredictorSettings {
                    mean,
                    ..settings.clone()
                };
                Box::new(ObstaclePredictor::new(settings).map_err(invalid("leapo"))?)
            }
            Member::Cv(settings) => {
                Box::new(ConstantVelocityPredictor::new(settings.clone()).map_err(invalid("cv"))?)
            }
            Member::Ct(settings) => {
                Box::new(CoordinatedTurnPredictor::new(settings.clone()).map_err(invalid("ct"))?)
            }
            Member::Bank(settings) => {
                Box::new(PredictorBank::new(settings.clone()).map_err(invalid("bank"))?)
            }
        })
    }
}
