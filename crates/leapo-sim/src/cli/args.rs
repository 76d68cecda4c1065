//! Arguments shared by several subcommands, and reading a value by its Rust type's serde name.

use std::{ffi::OsStr, marker::PhantomData, path::Path};

use clap::{
    builder::{BoolishValueParser, PossibleValue, TypedValueParser},
    error::ErrorKind,
};
use leapo_core::{planner::PlannerConfig, predictor::Calibration};
use leapo_sim::{
    PredictorKind, SimError,
    closed_loop::{LoopConfig, PlannerPreset},
    settings_loader::{enum_from_name, settings_file, variant_names},
};
use serde::de::DeserializeOwned;

/// Options shared by `run` and `batch`.
#[derive(clap::Args)]
pub struct LoopArgs {
    /// The predictor of every obstacle.
    #[arg(long, value_parser = ByName::<PredictorKind>::new(), default_value = "lds")]
    predictor: PredictorKind,
    /// Planner preset: `default` (measured best) or `reference` (the paper code's NLP).
    #[arg(long, value_parser = ByName::<PlannerPreset>::new(), default_value = "default")]
    planner: PlannerPreset,
    /// A TOML file of planner settings (fields of `PlannerConfig`; missing ones default), used
    /// instead of the preset.
    #[arg(long, value_name = "FILE")]
    planner_config: Option<String>,
    /// How the predictors size their boxes: `miss_ratio` (the default), `miss_floor` or `model`
    /// (GP-based predictors and the coordinated-turn filter).
    #[arg(long, value_parser = ByName::<Calibration>::new())]
    calibration: Option<Calibration>,
    /// Horizon H in steps.
    #[arg(long, default_value_t = 8)]
    horizon: usize,
    /// Recovery mode when the plan is not safe by the method's guarantee, or safe only within
    /// its horizon: `on`, or `off` to apply the planner's first input whatever its status.
    #[arg(long, value_name = "on|off", action = clap::ArgAction::Set, hide_possible_values = true, value_parser = BoolishValueParser::new(), default_value = "on")]
    recovery: bool,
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
        if let Some(calibration) = self.calibration {
            config.calibration = calibration;
        }
        config.recovery &= self.recovery;
        if let Some(ms) = self.time_budget_ms {
            config.planner.scp.time_budget_ms = ms;
        }
        Ok(config)
    }
}

/// Parses a command-line value by the serde name of its Rust type ([`enum_from_name`]); the
/// help lists the type's own variant names ([`variant_names`]).
#[derive(Clone)]
pub struct ByName<T>(PhantomData<fn() -> T>);

impl<T> ByName<T> {
    pub fn new() -> Self {
        Self(PhantomData)
    }
}

impl<T: DeserializeOwned + Clone + Send + Sync + 'static> TypedValueParser for ByName<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &OsStr,
    ) -> Result<T, clap::Error> {
        let name = value.to_string_lossy();
        enum_from_name(&name).map_err(|reason| {
            let arg = arg.map_or_else(|| "...".to_string(), ToString::to_string);
            clap::Error::raw(
                ErrorKind::InvalidValue,
                format!("invalid value '{name}' for '{arg}': {reason}\n"),
            )
            .with_cmd(cmd)
        })
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        let names = variant_names::<T>();
        (!names.is_empty())
            .then(|| Box::new(names.iter().map(PossibleValue::new)) as Box<dyn Iterator<Item = _>>)
    }
}
