//! The robot of a crowd scenario: a preset, with its model and shape overridable in the TOML.

use leapo_core::{
    planner::PlannerConfig,
    robot::{BicycleModel, RobotShape},
};
use serde::{Deserialize, Serialize};

/// A named robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotPreset {
    /// [`PlannerConfig::pedestrian`]: 0.6 m x 0.5 m, up to 1.5 m/s.
    Pedestrian,
    /// [`PlannerConfig::default`]: the paper's 5 m x 2 m car.
    Paper,
}

/// The robot: model, shape and speed bounds of a preset, each overridable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotSpec {
    /// The preset (default `pedestrian`).
    pub preset: RobotPreset,
    /// The dynamics and bounds (speed bounds `v_min`, `v_max` among them) instead of the
    /// preset's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<BicycleModel>,
    /// The footprint instead of the preset's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<RobotShape>,
}

impl Default for RobotSpec {
    fn default() -> Self {
        Self {
            preset: RobotPreset::Pedestrian,
            model: None,
            shape: None,
        }
    }
}

impl RobotSpec {
    /// The planner's settings for this robot.
    pub fn planner_config(&self) -> PlannerConfig {
        let mut cfg = match self.preset {
            RobotPreset::Pedestrian => PlannerConfig::pedestrian(),
            RobotPreset::Paper => PlannerConfig::default(),
        };
        if let Some(model) = self.model {
            cfg.model = model;
        }
        if let Some(shape) = self.shape {
            cfg.shape = shape;
        }
        cfg
    }
}
