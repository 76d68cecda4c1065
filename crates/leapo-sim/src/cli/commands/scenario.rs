//! `leapo-sim scenario`: the built-in scenarios and the generated families.

use std::path::PathBuf;

use clap::Subcommand;
use leapo_sim::scenario::{Scenario, ScenarioFamily, builtin_names, builtin_toml};

use crate::cli::CliError;

use crate::cli::args::ByName;

#[derive(Subcommand)]
pub enum ScenarioCommand {
    /// The names of the built-in scenarios.
    List,
    /// Prints a built-in scenario's TOML.
    Show {
        /// Its name.
        name: String,
    },
    /// Writes the scenarios of a generated family as TOML files `<name>.toml` into a directory
    /// (made if missing), for `--scenario DIR` of `predict-eval` and `batch`.
    Generate {
        #[command(flatten)]
        family: FamilyArgs,
        /// The directory.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
}

/// A generated family of scenarios, for the commands that take scenarios.
#[derive(clap::Args)]
pub struct FamilyArgs {
    /// The family: `manoeuvre` (obstacles that switch velocity, turn either way, ramp their
    /// speed, stop and start).
    #[arg(long, value_parser = ByName::<ScenarioFamily>::new())]
    pub family: Option<ScenarioFamily>,
    /// Scenarios drawn from the family.
    #[arg(long, default_value_t = 200, requires = "family")]
    pub count: usize,
    /// Seed of the family's draw (not of the obstacles' noise).
    #[arg(long, default_value_t = 0, requires = "family")]
    pub family_seed: u64,
}

impl FamilyArgs {
    /// The family's scenarios, or none when no family is asked for.
    ///
    /// # Errors
    /// [`CliError::InvalidOption`] for a count of zero.
    pub fn scenarios(&self) -> Result<Vec<Scenario>, CliError> {
        let Some(family) = self.family else {
            return Ok(Vec::new());
        };
        if self.count == 0 {
            return Err(CliError::InvalidOption {
                option: "--count",
                reason: "must be at least 1".into(),
            });
        }
        Ok(family.generate(self.count, self.family_seed))
    }
}

pub fn execute(command: ScenarioCommand) -> Result<(), CliError> {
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
        ScenarioCommand::Generate { family, out } => {
            let scenarios = family.scenarios()?;
            if scenarios.is_empty() {
                return Err(CliError::InvalidOption {
                    option: "--family",
                    reason: "is needed to generate".into(),
                });
            }
            let unwritable = |e: std::io::Error| CliError::InvalidOption {
                option: "--out",
                reason: format!("cannot write {}: {e}", out.display()),
            };
            std::fs::create_dir_all(&out).map_err(unwritable)?;
            for scenario in &scenarios {
                let text = toml::to_string(scenario).map_err(|e| CliError::InvalidOption {
                    option: "--family",
                    reason: format!("scenario {} does not serialise: {e}", scenario.name),
                })?;
                std::fs::write(out.join(format!("{}.toml", scenario.name)), text)
                    .map_err(unwritable)?;
            }
            println!("{} scenarios in {}", scenarios.len(), out.display());
        }
    }
    Ok(())
}
