//! What an `eval-tracks` run evaluates, and building its predictors.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{Calibration, PredictorChoice, PredictorPreset, Propagation},
};
use serde::{Deserialize, Serialize};

use super::{SceneCalibration, SceneCombination, SceneDamping, TracksError};
use crate::{
    predictor_kind::PredictorKind,
    settings_loader::{SettingsError, settings_over},
    sim_predictor_choice::SimPredictorChoice,
};

/// What the predictor is allowed to see at a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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
        crate::settings_loader::variant_name(self)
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
    pub preset: PredictorPreset,
    /// Overrides the preset's box calibration (GP-based kinds).
    pub calibration: Option<Calibration>,
    /// Overrides the preset's variance propagation (GP-based kinds).
    pub propagation: Option<Propagation>,
    /// Seed of the GRU's initial weights (every predictor gets the same).
    pub seed: u64,
    /// Worker threads over tracks; the results do not depend on it.
    pub threads: usize,
    /// Overrides merged over the preset (see [`SettingsOverrides`]).
    pub overrides: SettingsOverrides,
    /// Scene-level combination of the predictor's mean with constant velocity's (before the
    /// scene calibration).
    pub scene_combination: SceneCombination,
    /// Scene-level damping of the predictor's displacements (after the combination, before the
    /// scene calibration).
    pub scene_damping: SceneDamping,
    /// Scene-level calibration of both predictors' boxes.
    pub scene_calibration: SceneCalibration,
}

/// Settings overrides, read from a TOML file with optional tables `[predictor]` (fields of
/// [`leapo_core::predictor::PredictorSettings`], nested tables such as `[predictor.gp.initial]`
/// allowed) and `[cv]` (fields of [`leapo_core::predictor::ConstantVelocitySettings`]). Each
/// table is merged key by key over the preset's settings; `horizon`, `dt`, `confidence`, `mean`
/// and the GRU seed always come from the command
/// line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SettingsOverrides {
    /// Over the GP-based predictor's settings.
    pub predictor: Option<toml::Table>,
    /// Over constant velocity's settings.
    pub cv: Option<toml::Table>,
}

impl SettingsOverrides {
    /// Parses the text of a settings file `path`.
    ///
    /// # Errors
    /// [`TracksError::InvalidOption`] for bad TOML or a table other than `predictor` and `cv`;
    /// unknown or mistyped fields are reported when the settings are built.
    pub fn parse(path: &str, text: &str) -> Result<Self, TracksError> {
        let bad = |reason: String| TracksError::InvalidOption {
            option: "--settings",
            reason: format!("{path}: {reason}"),
        };
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| bad(e.to_string()))?;
        let mut take = |key: &str| -> Result<Option<toml::Table>, TracksError> {
            match table.remove(key) {
                None => Ok(None),
                Some(toml::Value::Table(t)) => Ok(Some(t)),
                Some(_) => Err(bad(format!("`{key}` must be a table"))),
            }
        };
        let predictor = take("predictor")?;
        let cv = take("cv")?;
        if let Some(key) = table.keys().next() {
            return Err(bad(format!(
                "unknown key `{key}` (expected tables `predictor` and `cv`)"
            )));
        }
        Ok(Self { predictor, cv })
    }
}

/// `base` with the overrides `over` (the file's table `what`) merged in, through the one
/// settings loader; an error names the key's full path in the file (`predictor.gp.initial`).
fn apply<T: Serialize + serde::de::DeserializeOwned>(
    base: T,
    over: Option<&toml::Table>,
    what: &str,
) -> Result<T, TracksError> {
    let Some(over) = over else { return Ok(base) };
    settings_over(&base, over, "--settings").map_err(|e| {
        SettingsError {
            path: format!("{what}.{}", e.path),
            ..e
        }
        .into()
    })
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
            preset: PredictorPreset::Pedestrian,
            calibration: None,
            propagation: None,
            seed: 0,
            threads: 1,
            overrides: SettingsOverrides::default(),
            scene_combination: SceneCombination::None,
            scene_damping: SceneDamping::None,
            scene_calibration: SceneCalibration::None,
        }
    }

    /// The recommended setting for pedestrians: [`Self::new`] with the GP predictor, combined
    /// with constant velocity, damped and calibrated at scene level
    /// ([`SceneCombination::WITH_CV`], [`SceneDamping::FITTED`], [`SceneCalibration::CONFORMAL`]).
    pub fn recommended() -> Self {
        Self {
            scene_combination: SceneCombination::WITH_CV,
            scene_damping: SceneDamping::FITTED,
            scene_calibration: SceneCalibration::CONFORMAL,
            ..Self::new(PredictorKind::Model(
                leapo_core::predictor::PredictorKind::Gp,
            ))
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
        if let SceneCalibration::Conformal { window, min_scores } = self.scene_calibration
            && (window == 0 || min_scores == 0 || min_scores > window)
        {
            return bad(
                "--scene-calibration",
                format!("needs 1 <= min_scores <= window, got {min_scores} and {window}"),
            );
        }
        if let SceneCombination::WithCv { min_realised: 0 } = self.scene_combination {
            return bad("--scene-combination", "min_realised must be >= 1".into());
        }
        if let SceneDamping::Fitted { min_realised: 0 } = self.scene_damping {
            return bad("--scene-damping", "min_realised must be >= 1".into());
        }
        if self.threads == 0 {
            return bad("--threads", "must be at least 1".into());
        }
        ConfidenceSchedule::Constant(self.confidence)
            .validate()
            .map_err(|e| TracksError::Settings(e.into()))?;
        for kind in [
            self.kind,
            PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        ] {
            self.settings(kind)?
                .build(None)
                .map_err(TracksError::Settings)?;
        }
        Ok(())
    }

    /// The complete settings of the run's predictor of `kind` (the evaluated one or the
    /// constant-velocity baseline): the preset, the overrides, then the command line.
    ///
    /// # Errors
    /// [`TracksError::Settings`] for an override that does not fit the settings.
    pub fn settings(&self, kind: PredictorKind) -> Result<SimPredictorChoice, TracksError> {
        let confidence = ConfidenceSchedule::Constant(self.confidence);
        let catalogue = PredictorChoice::preset(
            Default::default(),
            self.preset,
            self.pred,
            self.dt,
            confidence,
        );
        let choice = SimPredictorChoice::new(kind, catalogue);
        let SimPredictorChoice::Model(mut model) = choice else {
            return Ok(choice);
        };
        model.leapo = apply(model.leapo, self.overrides.predictor.as_ref(), "predictor")?;
        model.cv = apply(model.cv, self.overrides.cv.as_ref(), "cv")?;
        // The overrides cannot set H or τ (not file fields); γ is the command line's.
        let mut model = (*model)
            .with_timing(self.pred, self.dt)
            .with_confidence(confidence)
            .with_seed(self.seed);
        if let Some(c) = self.calibration {
            model = model.with_calibration(c);
        }
        if let Some(p) = self.propagation {
            model = model.with_propagation(p);
        }
        Ok(SimPredictorChoice::Model(Box::new(model)))
    }
}
