//! `leapo-sim scenario`: the built-in scenarios.

use clap::Subcommand;
use leapo_sim::{
    SimError,
    scenario::{Scenario, builtin_names, builtin_toml},
};

#[derive(Subcommand)]
pub enum ScenarioCommand {
    /// The names of the built-in scenarios.
    List,
    /// Prints a built-in scenario's TOML.
    Show {
        /// Its name.
        name: String,
    },
}

pub fn execute(command: ScenarioCommand) -> Result<(), SimError> {
    match command {
        ScenarioCommand::List => {
            for name in builtin_names() {
                println!("{name}");
            }
        }
        ScenarioCommand::Show { name } => {
            // Checks the name (and gives the list of known ones when wrong).
            Scenario::builtin(&name)?;
            print!("{}", builtin_toml(&name).expect("checked above"));
        }
    }
    Ok(())
}
