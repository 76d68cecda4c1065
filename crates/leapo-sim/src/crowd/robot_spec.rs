//! The robot of a crowd scenario: a preset, with its model and shape overridable in the TOML,
//! or a disc (CrowdNav's robot), planned as a disc.

use leapo_core::{
    planner::PlannerConfig,
    robot::{BicycleModel, RobotShape},
};
use serde::{Deserialize, Serialize};

use super::Footprint;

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
    /// A disc robot of this radius \[m\] instead of a rectangle (CrowdNav's is 0.3 m): the world
    /// measures collisions and distances to the disc, and the planner plans the disc
    /// ([`RobotShape::disc`]). It stays kinematic (car-like), not holonomic. Not with `shape`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub disc_radius: Option<f64>,
}

impl Default for RobotSpec {
    fn default() -> Self {
        Self {
            preset: RobotPreset::Pedestrian,
            model: None,
            shape: None,
            disc_radius: None,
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
        if let Some(r) = self.disc_radius {
            cfg.shape = RobotShape::disc(r);
        }
        cfg
    }

    /// What the world measures people against.
    pub fn footprint(&self) -> Footprint {
        let shape = self.planner_config().shape;
        if shape.disc {
            Footprint::Disc(shape.half_length)
        } else {
            Footprint::Rectangle(shape)
        }
    }

    /// Checks the disc and the planner's settings.
    ///
    /// # Errors
    /// The bad field (`disc_radius`, or the planner's) and why.
    pub fn validate(&self) -> Result<(), (String, String)> {
        if let Some(r) = self.disc_radius {
            if !(r.is_finite() && r > 0.0) {
                return Err(("robot.disc_radius".into(), "must be finite and > 0".into()));
            }
            if self.shape.is_some() {
                return Err((
                    "robot.disc_radius".into(),
                    "cannot be given with robot.shape".into(),
                ));
            }
        }
        self.planner_config()
            .validate()
            .map_err(|e| ("robot".into(), e.to_string()))
    }
}
