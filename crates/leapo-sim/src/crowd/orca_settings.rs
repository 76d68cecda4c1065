//! How the ORCA people see each other: CrowdNav's `orca` policy parameters.

use serde::{Deserialize, Serialize};

use super::CrowdError;

/// ORCA's parameters (defaults: CrowdNav's `crowd_nav/policy/orca.py`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OrcaSettings {
    /// Look-ahead for collisions with other agents \[s\] (default 5).
    pub time_horizon: f64,
    /// Agents farther than this are ignored \[m\] (default 10).
    pub neighbour_distance: f64,
    /// At most this many nearest agents are avoided (default 10).
    pub max_neighbours: usize,
}

impl Default for OrcaSettings {
    fn default() -> Self {
        Self {
            time_horizon: 5.0,
            neighbour_distance: 10.0,
            max_neighbours: 10,
        }
    }
}

impl OrcaSettings {
    /// Checks every field of scenario `scenario`.
    ///
    /// # Errors
    /// [`CrowdError::Invalid`] naming the first bad field.
    pub fn validate(&self, scenario: &str) -> Result<(), CrowdError> {
        for (field, v) in [
            ("orca.time_horizon", self.time_horizon),
            ("orca.neighbour_distance", self.neighbour_distance),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(CrowdError::Invalid {
                    scenario: scenario.into(),
                    field: field.into(),
                    reason: "must be finite and > 0".into(),
                });
            }
        }
        Ok(())
    }
}
