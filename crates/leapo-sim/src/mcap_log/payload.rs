//! The payload of one message of the log, by schema, and its encoding.

use foxglove::{
    Encode,
    messages::{FrameTransform, PoseInFrame, SceneUpdate},
};

use super::{
    LogError,
    stats::{PlannerStats, PredictorStats},
};

/// The payload of one message, by schema.
#[derive(Debug, Clone, PartialEq)]
pub enum Payload {
    /// `foxglove.FrameTransform`.
    FrameTransform(FrameTransform),
    /// `foxglove.PoseInFrame`.
    PoseInFrame(PoseInFrame),
    /// `foxglove.SceneUpdate`.
    SceneUpdate(SceneUpdate),
    /// `leapo.PlannerStats`.
    PlannerStats(PlannerStats),
    /// `leapo.PredictorStats`.
    PredictorStats(PredictorStats),
}

impl Payload {
    /// The name of its schema (one of the [`super::Topic::schema_name`]s).
    pub fn schema_name(&self) -> &'static str {
        match self {
            Self::FrameTransform(_) => "foxglove.FrameTransform",
            Self::PoseInFrame(_) => "foxglove.PoseInFrame",
            Self::SceneUpdate(_) => "foxglove.SceneUpdate",
            Self::PlannerStats(_) => "leapo.PlannerStats",
            Self::PredictorStats(_) => "leapo.PredictorStats",
        }
    }

    /// Its protobuf encoding.
    ///
    /// # Errors
    /// [`LogError::Mcap`] (stage `encode`) if the SDK's encoder fails.
    pub fn encode(&self) -> Result<Vec<u8>, LogError> {
        match self {
            Self::FrameTransform(m) => encoded(m),
            Self::PoseInFrame(m) => encoded(m),
            Self::SceneUpdate(m) => encoded(m),
            Self::PlannerStats(m) => encoded(m),
            Self::PredictorStats(m) => encoded(m),
        }
    }
}

fn encoded<T: Encode>(message: &T) -> Result<Vec<u8>, LogError> {
    let mut buf = Vec::with_capacity(message.encoded_len().unwrap_or(256));
    message.encode(&mut buf).map_err(|e| LogError::Mcap {
        stage: "encode",
        reason: e.to_string(),
    })?;
    Ok(buf)
}
