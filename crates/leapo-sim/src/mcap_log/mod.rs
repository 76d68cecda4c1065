//! MCAP logs of closed-loop runs, for Foxglove and the `mcap` readers, and (feature `live`)
//! the same run served live to the Foxglove app over its WebSocket protocol.
//!
//! Both go through Foxglove's SDK (the `foxglove` crate): its protobuf types for the
//! well-known messages (`foxglove.SceneUpdate`, `foxglove.PoseInFrame`,
//! `foxglove.FrameTransform`), protobuf encodings and schemas derived for the project's
//! `leapo.PlannerStats` and `leapo.PredictorStats`, its MCAP writer and its WebSocket server.
//! A log is written from a finished [`RunRecord`](crate::closed_loop::RunRecord), so logging
//! costs nothing inside the control loop; the live view publishes each step's messages
//! ([`step_messages`]) as the loop makes them. A robot stack that runs the Foxglove SDK itself
//! gets the navigator's messages on its own server or log through [`FoxgloveSink`]. Log time = publish time = simulated time \[ns\].
//! See [`TOPICS`].

mod channels;
mod crowd_episode;
mod error;
mod from_record;
#[cfg(feature = "live")]
mod live;
mod navigator_sink;
mod payload;
pub mod stats;
mod topics;
mod writer;

pub use crowd_episode::{episode_messages, write_episode_file};
pub use error::LogError;
pub use from_record::{
    LogMessage, ROBOT_FRAME, WORLD_FRAME, run_messages, step_messages, step_nanos,
};
#[cfg(feature = "live")]
pub use live::{LiveSettings, LiveSummary, LiveView};
pub use navigator_sink::{FoxgloveSink, navigator_messages};
pub use payload::Payload;
pub use topics::{MESSAGE_ENCODING, SCHEMA_ENCODING, TOPICS, Topic, topic};
pub use writer::{CHUNK_SIZE, LogSummary, write_run, write_run_file};
