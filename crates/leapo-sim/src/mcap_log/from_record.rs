//! A run record turned into the log's messages, step by step.

use leapo_core::{
    predictor::{MeanSource, PredictorStats as CoreStats},
    robot::{RobotShape, RobotState},
};
use nalgebra::Vector2;

use super::messages::{
    Axes, Color, CubePrimitive, CylinderPrimitive, DeletionType, FrameTransform, Hyperparameters,
    InputStats, LinePrimitive, LineType, ModelStats, ObstaclePredictorStats, Payload, PlannerStats,
    Pose, PoseInFrame, PredictorStats, Quaternion, SceneEntity, SceneEntityDeletion, SceneUpdate,
    SpherePrimitive, Time, Vector3, finite,
};
use crate::closed_loop::{RunRecord, StepRecord};

/// The fixed frame of every scene entity and pose.
pub const WORLD_FRAME: &str = "world";
/// The robot's body frame, published on `/tf`.
pub const ROBOT_FRAME: &str = "robot";

const ROBOT_COLOR: Color = Color::rgba(0.12, 0.47, 0.71, 0.85);
const REFERENCE_COLOR: Color = Color::rgba(0.5, 0.5, 0.5, 1.0);
const OBSTACLE_TRACKED: Color = Color::rgba(0.84, 0.15, 0.16, 0.85);
const OBSTACLE_UNTRACKED: Color = Color::rgba(0.6, 0.6, 0.6, 0.6);
const PLAN_OK: Color = Color::rgba(0.17, 0.63, 0.17, 1.0);
const PLAN_NOT_OK: Color = Color::rgba(1.0, 0.5, 0.05, 1.0);
const PLAN_FALLBACK: Color = Color::rgba(0.84, 0.15, 0.16, 1.0);
/// Height of the flat cubes and cylinders \[m\].
const SLAB: f64 = 0.2;

/// Scene coordinates are rounded to 0.1 mm and quaternions to 1e-6: far below what a viewer
/// shows, and short decimals make the JSON smaller and faster to write and compress. The
/// statistics topics keep full precision.
fn round_to(x: f64, unit: f64) -> f64 {
    (x / unit).round() * unit
}

fn v3(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3::new(round_to(x, 1e-4), round_to(y, 1e-4), round_to(z, 1e-4))
}

fn quat(yaw: f64) -> Quaternion {
    let q = Quaternion::yaw(yaw);
    Quaternion {
        x: 0.0,
        y: 0.0,
        z: round_to(q.z, 1e-6),
        w: round_to(q.w, 1e-6),
    }
}

fn pose(x: f64, y: f64, z: f64, yaw: f64) -> Pose {
    Pose {
        position: v3(x, y, z),
        orientation: quat(yaw),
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

/// Every message of `record`, in time order (and in [`super::TOPICS`] order within a step).
///
/// `shape` is the robot rectangle the run used (the record does not keep it).
pub fn run_messages(record: &RunRecord, shape: &RobotShape) -> Vec<LogMessage> {
    // The reference r(t) = (x0 + speed t, y) is a straight line: its first and last points
    // are the whole path.
    let reference_path: Vec<Vector3> = [record.steps.first(), record.steps.last()]
        .into_iter()
        .flatten()
        .map(|s| v3(s.reference.x, s.reference.y, 0.0))
        .collect();
    let mut out = Vec::with_capacity(record.steps.len() * super::TOPICS.len());
    for step in &record.steps {
        let log_time = step_nanos(step);
        let stamp = Time::from_nanos(log_time);
        let mut push = |topic: &'static str, payload: Payload| {
            out.push(LogMessage {
                topic,
                log_time,
                payload,
            })
        };
        let s = &step.state;
        push("/tf", Payload::FrameTransform(transform(stamp, s)));
        push(
            "/robot/pose",
            Payload::PoseInFrame(PoseInFrame {
                timestamp: stamp,
                frame_id: WORLD_FRAME.into(),
                pose: pose(s.x, s.y, 0.0, s.theta),
            }),
        );
        push(
            "/robot/footprint",
            Payload::SceneUpdate(footprint(stamp, s, shape)),
        );
        push(
            "/reference",
            Payload::SceneUpdate(reference(stamp, &reference_path, &step.reference)),
        );
        push("/obstacles/truth", Payload::SceneUpdate(truth(stamp, step)));
        let Some(plan) = &step.plan else { continue };
        push("/robot/plan", Payload::SceneUpdate(plan_scene(stamp, step)));
        push(
            "/obstacles/prediction",
            Payload::SceneUpdate(predictions(stamp, step)),
        );
        let true_clearance = step
            .obstacles
            .iter()
            .map(|o| o.clearance)
            .fold(f64::INFINITY, f64::min);
        let input = step.input.unwrap_or_default();
        push(
            "/planner/stats",
            Payload::PlannerStats(PlannerStats {
                timestamp: stamp,
                step: step.step as u32,
                status: plan.status.name().into(),
                ok: plan.ok(),
                fallback: plan.is_fallback(),
                recovery: step.recovery,
                iterations: plan.iterations as u32,
                solve_time_ms: plan.solve_time.as_secs_f64() * 1e3,
                cost: finite(plan.cost),
                max_violation: finite(plan.max_violation),
                planned_clearance: finite(plan.min_clearance()),
                true_clearance: finite(true_clearance),
                planned_obstacles: step.planned_obstacles.len() as u32,
                input: InputStats {
                    steer: input.steer,
                    accel: input.accel,
                },
                speed: s.v,
                tracking_error: (s.position() - step.reference).norm(),
            }),
        );
        push(
            "/predictor/stats",
            Payload::PredictorStats(PredictorStats {
                timestamp: stamp,
                step: step.step as u32,
                predictor: record.predictor.clone(),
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
        );
    }
    out
}

fn transform(stamp: Time, s: &RobotState) -> FrameTransform {
    FrameTransform {
        timestamp: stamp,
        parent_frame_id: WORLD_FRAME.into(),
        child_frame_id: ROBOT_FRAME.into(),
        translation: v3(s.x, s.y, 0.0),
        rotation: quat(s.theta),
    }
}

fn line(points: Vec<Vector3>, color: Color, thickness: f64, line_type: LineType) -> LinePrimitive {
    LinePrimitive {
        line_type,
        pose: Pose::default(),
        thickness,
        scale_invariant: false,
        points,
        color,
        colors: Vec::new(),
        indices: Vec::new(),
    }
}

fn footprint(stamp: Time, s: &RobotState, shape: &RobotShape) -> SceneUpdate {
    let mut e = SceneEntity::new(stamp, WORLD_FRAME, "robot");
    e.cubes.push(CubePrimitive {
        pose: pose(s.x, s.y, 0.5 * SLAB, s.theta),
        size: v3(2.0 * shape.half_length, 2.0 * shape.half_width, SLAB),
        color: ROBOT_COLOR,
    });
    let corners = shape
        .corners(s)
        .iter()
        .map(|c| v3(c.x, c.y, SLAB))
        .collect();
    e.lines
        .push(line(corners, ROBOT_COLOR, 0.08, LineType::LineLoop));
    SceneUpdate {
        deletions: Vec::new(),
        entities: vec![e],
    }
}

fn reference(stamp: Time, path: &[Vector3], now: &Vector2<f64>) -> SceneUpdate {
    let mut e = SceneEntity::new(stamp, WORLD_FRAME, "reference");
    e.lines.push(line(
        path.to_vec(),
        REFERENCE_COLOR,
        0.1,
        LineType::LineStrip,
    ));
    e.spheres.push(SpherePrimitive {
        pose: pose(now.x, now.y, 0.0, 0.0),
        size: v3(0.6, 0.6, 0.6),
        color: REFERENCE_COLOR,
    });
    SceneUpdate {
        deletions: Vec::new(),
        entities: vec![e],
    }
}

fn truth(stamp: Time, step: &StepRecord) -> SceneUpdate {
    let entities = step
        .obstacles
        .iter()
        .enumerate()
        .map(|(j, o)| {
            let mut e = SceneEntity::new(stamp, WORLD_FRAME, format!("obstacle_{j}"));
            e.cylinders.push(CylinderPrimitive {
                pose: pose(o.truth.x, o.truth.y, 0.5 * SLAB, 0.0),
                size: v3(2.0 * o.radius, 2.0 * o.radius, SLAB),
                bottom_scale: 1.0,
                top_scale: 1.0,
                color: if o.tracked {
                    OBSTACLE_TRACKED
                } else {
                    OBSTACLE_UNTRACKED
                },
            });
            e
        })
        .collect();
    SceneUpdate {
        deletions: Vec::new(),
        entities,
    }
}

fn plan_scene(stamp: Time, step: &StepRecord) -> SceneUpdate {
    let mut e = SceneEntity::new(stamp, WORLD_FRAME, "plan");
    if let Some(plan) = &step.plan {
        let color = if plan.is_fallback() {
            PLAN_FALLBACK
        } else if plan.ok() {
            PLAN_OK
        } else {
            PLAN_NOT_OK
        };
        let points = std::iter::once(&step.state)
            .chain(&plan.states)
            .map(|s| v3(s.x, s.y, SLAB))
            .collect();
        e.lines.push(line(points, color, 0.15, LineType::LineStrip));
    }
    SceneUpdate {
        deletions: Vec::new(),
        entities: vec![e],
    }
}

/// One entity `prediction_<j>` per tracked obstacle: a cube per horizon step i = 1..H, the
/// γ-box of the centre grown by the disc radius (what the planner keeps the robot out of,
/// up to the rounded corners), fading with i, and the line of predicted centres. Untracked
/// obstacles' entities are deleted.
fn predictions(stamp: Time, step: &StepRecord) -> SceneUpdate {
    let mut update = SceneUpdate {
        deletions: Vec::new(),
        entities: Vec::new(),
    };
    for (j, o) in step.obstacles.iter().enumerate() {
        let id = format!("prediction_{j}");
        let Some(p) = &o.prediction else {
            update.deletions.push(SceneEntityDeletion {
                timestamp: stamp,
                deletion_type: DeletionType::MatchingId,
                id,
            });
            continue;
        };
        let mut e = SceneEntity::new(stamp, WORLD_FRAME, id);
        let h = p.mean().len().max(1) as f64;
        for (i, (m, d)) in p.mean().iter().zip(p.half_widths()).enumerate() {
            let fade = 1.0 - i as f64 / h;
            e.cubes.push(CubePrimitive {
                pose: pose(m.x, m.y, 0.01 * (i + 1) as f64, 0.0),
                size: v3(2.0 * (d.x + o.radius), 2.0 * (d.y + o.radius), 0.02),
                color: Color::rgba(1.0, 0.5, 0.05, 0.08 + 0.22 * fade),
            });
        }
        let centres = std::iter::once(&o.truth)
            .chain(p.mean())
            .map(|m| v3(m.x, m.y, SLAB))
            .collect();
        e.lines.push(line(
            centres,
            Color::rgba(1.0, 0.5, 0.05, 1.0),
            0.1,
            LineType::LineStrip,
        ));
        update.entities.push(e);
    }
    update
}

fn model_stats(s: &CoreStats) -> ModelStats {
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
        hyperparameters: Axes {
            x: hyp(0),
            y: hyp(1),
        },
        nll: Axes {
            x: finite(s.nll[0]),
            y: finite(s.nll[1]),
        },
        gp_iterations: s.gp_iterations as u32,
        gru_loss: s.gru_loss.and_then(finite),
    }
}
