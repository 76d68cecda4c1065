//! What the navigator plans around at the plan's coarse steps.

use serde::{Deserialize, Serialize};

/// The boxes at the coarse steps beyond H
/// ([`PlannerConfig::coarse_steps`](crate::planner::PlannerConfig::coarse_steps)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CoarseBoxes {
    /// The prediction's centre with the half widths of step H (the default), as the recovery
    /// search holds them beyond H: the look-ahead sees where people go, and the boxes' growth
    /// over seconds does not block every way (measured on CrowdNav's circle crossing, 100
    /// episodes, `lds`, 3 s look-ahead: success 0.82 against 0.26 with the predicted boxes).
    #[default]
    Held,
    /// The prediction's own boxes at γ.
    Predicted,
}
