//! The command line's error: the errors of the modules a command composes, printed by `main`.

use leapo_sim::{
    closed_loop::RunError, mcap_log::LogError, plot::PlotError, predict_eval::PredictEvalError,
    scenario::ScenarioError, settings_loader::SettingsError, tracks::TracksError,
};

/// Anything that stops a command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A closed-loop run, a batch or a crowd episode.
    #[error(transparent)]
    Run(#[from] RunError),
    /// A prediction evaluation.
    #[error(transparent)]
    PredictEval(#[from] PredictEvalError),
    /// The scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A track evaluation (bad file, line, option).
    #[error(transparent)]
    Tracks(#[from] TracksError),
    /// Writing the MCAP log.
    #[error(transparent)]
    Log(#[from] LogError),
    /// Drawing a picture.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Settings that could not be loaded (a file, a key, a value).
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// A command-line option out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
}
