//! MCAP logs of closed-loop runs, for Foxglove and the `mcap` readers.
//!
//! A log is written from a finished [`RunRecord`](crate::closed_loop::RunRecord), so logging
//! costs nothing inside the control loop. Every channel is JSON-encoded with a `jsonschema`
//! schema: Foxglove's well-known types (`foxglove.SceneUpdate`, `foxglove.PoseInFrame`,
//! `foxglove.FrameTransform`) and the project's `leapo.PlannerStats` and
//! `leapo.PredictorStats`. Log time = publish time = simulated time \[ns\]. See [`TOPICS`].

mod error;
mod from_record;
pub mod messages;
mod schemas;
mod writer;

pub use error::LogError;
pub use from_record::{LogMessage, ROBOT_FRAME, WORLD_FRAME, run_messages, step_nanos};
pub use schemas::{
    FRAME_TRANSFORM, MESSAGE_ENCODING, PLANNER_STATS, POSE_IN_FRAME, PREDICTOR_STATS, SCENE_UPDATE,
    SCHEMA_ENCODING, Schema, TOPICS, Topic, topic,
};
pub use writer::{CHUNK_SIZE, LogSummary, write_run, write_run_file};
