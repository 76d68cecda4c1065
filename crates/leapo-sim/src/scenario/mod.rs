//! Scenarios: the reference path, obstacle motions (TOML), and their seeded ground truth.

mod builtin;
mod error;
mod manoeuvre_family;
mod motion;
mod scenario_spec;
mod truth;

pub use builtin::{builtin_names, builtin_toml};
pub use error::ScenarioError;
pub use manoeuvre_family::{ScenarioFamily, manoeuvre_family};
pub use motion::{Motion, Segment};
pub use scenario_spec::{ObstacleSpec, Reference, Scenario};
pub use truth::obstacle_trajectories;
