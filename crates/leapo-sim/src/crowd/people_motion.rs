//! How a recording's people move in `crowd`: as recorded, or reacting (ORCA).

use serde::{Deserialize, Serialize};

/// `crowd --people`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PeopleMotion {
    /// Walk as recorded, blind to the robot.
    #[default]
    Replay,
    /// Every recorded person is an ORCA walker from the track's first position and time to its
    /// last position at the track's mean speed ([`super::OrcaCrowd::from_recording`]).
    Orca,
}
