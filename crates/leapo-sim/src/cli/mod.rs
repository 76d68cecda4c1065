//! The `leapo-sim` command line: the top-level parser, the options shared by subcommands
//! (`args`), one module per subcommand (`commands`) and the human-readable summaries
//! (`printing`).

mod args;
mod commands;
mod error;
mod printing;

use clap::{Parser, Subcommand};
pub use error::CliError;

use commands::{
    batch::BatchArgs, crowd::CrowdArgs, eval_tracks::EvalTracksArgs, predict_eval::PredictEvalArgs,
    run::RunArgs, scenario::ScenarioCommand, settings::SettingsCommand,
};

#[derive(Parser)]
#[command(
    name = "leapo-sim",
    version,
    about = "LEAP-O simulator: scenarios, evaluations, logs"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// One closed-loop run: the robot, the obstacles, a predictor per obstacle and the planner.
    Run(RunArgs),
    /// Many seeds of several scenarios in closed loop, in parallel.
    Batch(BatchArgs),
    /// Episodes among a recorded crowd (`frame ped_id x y`, e.g. ETH/UCY) replayed as
    /// non-reactive obstacles: success, collisions, clearance, personal space, planner time.
    Crowd(CrowdArgs),
    /// Built-in scenarios.
    Scenario {
        #[command(subcommand)]
        command: ScenarioCommand,
    },
    /// The navigator's settings.
    Settings {
        #[command(subcommand)]
        command: SettingsCommand,
    },
    /// Prediction accuracy and calibration with the robot on its reference (no planner).
    PredictEval(PredictEvalArgs),
    /// Prediction accuracy and calibration on recorded tracks (`frame ped_id x y` files, e.g.
    /// ETH/UCY): every window of every track, the chosen predictor and constant velocity.
    EvalTracks(EvalTracksArgs),
}

/// Runs the parsed command.
///
/// # Errors
/// The command's [`CliError`], printed by `main`.
pub fn execute(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Run(args) => commands::run::execute(args),
        Command::Batch(args) => commands::batch::execute(args),
        Command::Crowd(args) => commands::crowd::execute(args),
        Command::Scenario { command } => commands::scenario::execute(command),
        Command::Settings { command } => commands::settings::execute(command),
        Command::PredictEval(args) => commands::predict_eval::execute(args),
        Command::EvalTracks(args) => commands::eval_tracks::execute(args),
    }
}
