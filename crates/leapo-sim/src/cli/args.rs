//! Arguments shared by several subcommands, and reading a value by its Rust type's name.

use std::path::Path;

use clap::ValueEnum;
use leapo_core::{planner::PlannerConfig, predictor::Calibration};
use leapo_sim::{
    PredictorKind, SimError,
    closed_loop::{LoopConfig, PlannerPreset},
    settings_loader::{enum_from_name, settings_file},
};

#[derive(Clone, Copy, ValueEnum)]
pub enum CalibrationArg {
    /// Boxes from the model variance alone (Prop. 5.1).
    Model,
    /// Variance floored by the predictor's own recent misses (the default).
    MissFloor,
}

pub fn calibration(c: CalibrationArg) -> Calibration {
    match c {
        CalibrationArg::Model => Calibration::Model,
        CalibrationArg::MissFloor => Calibration::default(),
    }
}

#[derive(Clone, Copy, ValueEnum)]
pub enum RecoveryArg {
    /// The loop's recovery mode (the default).
    On,
    /// Apply the planner's first input whatever its status.
    Off,
}

/// Options shared by `run` and `batch`.
#[derive(clap::Args)]
pub struct LoopArgs {
    /// The predictor of every obstacle.
    #[arg(long, value_parser = by_name::<PredictorKind>, default_value = "lds")]
    predictor: PredictorKind,
    /// Planner preset: `default` (measured best) or `reference` (the paper code's NLP).
    #[arg(long, value_parser = by_name::<PlannerPreset>, default_value = "default")]
    planner: PlannerPreset,
    /// A TOML file of planner settings (fields of `PlannerConfig`; missing ones default), used
    /// instead of the preset.
    #[arg(long, value_name = "FILE")]
    planner_config: Option<String>,
    /// Horizon H in steps.
    #[arg(long, default_value_t = 8)]
    horizon: usize,
    /// Recovery mode when the plan is not safe by the method's guarantee.
    #[arg(long, value_enum, default_value = "on")]
    recovery: RecoveryArg,
    /// The planner's real-time budget per period, ms. Default: none, so that the outcome of a
    /// run does not depend on the machine's load (a robot would use the planner's 50 ms).
    #[arg(long, value_name = "MS")]
    time_budget_ms: Option<f64>,
}

impl LoopArgs {
    /// The loop's configuration for `seed`.
    pub fn config(&self, seed: u64) -> Result<LoopConfig, SimError> {
        let mut config = LoopConfig::new(self.predictor, self.planner, self.horizon, seed);
        if let Some(path) = &self.planner_config {
            // Missing fields default (the preset's real-time budget too, as the file says).
            config.planner = settings_file(&PlannerConfig::default(), Path::new(path))?;
            config.planner_name = path.clone();
        }
        if let RecoveryArg::Off = self.recovery {
            config.recovery = false;
        }
        if let Some(ms) = self.time_budget_ms {
            config.planner.scp.time_budget_ms = ms;
        }
        Ok(config)
    }
}

/// A command-line value by the serde name of its Rust type (`enum_from_name`).
pub fn by_name<T: serde::de::DeserializeOwned>(name: &str) -> Result<T, String> {
    enum_from_name(name)
}
