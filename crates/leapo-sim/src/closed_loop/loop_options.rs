//! What a front end sets of a closed-loop run: the one resolution behind the command line's
//! flags and Python's keyword arguments.

use std::path::PathBuf;

use leapo_core::{chance::ConfidenceSchedule, planner::PlannerConfig, predictor::Calibration};
use toml::Table;

use super::{LoopConfig, PlannerPreset};
use crate::{
    predictor_kind::PredictorKind,
    settings_loader::{SettingsError, settings_file, settings_over},
};

/// Where the planner's settings come from.
#[derive(Debug, Clone, PartialEq)]
pub enum PlannerSource {
    /// A preset, as [`LoopConfig::new`] makes it (the real-time budget lifted).
    Preset(PlannerPreset),
    /// A TOML file of [`PlannerConfig`] fields over the default planner (its own budget).
    File(PathBuf),
    /// Settings already resolved, with a name for reports.
    Given(Box<PlannerConfig>, String),
}

/// Settings of the navigator (fields of
/// [`NavigatorSettings`](leapo_core::runtime::NavigatorSettings), nested like its TOML) merged
/// over the loop's.
#[derive(Debug, Clone, PartialEq)]
pub enum SettingsSource {
    /// A TOML file.
    File(PathBuf),
    /// A table (a Python dict, say), named `source` in errors.
    Table(Table, String),
}

/// A closed-loop run as a front end describes it; `None` keeps the value of the layer below.
/// The layers, each over the one before: the planner source, the settings, then each option.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopOptions {
    /// The planner's settings (default: the `default` preset).
    pub planner: PlannerSource,
    /// The navigator's settings over the planner's.
    pub settings: Option<SettingsSource>,
    /// Every obstacle's predictor (default `lds`).
    pub predictor: Option<PredictorKind>,
    /// Horizon H (default 8).
    pub horizon: Option<usize>,
    /// A constant γ for every obstacle's boxes (default 0.95).
    pub confidence: Option<f64>,
    /// The predictors' box calibration (default [`Calibration::default`]).
    pub calibration: Option<Calibration>,
    /// Whether the recovery mode is on (default on).
    pub recovery: Option<bool>,
    /// The planner's real-time budget per period, ms.
    pub time_budget_ms: Option<f64>,
}

impl Default for LoopOptions {
    fn default() -> Self {
        Self {
            planner: PlannerSource::Preset(PlannerPreset::Default),
            settings: None,
            predictor: None,
            horizon: None,
            confidence: None,
            calibration: None,
            recovery: None,
            time_budget_ms: None,
        }
    }
}

impl LoopOptions {
    /// The loop these options describe, for `seed`. Values are checked where they are used
    /// (γ by the predictors, H by the loop), once.
    ///
    /// # Errors
    /// [`SettingsError`] for a file that cannot be read, an unknown key or a bad value.
    pub fn config(&self, seed: u64) -> Result<LoopConfig, SettingsError> {
        let config = match &self.planner {
            PlannerSource::Preset(preset) => {
                LoopConfig::new(PredictorKind::default(), *preset, 8, seed)
            }
            PlannerSource::File(path) => {
                let mut config =
                    LoopConfig::new(PredictorKind::default(), PlannerPreset::Default, 8, seed);
                // Missing fields default (the default planner's real-time budget too).
                config.settings.planner = settings_file(&PlannerConfig::default(), path)?;
                config.planner_name = path.display().to_string();
                config
            }
            PlannerSource::Given(planner, name) => {
                let mut config =
                    LoopConfig::new(PredictorKind::default(), PlannerPreset::Default, 8, seed);
                config.settings.planner = **planner;
                config.planner_name = name.clone();
                config
            }
        };
        self.config_over(config)
    }

    /// The settings and each option over `config` instead of the planner source's loop (which
    /// is not read): how a crowd's robot, whose base is its scenario's, takes the same options.
    ///
    /// # Errors
    /// [`SettingsError`] for a file that cannot be read, an unknown key or a bad value.
    pub fn config_over(&self, mut config: LoopConfig) -> Result<LoopConfig, SettingsError> {
        match &self.settings {
            Some(SettingsSource::File(path)) => {
                config.settings = settings_file(&config.settings, path)?;
            }
            Some(SettingsSource::Table(table, source)) => {
                config.settings = settings_over(&config.settings, table, source)?;
            }
            None => {}
        }
        if let Some(kind) = self.predictor {
            config.set_predictor(kind);
        }
        if let Some(h) = self.horizon {
            config.settings.planner.horizon = h;
        }
        if let Some(gamma) = self.confidence {
            config.settings.predictor = config
                .settings
                .predictor
                .with_confidence(ConfidenceSchedule::Constant(gamma));
        }
        if let Some(c) = self.calibration {
            config.settings.predictor = config.settings.predictor.with_calibration(c);
        }
        if let Some(on) = self.recovery {
            config.settings.recovery = on;
        }
        if let Some(ms) = self.time_budget_ms {
            config.settings.planner.scp.time_budget_ms = ms;
        }
        Ok(config)
    }
}
