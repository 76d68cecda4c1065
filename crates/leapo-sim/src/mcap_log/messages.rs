//! The messages of the log, as serde types: the Foxglove well-known types the log uses (field
//! names as in Foxglove's JSON schemas) and the project's `leapo.PlannerStats` and
//! `leapo.PredictorStats`.
//!
//! Every Foxglove field is written, empty arrays included, so that a viewer reading the JSON
//! needs no defaults. Statistics that can be non-finite (a cost, a clearance with no obstacle)
//! are `Option`s: JSON has no NaN or infinity, and `None` is written as `null`.

use serde::{Deserialize, Serialize};

/// `time` / `duration`: seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: u32,
    /// Nanoseconds, 0..1e9.
    pub nsec: u32,
}

impl Time {
    /// The time `ns` nanoseconds after zero (saturating at `u32::MAX` seconds).
    pub fn from_nanos(ns: u64) -> Self {
        Self {
            sec: u32::try_from(ns / 1_000_000_000).unwrap_or(u32::MAX),
            nsec: (ns % 1_000_000_000) as u32,
        }
    }
}

/// `foxglove.Vector3` (also `foxglove.Point3`, which has the same fields).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

impl Vector3 {
    /// A vector from its components.
    pub fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }
}

/// `foxglove.Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

impl Quaternion {
    /// A rotation by `yaw` \[rad\] about z.
    pub fn yaw(yaw: f64) -> Self {
        let (s, c) = (0.5 * yaw).sin_cos();
        Self {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }
    }
}

impl Default for Quaternion {
    fn default() -> Self {
        Self::yaw(0.0)
    }
}

/// `foxglove.Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    /// Position.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

impl Pose {
    /// A planar pose: (x, y, z) and a heading `yaw` \[rad\].
    pub fn planar(x: f64, y: f64, z: f64, yaw: f64) -> Self {
        Self {
            position: Vector3::new(x, y, z),
            orientation: Quaternion::yaw(yaw),
        }
    }
}

/// `foxglove.Color`: components in \[0, 1\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Color {
    /// Red.
    pub r: f64,
    /// Green.
    pub g: f64,
    /// Blue.
    pub b: f64,
    /// Alpha.
    pub a: f64,
}

impl Color {
    /// A colour from its components.
    pub const fn rgba(r: f64, g: f64, b: f64, a: f64) -> Self {
        Self { r, g, b, a }
    }
}

/// `foxglove.PoseInFrame`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PoseInFrame {
    /// Timestamp.
    pub timestamp: Time,
    /// Frame of the pose.
    pub frame_id: String,
    /// The pose.
    pub pose: Pose,
}

/// `foxglove.FrameTransform`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTransform {
    /// Timestamp.
    pub timestamp: Time,
    /// Parent frame.
    pub parent_frame_id: String,
    /// Child frame.
    pub child_frame_id: String,
    /// Translation of the child in the parent.
    pub translation: Vector3,
    /// Rotation of the child in the parent.
    pub rotation: Quaternion,
}

/// `foxglove.CubePrimitive`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CubePrimitive {
    /// Centre and orientation.
    pub pose: Pose,
    /// Size along each axis.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

/// `foxglove.SpherePrimitive`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpherePrimitive {
    /// Centre and orientation.
    pub pose: Pose,
    /// Diameter along each axis.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

/// `foxglove.CylinderPrimitive` (axis along z).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CylinderPrimitive {
    /// Centre and orientation.
    pub pose: Pose,
    /// Size of the bounding box.
    pub size: Vector3,
    /// Bottom radius relative to the size, 0..1.
    pub bottom_scale: f64,
    /// Top radius relative to the size, 0..1.
    pub top_scale: f64,
    /// Colour.
    pub color: Color,
}

/// `foxglove.LineType`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "u8", try_from = "u8")]
pub enum LineType {
    /// 0-1, 1-2, ..., (n-1)-n.
    LineStrip,
    /// A closed polygon.
    LineLoop,
    /// Separate segments 0-1, 2-3, ...
    LineList,
}

impl From<LineType> for u8 {
    fn from(t: LineType) -> Self {
        match t {
            LineType::LineStrip => 0,
            LineType::LineLoop => 1,
            LineType::LineList => 2,
        }
    }
}

impl TryFrom<u8> for LineType {
    type Error = String;
    fn try_from(v: u8) -> Result<Self, String> {
        match v {
            0 => Ok(Self::LineStrip),
            1 => Ok(Self::LineLoop),
            2 => Ok(Self::LineList),
            _ => Err(format!("unknown foxglove.LineType {v}")),
        }
    }
}

/// `foxglove.LinePrimitive`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinePrimitive {
    /// How the points are joined.
    #[serde(rename = "type")]
    pub line_type: LineType,
    /// Origin of the points.
    pub pose: Pose,
    /// Thickness (world units unless `scale_invariant`).
    pub thickness: f64,
    /// Whether `thickness` is in screen pixels.
    pub scale_invariant: bool,
    /// The points (`foxglove.Point3`).
    pub points: Vec<Vector3>,
    /// Colour of the whole line.
    pub color: Color,
    /// Per-point colours (unused: empty).
    pub colors: Vec<Color>,
    /// Indices into `points` (unused: empty).
    pub indices: Vec<u32>,
}

/// `foxglove.SceneEntity`. The primitive kinds the log does not use (arrows, triangles,
/// texts, models) are written as empty arrays.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneEntity {
    /// Timestamp.
    pub timestamp: Time,
    /// Frame of the primitives.
    pub frame_id: String,
    /// Identifier: replaces an earlier entity with the same id on the topic.
    pub id: String,
    /// Zero: shown until replaced or deleted.
    pub lifetime: Time,
    /// Whether it follows its frame.
    pub frame_locked: bool,
    /// `foxglove.KeyValuePair`s (unused: empty).
    pub metadata: Vec<KeyValuePair>,
    /// Unused: empty.
    pub arrows: Vec<serde_json::Value>,
    /// Cubes.
    pub cubes: Vec<CubePrimitive>,
    /// Spheres.
    pub spheres: Vec<SpherePrimitive>,
    /// Cylinders.
    pub cylinders: Vec<CylinderPrimitive>,
    /// Lines.
    pub lines: Vec<LinePrimitive>,
    /// Unused: empty.
    pub triangles: Vec<serde_json::Value>,
    /// Unused: empty.
    pub texts: Vec<serde_json::Value>,
    /// Unused: empty.
    pub models: Vec<serde_json::Value>,
}

impl SceneEntity {
    /// An empty entity `id` in `frame_id` at `timestamp`.
    pub fn new(timestamp: Time, frame_id: &str, id: impl Into<String>) -> Self {
        Self {
            timestamp,
            frame_id: frame_id.to_string(),
            id: id.into(),
            lifetime: Time::default(),
            frame_locked: false,
            metadata: Vec::new(),
            arrows: Vec::new(),
            cubes: Vec::new(),
            spheres: Vec::new(),
            cylinders: Vec::new(),
            lines: Vec::new(),
            triangles: Vec::new(),
            texts: Vec::new(),
            models: Vec::new(),
        }
    }
}

/// `foxglove.KeyValuePair`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValuePair {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `foxglove.SceneEntityDeletionType`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "u8", try_from = "u8")]
pub enum DeletionType {
    /// Delete the entity with the given id.
    MatchingId,
    /// Delete every entity of the topic.
    All,
}

impl From<DeletionType> for u8 {
    fn from(t: DeletionType) -> Self {
        match t {
            DeletionType::MatchingId => 0,
            DeletionType::All => 1,
        }
    }
}

impl TryFrom<u8> for DeletionType {
    type Error = String;
    fn try_from(v: u8) -> Result<Self, String> {
        match v {
            0 => Ok(Self::MatchingId),
            1 => Ok(Self::All),
            _ => Err(format!("unknown foxglove.SceneEntityDeletionType {v}")),
        }
    }
}

/// `foxglove.SceneEntityDeletion`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SceneEntityDeletion {
    /// Entities earlier than this are deleted.
    pub timestamp: Time,
    /// What to delete.
    #[serde(rename = "type")]
    pub deletion_type: DeletionType,
    /// The id, for [`DeletionType::MatchingId`].
    pub id: String,
}

/// `foxglove.SceneUpdate`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneUpdate {
    /// Entities to delete (applied before `entities`).
    pub deletions: Vec<SceneEntityDeletion>,
    /// Entities to add or replace.
    pub entities: Vec<SceneEntity>,
}

/// The input applied over one control period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputStats {
    /// Steering angle \[rad\].
    pub steer: f64,
    /// Acceleration \[m/s²\].
    pub accel: f64,
}

/// `leapo.PlannerStats`: one control period's plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannerStats {
    /// Timestamp (the period's start, simulated time).
    pub timestamp: Time,
    /// Step index k.
    pub step: u32,
    /// Plan status name (`converged`, `max_iterations`, `infeasible`, `fallback_braking`, ...).
    pub status: String,
    /// Whether the plan is the optimiser's and meets the collision constraints.
    pub ok: bool,
    /// Whether the plan is a fallback.
    pub fallback: bool,
    /// Whether the loop's recovery mode chose the applied input.
    pub recovery: bool,
    /// SCP iterations (convex subproblems).
    pub iterations: u32,
    /// Planner wall time \[ms\].
    pub solve_time_ms: f64,
    /// NLP objective at the plan (`null` if not finite).
    pub cost: Option<f64>,
    /// Largest margin shortfall \[m\] (`null` if not finite).
    pub max_violation: Option<f64>,
    /// Smallest planned clearance to the inflated boxes over the horizon \[m\] (`null` with no
    /// obstacle in range).
    pub planned_clearance: Option<f64>,
    /// Smallest exact clearance of the robot to the true obstacle discs now \[m\] (`null` with
    /// no obstacle).
    pub true_clearance: Option<f64>,
    /// Obstacles the planner saw.
    pub planned_obstacles: u32,
    /// The applied input.
    pub input: InputStats,
    /// The robot's speed \[m/s\].
    pub speed: f64,
    /// ||p_k − r(t_k)|| \[m\].
    pub tracking_error: f64,
}

/// A GP's hyperparameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Hyperparameters {
    /// Signal variance σ_f² \[(m/s)²\].
    pub signal_variance: f64,
    /// Length scale ℓ \[s\].
    pub length_scale: f64,
    /// Noise variance σ² \[(m/s)²\].
    pub noise_variance: f64,
}

/// A pair of per-axis values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Axes<T> {
    /// x axis.
    pub x: T,
    /// y axis.
    pub y: T,
}

/// A GP-based predictor's model after its update.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelStats {
    /// Prior mean in use: `prior`, `constant` or `gru`.
    pub mean_source: String,
    /// Displacements the GPs were fitted on.
    pub data_points: u32,
    /// Fitted hyperparameters.
    pub hyperparameters: Axes<Hyperparameters>,
    /// Negative log marginal likelihood at the fit (`null` if not finite).
    pub nll: Axes<Option<f64>>,
    /// Quasi-Newton iterations of the two fits.
    pub gp_iterations: u32,
    /// GRU training loss (normalised units), `null` before it trains.
    pub gru_loss: Option<f64>,
}

/// One obstacle's predictor this period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstaclePredictorStats {
    /// Index of the obstacle in the scenario (entity `obstacle_<index>`).
    pub obstacle: u32,
    /// Whether it is within detection range (observed and predicted).
    pub tracked: bool,
    /// The model's statistics (`null` when untracked, or for predictors without a model).
    pub model: Option<ModelStats>,
}

/// `leapo.PredictorStats`: every obstacle's predictor after one period's update.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictorStats {
    /// Timestamp (simulated time).
    pub timestamp: Time,
    /// Step index k.
    pub step: u32,
    /// Predictor name.
    pub predictor: String,
    /// Per obstacle, in scenario order.
    pub obstacles: Vec<ObstaclePredictorStats>,
}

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
    /// The name of its schema.
    pub fn schema_name(&self) -> &'static str {
        use super::schemas;
        match self {
            Self::FrameTransform(_) => schemas::FRAME_TRANSFORM.name,
            Self::PoseInFrame(_) => schemas::POSE_IN_FRAME.name,
            Self::SceneUpdate(_) => schemas::SCENE_UPDATE.name,
            Self::PlannerStats(_) => schemas::PLANNER_STATS.name,
            Self::PredictorStats(_) => schemas::PREDICTOR_STATS.name,
        }
    }

    /// Its JSON encoding.
    pub fn to_json(&self) -> Vec<u8> {
        let encoded = match self {
            Self::FrameTransform(m) => serde_json::to_vec(m),
            Self::PoseInFrame(m) => serde_json::to_vec(m),
            Self::SceneUpdate(m) => serde_json::to_vec(m),
            Self::PlannerStats(m) => serde_json::to_vec(m),
            Self::PredictorStats(m) => serde_json::to_vec(m),
        };
        // Plain structs of numbers, strings and vectors, with string keys: cannot fail.
        encoded.expect("log messages serialise")
    }

    /// Decodes a message of schema `schema_name` from JSON.
    ///
    /// # Errors
    /// The JSON error, or an error naming an unknown schema.
    pub fn from_json(schema_name: &str, data: &[u8]) -> Result<Self, String> {
        use super::schemas;
        let e = |e: serde_json::Error| e.to_string();
        Ok(match schema_name {
            n if n == schemas::FRAME_TRANSFORM.name => {
                Self::FrameTransform(serde_json::from_slice(data).map_err(e)?)
            }
            n if n == schemas::POSE_IN_FRAME.name => {
                Self::PoseInFrame(serde_json::from_slice(data).map_err(e)?)
            }
            n if n == schemas::SCENE_UPDATE.name => {
                Self::SceneUpdate(serde_json::from_slice(data).map_err(e)?)
            }
            n if n == schemas::PLANNER_STATS.name => {
                Self::PlannerStats(serde_json::from_slice(data).map_err(e)?)
            }
            n if n == schemas::PREDICTOR_STATS.name => {
                Self::PredictorStats(serde_json::from_slice(data).map_err(e)?)
            }
            other => return Err(format!("unknown schema `{other}`")),
        })
    }
}

/// `Some(x)` when `x` is finite.
pub(crate) fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}
