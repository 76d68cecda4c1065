//! What an `eval-tracks` run evaluates, and building its predictors.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        Calibration, ConstantVelocityPredictor, ConstantVelocitySettings, MeanFunction,
        ObstaclePredictor, Predictor, PredictorError, PredictorSettings, Propagation,
    },
};
use serde::{Deserialize, Serialize};

use super::{TracksError, pedestrian_cv_settings, pedestrian_settings};
use crate::PredictorKind;

/// What the predictor is allowed to see at a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Protocol {
    /// A fresh predictor sees only the window's `obs` points (the literature's setting).
    Strict,
    /// One predictor per track, fed all of the track's past (up to its window cap) and asked at
    /// every window (how LEAP-O runs on a robot).
    Online,
}

impl Protocol {
    /// Its name on the command line and in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Strict => "strict",
            Self::Online => "online",
        }
    }
}

/// Which settings the predictors start from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// [`pedestrian_settings`] and [`pedestrian_cv_settings`].
    Pedestrian,
    /// The core defaults ([`PredictorSettings::default`], [`ConstantVelocitySettings::default`])
    /// with only horizon, step and confidence set.
    Core,
}

impl Preset {
    /// Its name on the command line and in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Pedestrian => "pedestrian",
            Self::Core => "core",
        }
    }
}

/// One `eval-tracks` run.
#[derive(Debug, Clone, PartialEq)]
pub struct TracksConfig {
    /// Seconds per frame step of the data.
    pub dt: f64,
    /// Observed points per window.
    pub obs: usize,
    /// Predicted points per window (the predictor's horizon).
    pub pred: usize,
    /// The predictor evaluated (constant velocity is always evaluated beside it).
    pub kind: PredictorKind,
    /// Strict or online.
    pub protocol: Protocol,
    /// γ of the boxes.
    pub confidence: f64,
    /// The settings the predictors start from.
    pub preset: Preset,
    /// Overrides the preset's box calibration (GP-based kinds).
    pub calibration: Option<Calibration>,
    /// Overrides the preset's variance propagation (GP-based kinds).
    pub propagation: Option<Propagation>,
    /// Seed of the GRU's initial weights (every predictor gets the same).
    pub seed: u64,
    /// Worker threads over tracks; the results do not depend on it.
    pub threads: usize,
}

impl TracksConfig {
    /// A strict 8 + 12 run at 0.4 s with the pedestrian preset, γ = 0.95.
    pub fn new(kind: PredictorKind) -> Self {
        Self {
            dt: 0.4,
            obs: 8,
            pred: 12,
            kind,
            protocol: Protocol::Strict,
            confidence: 0.95,
            preset: Preset::Pedestrian,
            calibration: None,
            propagation: None,
            seed: 0,
            threads: 1,
        }
    }

    /// Checks the options.
    ///
    /// # Errors
    /// [`TracksError::InvalidOption`] naming the option, or [`TracksError::Settings`].
    pub fn validate(&self) -> Result<(), TracksError> {
        let bad = |option, reason: String| Err(TracksError::InvalidOption { option, reason });
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("--dt", format!("must be finite and > 0, got {}", self.dt));
        }
        if self.obs < 2 {
            return bad(
                "--obs",
                format!("needs at least 2 points, got {}", self.obs),
            );
        }
        if self.pred == 0 {
            return bad("--pred", "must be at least 1".into());
        }
        if self.kind == PredictorKind::Oracle {
            return bad("--predictor", "the oracle exists only in simulation".into());
        }
        if self.threads == 0 {
            return bad("--threads", "must be at least 1".into());
        }
        ConfidenceSchedule::Constant(self.confidence)
            .validate()
            .map_err(|e| TracksError::Settings(e.into()))?;
        self.build(self.kind).map_err(TracksError::Settings)?;
        Ok(())
    }

    /// The settings of the GP-based predictors.
    pub fn predictor_settings(&self, mean: MeanFunction) -> PredictorSettings {
        let confidence = ConfidenceSchedule::Constant(self.confidence);
        let mut s = match self.preset {
            Preset::Pedestrian => pedestrian_settings(self.dt, self.pred, confidence),
            Preset::Core => PredictorSettings {
                horizon: self.pred,
                dt: self.dt,
                confidence,
                ..PredictorSettings::default()
            },
        };
        s.mean = mean;
        s.gru.seed = self.seed;
        if let Some(c) = self.calibration {
            s.calibration = c;
        }
        if let Some(p) = self.propagation {
            s.propagation = p;
        }
        s
    }

    /// The settings of the constant-velocity baseline.
    pub fn cv_settings(&self) -> ConstantVelocitySettings {
        let confidence = ConfidenceSchedule::Constant(self.confidence);
        match self.preset {
            Preset::Pedestrian => pedestrian_cv_settings(self.dt, self.pred, confidence),
            Preset::Core => ConstantVelocitySettings {
                horizon: self.pred,
                dt: self.dt,
                confidence,
                ..ConstantVelocitySettings::default()
            },
        }
    }

    /// A fresh predictor of `kind`.
    ///
    /// # Errors
    /// [`PredictorError`] naming an invalid setting (the oracle is one).
    pub fn build(&self, kind: PredictorKind) -> Result<Box<dyn Predictor>, PredictorError> {
        Ok(match kind {
            PredictorKind::Gru => Box::new(ObstaclePredictor::new(
                self.predictor_settings(MeanFunction::Gru),
            )?),
            PredictorKind::Gp => Box::new(ObstaclePredictor::new(
                self.predictor_settings(MeanFunction::Constant),
            )?),
            PredictorKind::Cv => Box::new(ConstantVelocityPredictor::new(self.cv_settings())?),
            PredictorKind::Oracle => {
                return Err(PredictorError::InvalidSettings {
                    field: "kind",
                    reason: "the oracle needs the simulated motion".into(),
                });
            }
        })
    }
}
