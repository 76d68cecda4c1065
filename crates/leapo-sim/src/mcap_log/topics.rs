//! The channels of the log: topic, message type and schema.

use foxglove::{
    Encode, Schema,
    messages::{FrameTransform, PoseInFrame, SceneUpdate},
};

use super::stats::{PlannerStats, PredictorStats};

/// The message encoding of every channel (the SDK's: protobuf, for Foxglove's types and the
/// derived ones).
pub const MESSAGE_ENCODING: &str = "protobuf";
/// The schema encoding of every channel: a protobuf `FileDescriptorSet`.
pub const SCHEMA_ENCODING: &str = "protobuf";
/// The protobuf package of the project's own messages.
const LEAPO_PACKAGE: &str = "leapo";

/// A channel of the log: topic and schema.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Topic {
    /// The topic name.
    pub name: &'static str,
    /// Its schema's name (`foxglove.SceneUpdate`, `leapo.PlannerStats`, ...).
    pub schema_name: &'static str,
    /// Whether it has a message at the final step (which is only observed, not planned):
    /// state topics have N + 1 messages for N control periods, plan and prediction topics N.
    pub includes_final_step: bool,
}

impl Topic {
    /// Its schema, as the SDK encodes it.
    pub fn schema(&self) -> Option<Schema> {
        match self.schema_name {
            "foxglove.FrameTransform" => FrameTransform::get_schema(),
            "foxglove.PoseInFrame" => PoseInFrame::get_schema(),
            "foxglove.SceneUpdate" => SceneUpdate::get_schema(),
            "leapo.PlannerStats" => in_leapo_package(PlannerStats::get_schema()?),
            "leapo.PredictorStats" => in_leapo_package(PredictorStats::get_schema()?),
            _ => None,
        }
    }
}

/// The derived schema moved into the package `leapo`: the derive names the package of a
/// struct `Foo` `foo`. Nested messages are referred to by relative names, so the package
/// and the file name are all that change.
fn in_leapo_package(derived: Schema) -> Option<Schema> {
    use foxglove::prost_types::FileDescriptorSet;
    use prost::Message;
    let (package, message) = derived.name.split_once('.')?;
    let mut set = FileDescriptorSet::decode(&*derived.data).ok()?;
    let file = set
        .file
        .iter_mut()
        .find(|f| f.package.as_deref() == Some(package))?;
    file.package = Some(LEAPO_PACKAGE.into());
    file.name = Some(format!("{LEAPO_PACKAGE}/{message}.proto"));
    Some(Schema::new(
        format!("{LEAPO_PACKAGE}.{message}"),
        derived.encoding,
        set.encode_to_vec(),
    ))
}

/// Every channel the log has, in the order they are registered.
pub const TOPICS: [Topic; 9] = [
    Topic {
        name: "/tf",
        schema_name: "foxglove.FrameTransform",
        includes_final_step: true,
    },
    Topic {
        name: "/robot/pose",
        schema_name: "foxglove.PoseInFrame",
        includes_final_step: true,
    },
    Topic {
        name: "/robot/footprint",
        schema_name: "foxglove.SceneUpdate",
        includes_final_step: true,
    },
    Topic {
        name: "/reference",
        schema_name: "foxglove.SceneUpdate",
        includes_final_step: true,
    },
    Topic {
        name: "/obstacles/truth",
        schema_name: "foxglove.SceneUpdate",
        includes_final_step: true,
    },
    Topic {
        name: "/robot/plan",
        schema_name: "foxglove.SceneUpdate",
        includes_final_step: false,
    },
    Topic {
        name: "/obstacles/prediction",
        schema_name: "foxglove.SceneUpdate",
        includes_final_step: false,
    },
    Topic {
        name: "/planner/stats",
        schema_name: "leapo.PlannerStats",
        includes_final_step: false,
    },
    Topic {
        name: "/predictor/stats",
        schema_name: "leapo.PredictorStats",
        includes_final_step: false,
    },
];

/// The topic named `name`, if the log has it.
pub fn topic(name: &str) -> Option<&'static Topic> {
    TOPICS.iter().find(|t| t.name == name)
}
