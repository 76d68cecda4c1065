//! The schemas of the log's channels: Foxglove's published JSON schemas for its well-known
//! types (copied into the crate from foxglove/schemas, MIT licence, see `foxglove/LICENSE`),
//! and the project's own `leapo.*` schemas.

/// The schema encoding of every channel.
pub const SCHEMA_ENCODING: &str = "jsonschema";
/// The message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "json";

/// A named JSON schema.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Schema {
    /// Its name in the log (`foxglove.SceneUpdate`, `leapo.PlannerStats`, ...).
    pub name: &'static str,
    /// The JSON schema text.
    pub text: &'static str,
}

/// `foxglove.SceneUpdate`: entities (cubes, cylinders, lines) to show in a 3D panel.
pub const SCENE_UPDATE: Schema = Schema {
    name: "foxglove.SceneUpdate",
    text: include_str!("foxglove/SceneUpdate.json"),
};

/// `foxglove.PoseInFrame`: a timestamped pose.
pub const POSE_IN_FRAME: Schema = Schema {
    name: "foxglove.PoseInFrame",
    text: include_str!("foxglove/PoseInFrame.json"),
};

/// `foxglove.FrameTransform`: a transform between two frames.
pub const FRAME_TRANSFORM: Schema = Schema {
    name: "foxglove.FrameTransform",
    text: include_str!("foxglove/FrameTransform.json"),
};

/// `leapo.PlannerStats`: one control period's plan, summarised.
pub const PLANNER_STATS: Schema = Schema {
    name: "leapo.PlannerStats",
    text: include_str!("leapo/PlannerStats.json"),
};

/// `leapo.PredictorStats`: every obstacle's predictor after one period's update.
pub const PREDICTOR_STATS: Schema = Schema {
    name: "leapo.PredictorStats",
    text: include_str!("leapo/PredictorStats.json"),
};

/// A channel of the log: topic and schema.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Topic {
    /// The topic name.
    pub name: &'static str,
    /// Its schema.
    pub schema: Schema,
    /// Whether it has a message at the final step (which is only observed, not planned):
    /// state topics have N + 1 messages for N control periods, plan and prediction topics N.
    pub includes_final_step: bool,
}

/// Every channel the log has, in the order they are registered.
pub const TOPICS: [Topic; 9] = [
    Topic {
        name: "/tf",
        schema: FRAME_TRANSFORM,
        includes_final_step: true,
    },
    Topic {
        name: "/robot/pose",
        schema: POSE_IN_FRAME,
        includes_final_step: true,
    },
    Topic {
        name: "/robot/footprint",
        schema: SCENE_UPDATE,
        includes_final_step: true,
    },
    Topic {
        name: "/reference",
        schema: SCENE_UPDATE,
        includes_final_step: true,
    },
    Topic {
        name: "/obstacles/truth",
        schema: SCENE_UPDATE,
        includes_final_step: true,
    },
    Topic {
        name: "/robot/plan",
        schema: SCENE_UPDATE,
        includes_final_step: false,
    },
    Topic {
        name: "/obstacles/prediction",
        schema: SCENE_UPDATE,
        includes_final_step: false,
    },
    Topic {
        name: "/planner/stats",
        schema: PLANNER_STATS,
        includes_final_step: false,
    },
    Topic {
        name: "/predictor/stats",
        schema: PREDICTOR_STATS,
        includes_final_step: false,
    },
];

/// The topic named `name`, if the log has it.
pub fn topic(name: &str) -> Option<&'static Topic> {
    TOPICS.iter().find(|t| t.name == name)
}
