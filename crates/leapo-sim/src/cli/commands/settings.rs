//! `leapo-sim settings`: the navigator's settings as the loader resolves them.

use std::path::PathBuf;

use clap::Subcommand;
use leapo_core::{predictor::PredictorKind, runtime::NavigatorPreset};
use leapo_sim::settings_loader::settings_file;

use crate::cli::CliError;

use crate::cli::args::ByName;

#[derive(Subcommand)]
pub enum SettingsCommand {
    /// Prints the resolved `NavigatorSettings` as TOML: a file that loads back to the same
    /// settings (`--settings FILE` of `run`, `batch` and `crowd`, Python's `settings=`).
    Show {
        /// The robot: `car` (the paper's car among vehicles) or `pedestrian` (a
        /// pedestrian-sized robot among walkers).
        #[arg(long, value_parser = ByName::<NavigatorPreset>::new(), default_value = "car")]
        preset: NavigatorPreset,
        /// The predictor of every track.
        #[arg(long, value_parser = ByName::<PredictorKind>::new(), default_value = "lds")]
        predictor: PredictorKind,
        /// A TOML file of settings merged over the preset's.
        #[arg(long, value_name = "FILE")]
        settings: Option<PathBuf>,
    },
}

pub fn execute(command: SettingsCommand) -> Result<(), CliError> {
    match command {
        SettingsCommand::Show {
            preset,
            predictor,
            settings,
        } => {
            let mut resolved = preset.settings(predictor);
            if let Some(path) = settings {
                resolved = settings_file(&resolved, &path)?;
            }
            let text = toml::to_string(&resolved).map_err(|e| CliError::InvalidOption {
                option: "settings show",
                reason: format!("the settings do not serialise as TOML: {e}"),
            })?;
            print!("{text}");
        }
    }
    Ok(())
}
