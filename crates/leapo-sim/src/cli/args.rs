//! Arguments shared by several subcommands, and reading a value by its Rust type's serde name.

use std::{ffi::OsStr, marker::PhantomData, path::PathBuf};

use clap::{
    builder::{BoolishValueParser, PossibleValue, TypedValueParser},
    error::ErrorKind,
};
use leapo_core::predictor::Calibration;
use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopConfig, LoopOptions, PlannerPreset, PlannerSource, SettingsSource},
    settings_loader::{enum_from_name, variant_names},
};

use super::CliError;
use serde::de::DeserializeOwned;

/// Options shared by `run` and `batch`: each one given overrides `--settings`, which overrides
/// the planner preset or file (see [`LoopOptions`]).
#[derive(clap::Args)]
pub struct LoopArgs {
    /// A TOML file of navigator settings (fields of `NavigatorSettings`: `[predictor]`,
    /// `[planner]`, `recovery`, ...; `leapo-sim settings show` prints them all), merged over the
    /// planner preset's.
    #[arg(long, value_name = "FILE")]
    settings: Option<PathBuf>,
    /// The predictor of every obstacle [default: lds].
    #[arg(long, value_parser = ByName::<PredictorKind>::new())]
    predictor: Option<PredictorKind>,
    /// Planner preset: `default` (measured best) or `reference` (the paper code's NLP).
    #[arg(long, value_parser = ByName::<PlannerPreset>::new(), default_value = "default")]
    planner: PlannerPreset,
    /// A TOML file of planner settings (fields of `PlannerConfig`; missing ones default), used
    /// instead of the preset.
    #[arg(long, value_name = "FILE")]
    planner_config: Option<PathBuf>,
    /// How the predictors size their boxes: `miss_ratio` (the default), `miss_floor` or `model`
    /// (GP-based predictors and the coordinated-turn filter).
    #[arg(long, value_parser = ByName::<Calibration>::new())]
    calibration: Option<Calibration>,
    /// Confidence γ of every obstacle's boxes, in (0, 1) [default: 0.95].
    #[arg(long)]
    confidence: Option<f64>,
    /// Horizon H in steps [default: 8].
    #[arg(long)]
    horizon: Option<usize>,
    /// Recovery mode when the plan is not safe by the method's guarantee, or safe only within
    /// its horizon: `on` (the default), or `off` to apply the planner's first input whatever
    /// its status.
    #[arg(long, value_name = "on|off", action = clap::ArgAction::Set, hide_possible_values = true, value_parser = BoolishValueParser::new())]
    recovery: Option<bool>,
    /// The planner's real-time budget per period, ms. Default: none, so that the outcome of a
    /// run does not depend on the machine's load (a robot would use the planner's 50 ms).
    #[arg(long, value_name = "MS")]
    time_budget_ms: Option<f64>,
}

impl LoopArgs {
    /// What the flags say of the loop.
    pub fn options(&self) -> LoopOptions {
        LoopOptions {
            planner: match &self.planner_config {
                Some(path) => PlannerSource::File(path.clone()),
                None => PlannerSource::Preset(self.planner),
            },
            settings: self.settings.clone().map(SettingsSource::File),
            predictor: self.predictor,
            horizon: self.horizon,
            confidence: self.confidence,
            calibration: self.calibration,
            recovery: self.recovery,
            time_budget_ms: self.time_budget_ms,
        }
    }

    /// The loop's configuration for `seed`.
    pub fn config(&self, seed: u64) -> Result<LoopConfig, CliError> {
        Ok(self.options().config(seed)?)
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
