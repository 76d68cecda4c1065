//! A run record turned into the log's messages, step by step.

use leapo_core::{
    planner::Plan,
    predictor::{MeanSource, PredictorStats as CoreStats},
    robot::{RobotShape, RobotState},
};
use nalgebra::Vector2;

use foxglove::messages::{
    Color, CubePrimitive, CylinderPrimitive, FrameTransform, LinePrimitive, Point3, Pose,
    PoseInFrame, Quaternion, SceneEntity, SceneEntityDeletion, SceneUpdate, SpherePrimitive,
    Timestamp, Vector3, line_primitive::Type as LineType,
    scene_entity_deletion::Type as DeletionType,
};

use super::{
    payload::Payload,
    stats::{
        AxisHyperparameters, AxisNll, Hyperparameters, InputStats, ModelStats,
        ObstaclePredictorStats, PlannerStats, PredictorStats, finite,
    },
};
use crate::closed_loop::{RunRecord, StepRecord};

/// The fixed frame of every scene entity and pose.
pub const WORLD_FRAME: &str = "world";
/// The robot's body frame, published on `/tf`.
pub const ROBOT_FRAME: &str = "robot";

const ROBOT_COLOR: Color = rgba(0.12, 0.47, 0.71, 0.85);
const REFERENCE_COLOR: Color = rgba(0.5, 0.5, 0.5, 1.0);
const OBSTACLE_TRACKED: Color = rgba(0.84, 0.15, 0.16, 0.85);
const OBSTACLE_UNTRACKED: Color = rgba(0.6, 0.6, 0.6, 0.6);
const PLAN_OK: Color = rgba(0.17, 0.63, 0.17, 1.0);
const PLAN_NOT_OK: Color = rgba(1.0, 0.5, 0.05, 1.0);
const PLAN_FALLBACK: Color = rgba(0.84, 0.15, 0.16, 1.0);
/// Height of the flat cubes and cylinders \[m\].
const SLAB: f64 = 0.2;

const fn rgba(r: f64, g: f64, b: f64, a: f64) -> Color {
    Color { r, g, b, a }
}

fn v3(x: f64, y: f64, z: f64) -> Option<Vector3> {
    Some(Vector3 { x, y, z })
}

pub(crate) fn p3(x: f64, y: f64, z: f64) -> Point3 {
    Point3 { x, y, z }
}

/// A rotation by `yaw` \[rad\] about z.
fn yaw(yaw: f64) -> Option<Quaternion> {
    let (s, c) = (0.5 * yaw).sin_cos();
    Some(Quaternion {
        x: 0.0,
        y: 0.0,
        z: s,
        w: c,
    })
}

/// A planar pose: (x, y, z) and a heading \[rad\].
fn pose(x: f64, y: f64, z: f64, heading: f64) -> Option<Pose> {
    Some(Pose {
        position: v3(x, y, z),
        orientation: yaw(heading),
    })
}

fn entity(stamp: Timestamp, id: impl Into<String>) -> SceneEntity {
    SceneEntity {
        timestamp: Some(stamp),
        frame_id: WORLD_FRAME.into(),
        id: id.into(),
        ..SceneEntity::default()
    }
}

fn scene(entities: Vec<SceneEntity>) -> SceneUpdate {
    SceneUpdate {
        deletions: Vec::new(),
        entities,
    }
}

/// One message of the log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    /// Its topic (one of [`super::TOPICS`]).
    pub topic: &'static str,
    /// Log and publish time: the simulated time \[ns\].
    pub log_time: u64,
    /// The message.
    pub payload: Payload,
}

/// The simulated time of a step \[ns\].
pub fn step_nanos(step: &StepRecord) -> u64 {
    (step.time * 1e9).round().max(0.0) as u64
}

/// A timestamp `ns` nanoseconds after zero (saturating at `u32::MAX` seconds).
pub(crate) fn timestamp(ns: u64) -> Timestamp {
    let sec = u32::try_from(ns / 1_000_000_000).unwrap_or(u32::MAX);
    Timestamp::new(sec, (ns % 1_000_000_000) as u32)
}

/// Every message of `record`, in time order (and in [`super::TOPICS`] order within a step).
///
/// `shape` is the robot rectangle the run used (the record does not keep it).
pub fn run_messages(record: &RunRecord, shape: &RobotShape) -> Vec<LogMessage> {
    // The reference r(t) = (x0 + speed t, y) is a straight line: its first and last points
    // are the whole path.
    let (Some(first), Some(last)) = (record.steps.first(), record.steps.last()) else {
        return Vec::new();
    };
    let reference_path = [first.reference, last.reference];
    let mut out = Vec::with_capacity(record.steps.len() * super::TOPICS.len());
    for step in &record.steps {
        step_messages(step, &record.predictor, &reference_path, shape, &mut out);
    }
    out
}

/// The messages of one step of a run, appended to `out` in [`super::TOPICS`] order: what
/// [`run_messages`] gives for the step, available as soon as the step is done (for a live
/// view). `predictor` names the run's predictor, `reference_path` is the first and last point
/// of the reference line, `shape` the robot rectangle.
pub fn step_messages(
    step: &StepRecord,
    predictor: &str,
    reference_path: &[Vector2<f64>; 2],
    shape: &RobotShape,
    out: &mut Vec<LogMessage>,
) {
    let reference_path: Vec<Point3> = reference_path.iter().map(|r| p3(r.x, r.y, 0.0)).collect();
    let log_time = step_nanos(step);
    let stamp = timestamp(log_time);
    let s = &step.state;
    let planned = step.plan.as_ref().map(|plan| {
        let true_clearance = step
            .obstacles
            .iter()
            .map(|o| o.clearance)
            .fold(f64::INFINITY, f64::min);
        let input = step.input.unwrap_or_default();
        let stats = PlannerStats {
            recovery: step.recovery,
            true_clearance: finite(true_clearance),
            planned_obstacles: step.planned_obstacles.len() as u32,
            input: InputStats {
                steer: input.steer,
                accel: input.accel,
            },
            ..plan_stats(stamp, step.step as u32, plan, s, &step.reference)
        };
        (plan, predictions(stamp, step), stats)
    });
    let has_plan = planned.is_some();
    period_messages(
        PeriodScene {
            log_time,
            state: s,
            shape,
            reference_path: &reference_path,
            reference_now: step.reference,
            truth: truth(stamp, step),
            planned,
        },
        out,
    );
    if !has_plan {
        return;
    }
    out.push(LogMessage {
        topic: "/predictor/stats",
        log_time,
        payload: Payload::PredictorStats(PredictorStats {
            timestamp: stamp,
            step: step.step as u32,
            predictor: predictor.into(),
            obstacles: step
                .obstacles
                .iter()
                .enumerate()
                .map(|(j, o)| ObstaclePredictorStats {
                    obstacle: j as u32,
                    tracked: o.tracked,
                    model: o.stats.as_ref().map(model_stats),
                })
                .collect(),
        }),
    });
}

/// What one period shows, in a run or a crowd episode.
pub(crate) struct PeriodScene<'a> {
    /// Log time \[ns\].
    pub log_time: u64,
    /// The robot's state.
    pub state: &'a RobotState,
    /// The robot rectangle.
    pub shape: &'a RobotShape,
    /// The reference line.
    pub reference_path: &'a [Point3],
    /// The reference point now.
    pub reference_now: Vector2<f64>,
    /// The obstacles' (people's) true positions.
    pub truth: SceneUpdate,
    /// When a plan was made: the plan, the boxes planned around and the planner's statistics.
    pub planned: Option<(&'a Plan, SceneUpdate, PlannerStats)>,
}

/// The period's messages, appended to `out` in [`super::TOPICS`] order (but
/// `/predictor/stats`, which only a run has).
pub(crate) fn period_messages(scene: PeriodScene<'_>, out: &mut Vec<LogMessage>) {
    let log_time = scene.log_time;
    let stamp = timestamp(log_time);
    let mut push = |topic: &'static str, payload: Payload| {
        out.push(LogMessage {
            topic,
            log_time,
            payload,
        })
    };
    for (topic, payload) in robot_messages(stamp, scene.state, scene.shape) {
        push(topic, payload);
    }
    push(
        "/reference",
        Payload::SceneUpdate(reference(stamp, scene.reference_path, &scene.reference_now)),
    );
    push("/obstacles/truth", Payload::SceneUpdate(scene.truth));
    let Some((plan, boxes, stats)) = scene.planned else {
        return;
    };
    push(
        "/robot/plan",
        Payload::SceneUpdate(plan_scene(stamp, scene.state, plan)),
    );
    push("/obstacles/prediction", Payload::SceneUpdate(boxes));
    push("/planner/stats", Payload::PlannerStats(stats));
}

/// The robot's messages: `/tf`, `/robot/pose` and `/robot/footprint`.
pub(crate) fn robot_messages(
    stamp: Timestamp,
    s: &RobotState,
    shape: &RobotShape,
) -> [(&'static str, Payload); 3] {
    [
        ("/tf", Payload::FrameTransform(transform(stamp, s))),
        (
            "/robot/pose",
            Payload::PoseInFrame(PoseInFrame {
                timestamp: Some(stamp),
                frame_id: WORLD_FRAME.into(),
                pose: pose(s.x, s.y, 0.0, s.theta),
            }),
        ),
        (
            "/robot/footprint",
            Payload::SceneUpdate(footprint(stamp, s, shape)),
        ),
    ]
}

/// The statistics of `plan` made at period `step` from `state` with the reference at
/// `reference_now`; what only the caller knows (the applied input, whether recovery chose it,
/// the true clearance, the obstacles planned around) is left empty.
pub(crate) fn plan_stats(
    stamp: Timestamp,
    step: u32,
    plan: &Plan,
    state: &RobotState,
    reference_now: &Vector2<f64>,
) -> PlannerStats {
    PlannerStats {
        timestamp: stamp,
        step,
        status: plan.status.name().into(),
        ok: plan.ok(),
        fallback: plan.is_fallback(),
        recovery: false,
        iterations: plan.iterations as u32,
        solve_time_ms: plan.solve_time.as_secs_f64() * 1e3,
        cost: finite(plan.cost),
        max_violation: finite(plan.max_violation),
        planned_clearance: finite(plan.min_clearance()),
        true_clearance: None,
        planned_obstacles: 0,
        input: InputStats {
            steer: 0.0,
            accel: 0.0,
        },
        speed: state.v,
        tracking_error: (state.position() - reference_now).norm(),
    }
}

fn transform(stamp: Timestamp, s: &RobotState) -> FrameTransform {
    FrameTransform {
        timestamp: Some(stamp),
        parent_frame_id: WORLD_FRAME.into(),
        child_frame_id: ROBOT_FRAME.into(),
        translation: v3(s.x, s.y, 0.0),
        rotation: yaw(s.theta),
    }
}

fn line(points: Vec<Point3>, color: Color, thickness: f64, line_type: LineType) -> LinePrimitive {
    LinePrimitive {
        r#type: line_type as i32,
        pose: pose(0.0, 0.0, 0.0, 0.0),
        thickness,
        points,
        color: Some(color),
        ..LinePrimitive::default()
    }
}

fn footprint(stamp: Timestamp, s: &RobotState, shape: &RobotShape) -> SceneUpdate {
    let mut e = entity(stamp, "robot");
    let size = v3(2.0 * shape.half_length, 2.0 * shape.half_width, SLAB);
    let pose = pose(s.x, s.y, 0.5 * SLAB, s.theta);
    if shape.disc {
        e.cylinders.push(CylinderPrimitive {
            pose,
            size,
            bottom_scale: 1.0,
            top_scale: 1.0,
            color: Some(ROBOT_COLOR),
        });
    } else {
        e.cubes.push(CubePrimitive {
            pose,
            size,
            color: Some(ROBOT_COLOR),
        });
    }
    let outline = shape
        .outline(s)
        .iter()
        .map(|c| p3(c.x, c.y, SLAB))
        .collect();
    e.lines
        .push(line(outline, ROBOT_COLOR, 0.08, LineType::LineLoop));
    scene(vec![e])
}

pub(crate) fn reference(stamp: Timestamp, path: &[Point3], now: &Vector2<f64>) -> SceneUpdate {
    let mut e = entity(stamp, "reference");
    e.lines.push(line(
        path.to_vec(),
        REFERENCE_COLOR,
        0.1,
        LineType::LineStrip,
    ));
    e.spheres.push(SpherePrimitive {
        pose: pose(now.x, now.y, 0.0, 0.0),
        size: v3(0.6, 0.6, 0.6),
        color: Some(REFERENCE_COLOR),
    });
    scene(vec![e])
}

fn truth(stamp: Timestamp, step: &StepRecord) -> SceneUpdate {
    let entities = step
        .obstacles
        .iter()
        .enumerate()
        .map(|(j, o)| {
            disc_entity(
                stamp,
                format!("obstacle_{j}"),
                &o.truth,
                o.radius,
                o.tracked,
            )
        })
        .collect();
    scene(entities)
}

/// Entity `id` of an obstacle's (or a person's) true disc at `centre`, red when tracked,
/// grey when not.
pub(crate) fn disc_entity(
    stamp: Timestamp,
    id: String,
    centre: &Vector2<f64>,
    radius: f64,
    tracked: bool,
) -> SceneEntity {
    let mut e = entity(stamp, id);
    e.cylinders.push(CylinderPrimitive {
        pose: pose(centre.x, centre.y, 0.5 * SLAB, 0.0),
        size: v3(2.0 * radius, 2.0 * radius, SLAB),
        bottom_scale: 1.0,
        top_scale: 1.0,
        color: Some(if tracked {
            OBSTACLE_TRACKED
        } else {
            OBSTACLE_UNTRACKED
        }),
    });
    e
}

/// The plan from `state` as a line, coloured by its kind (the optimiser's and safe, the
/// optimiser's but short of the margins, a fallback).
pub(crate) fn plan_scene(stamp: Timestamp, state: &RobotState, plan: &Plan) -> SceneUpdate {
    let mut e = entity(stamp, "plan");
    let color = if plan.is_fallback() {
        PLAN_FALLBACK
    } else if plan.ok() {
        PLAN_OK
    } else {
        PLAN_NOT_OK
    };
    let points = std::iter::once(state)
        .chain(&plan.states)
        .map(|s| p3(s.x, s.y, SLAB))
        .collect();
    e.lines.push(line(points, color, 0.15, LineType::LineStrip));
    scene(vec![e])
}

/// One entity `prediction_<j>` per tracked obstacle ([`prediction_entity`]); untracked
/// obstacles' entities are deleted.
fn predictions(stamp: Timestamp, step: &StepRecord) -> SceneUpdate {
    let mut update = scene(Vec::new());
    for (j, o) in step.obstacles.iter().enumerate() {
        let id = format!("prediction_{j}");
        match &o.prediction {
            Some(p) => update.entities.push(prediction_entity(
                stamp,
                id,
                &o.truth,
                p.mean(),
                p.half_widths(),
                o.radius,
            )),
            None => update.deletions.push(deletion(stamp, id)),
        }
    }
    update
}

/// The deletion of entity `id`.
pub(crate) fn deletion(stamp: Timestamp, id: String) -> SceneEntityDeletion {
    SceneEntityDeletion {
        timestamp: Some(stamp),
        r#type: DeletionType::MatchingId as i32,
        id,
    }
}

/// Entity `id` of one obstacle's prediction: a cube per horizon step i = 1..H, the γ-box
/// (`centres`, `half_widths`) grown by the disc `radius` (what the planner keeps the robot out
/// of, up to the rounded corners), fading with i, and the line of predicted centres from `now`
/// (the centre now).
pub(crate) fn prediction_entity(
    stamp: Timestamp,
    id: String,
    now: &Vector2<f64>,
    centres: &[Vector2<f64>],
    half_widths: &[Vector2<f64>],
    radius: f64,
) -> SceneEntity {
    let mut e = entity(stamp, id);
    let h = centres.len().max(1) as f64;
    for (i, (m, d)) in centres.iter().zip(half_widths).enumerate() {
        let fade = 1.0 - i as f64 / h;
        e.cubes.push(CubePrimitive {
            pose: pose(m.x, m.y, 0.01 * (i + 1) as f64, 0.0),
            size: v3(2.0 * (d.x + radius), 2.0 * (d.y + radius), 0.02),
            color: Some(rgba(1.0, 0.5, 0.05, 0.08 + 0.22 * fade)),
        });
    }
    let line_points = std::iter::once(now)
        .chain(centres)
        .map(|m| p3(m.x, m.y, SLAB))
        .collect();
    e.lines.push(line(
        line_points,
        rgba(1.0, 0.5, 0.05, 1.0),
        0.1,
        LineType::LineStrip,
    ));
    e
}

pub(crate) fn model_stats(s: &CoreStats) -> ModelStats {
    let hyp = |i: usize| Hyperparameters {
        signal_variance: s.hyperparameters[i].signal_variance,
        length_scale: s.hyperparameters[i].length_scale,
        noise_variance: s.hyperparameters[i].noise_variance,
    };
    ModelStats {
        mean_source: match s.mean_source {
            MeanSource::Prior => "prior",
            MeanSource::Constant => "constant",
            MeanSource::Gru => "gru",
            MeanSource::LinearDynamics => "linear_dynamics",
        }
        .into(),
        data_points: s.data_points as u32,
        hyperparameters: AxisHyperparameters {
            x: hyp(0),
            y: hyp(1),
        },
        nll: AxisNll {
            x: finite(s.nll[0]),
            y: finite(s.nll[1]),
        },
        gp_iterations: s.gp_iterations as u32,
        gru_loss: s.gru_loss.and_then(finite),
    }
}
