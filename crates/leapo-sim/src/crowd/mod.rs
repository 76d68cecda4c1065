//! Crowds: people around a robot with a task (start, goal, straight reference), episodes
//! placed deterministically, and their success measures.
//!
//! The people are a recording (a `frame ped_id x y` file, e.g. ETH/UCY) or CrowdNav's circle
//! crossing. A recording is replayed non-reactively by default (as SocNavBench replays
//! ETH/UCY): people walk as recorded and a person the robot does not avoid walks into it; with
//! [`PeopleMotion::Orca`] every recorded person is an ORCA walker instead. The circle crossing's
//! humans are always ORCA walkers, blind to the robot by default (CrowdNav's invisible robot).
//!
//! The pieces, one per file: [`Recording`] replays the file, [`CircleCrossing`] draws the
//! synthetic layout, [`OrcaCrowd`] steps ORCA [`Walker`]s, [`People`] is either, the
//! [`CrowdScenario`] (TOML) holds the robot ([`RobotSpec`], [`Footprint`]), perception and
//! judging, [`Task`] is one start and goal, [`place_episodes`] draws a recording's tasks,
//! [`setup_episodes`] a scenario's [`EpisodeSetup`]s, [`CrowdScenario::loop_config`] gives the
//! robot's settings, [`run_episode`] runs one (the robot moving by [`follow_decision`]),
//! [`run_episodes`] many in parallel ([`CrowdOracle`] for the oracle), and [`CrowdReport`]
//! summarises them.

mod circle_crossing;
mod collision_kind;
mod crowd_oracle;
mod crowd_scenario;
mod episode;
mod episode_setup;
mod episodes;
mod error;
mod footprint;
mod loop_config;
mod orca_crowd;
mod orca_settings;
mod people;
mod people_motion;
mod person;
mod placement;
mod recording;
mod report;
mod robot_motion;
mod robot_spec;
mod task;
mod walker;

pub use circle_crossing::CircleCrossing;
pub use collision_kind::{AT_REST_SPEED, CollisionKind, MIN_WARNING};
pub use crowd_oracle::{CrowdFuture, CrowdOracle, SharedFutures};
pub use crowd_scenario::{CIRCLE_CROSSING, CrowdScenario, RecordingSpec};
pub use episode::{EpisodeMetrics, EpisodeRecord, EpisodeStep, run_episode};
pub use episode_setup::{EpisodeSetup, setup_episode, setup_episodes};
pub use episodes::run_episodes;
pub use error::CrowdError;
pub use footprint::Footprint;
pub use orca_crowd::{OrcaCrowd, RobotDisc};
pub use orca_settings::OrcaSettings;
pub use people::People;
pub use people_motion::PeopleMotion;
pub use person::Person;
pub use placement::{place_episode, place_episodes};
pub use recording::{Bounds, RecordedTrack, Recording};
pub use report::CrowdReport;
pub use robot_motion::follow_decision;
pub use robot_spec::{RobotPreset, RobotSpec};
pub use task::Task;
pub use walker::Walker;
