//! Crowds: a recorded crowd (a `frame ped_id x y` file, e.g. ETH/UCY) replayed as obstacles
//! around a robot with a task (start, goal, straight reference), episodes placed across a scene,
//! and their success measures.
//!
//! The people are non-reactive: they walk as recorded and do not see the robot, as in the
//! crowd-navigation benchmarks that replay ETH/UCY (SocNavBench). A person the robot does not
//! avoid will walk into it.
//!
//! The pieces, one per file: [`Recording`] replays the file, [`CrowdScenario`] (TOML) holds the
//! robot ([`RobotSpec`]), perception and judging, [`Task`] is one start and goal,
//! [`place_episodes`] draws tasks deterministically, [`run_episode`] runs one, [`run_episodes`]
//! many in parallel, and [`CrowdReport`] summarises them.

mod collision_kind;
mod crowd_scenario;
mod episode;
mod episodes;
mod error;
mod placement;
mod recorded_oracle;
mod recording;
mod report;
mod robot_spec;
mod task;

pub use collision_kind::{AT_REST_SPEED, CollisionKind, MIN_WARNING};
pub use crowd_scenario::{CrowdScenario, RecordingSpec};
pub use episode::{EpisodeMetrics, EpisodeRecord, EpisodeStep, run_episode};
pub use episodes::run_episodes;
pub use error::CrowdError;
pub use placement::place_episodes;
pub use recorded_oracle::RecordedOracle;
pub use recording::{Bounds, RecordedTrack, Recording};
pub use report::CrowdReport;
pub use robot_spec::{RobotPreset, RobotSpec};
pub use task::Task;
