//! A crowd episode as an MCAP log: the robot, every person present (tracked or not), the
//! boxes the navigator planned around, the plan and its statistics, period by period.
//!
//! At crowd scale people come and go: each period's `/obstacles/truth` and
//! `/obstacles/prediction` updates first delete every entity of their topic, then add one per
//! person (`person_<track>`, red when tracked, grey when not) or per tracked person's boxes
//! (`prediction_<track>`), so a viewer never shows someone who has left.

use std::{collections::BTreeMap, path::Path};

use foxglove::messages::{
    SceneEntityDeletion, SceneUpdate, Timestamp, scene_entity_deletion::Type as DeletionType,
};
use leapo_core::robot::RobotShape;

use super::{
    LogError, LogMessage, LogSummary,
    from_record::{
        PeriodScene, disc_entity, p3, period_messages, plan_stats, prediction_entity, timestamp,
    },
    stats::{InputStats, PlannerStats, finite},
    writer::{metrics_json, write_file, write_messages},
};
use crate::crowd::{EpisodeRecord, EpisodeStep};

/// Every message of `record` (people of disc `radius`, robot `shape`), in time order; the
/// reference line runs from the task's start to its goal.
pub fn episode_messages(
    record: &EpisodeRecord,
    shape: &RobotShape,
    radius: f64,
) -> Vec<LogMessage> {
    let task = &record.metrics.task;
    let line = [
        p3(task.start[0], task.start[1], 0.0),
        p3(task.goal[0], task.goal[1], 0.0),
    ];
    let mut out = Vec::new();
    for (k, step) in record.steps.iter().enumerate() {
        let log_time = (step.time * 1e9).round().max(0.0) as u64;
        let stamp = timestamp(log_time);
        let now = step
            .reference
            .first()
            .copied()
            .unwrap_or(step.state.position());
        let planned = step.plan.as_ref().map(|plan| {
            let stats = PlannerStats {
                recovery: step.recovery,
                true_clearance: finite(step.clearance),
                planned_obstacles: step.boxes.len() as u32,
                input: InputStats {
                    steer: step.input.steer,
                    accel: step.input.accel,
                },
                ..plan_stats(stamp, k as u32, plan, &step.state, &now)
            };
            (plan, boxes(stamp, step), stats)
        });
        period_messages(
            PeriodScene {
                log_time,
                state: &step.state,
                shape,
                reference_path: &line,
                reference_now: now,
                truth: people(stamp, step, radius),
                planned,
            },
            &mut out,
        );
    }
    out
}

/// A deletion of every entity of the topic, before the period's own.
fn delete_all(stamp: Timestamp) -> Vec<SceneEntityDeletion> {
    vec![SceneEntityDeletion {
        timestamp: Some(stamp),
        r#type: DeletionType::All as i32,
        id: String::new(),
    }]
}

fn people(stamp: Timestamp, step: &EpisodeStep, radius: f64) -> SceneUpdate {
    let entities = step
        .people
        .iter()
        .map(|&(j, p, tracked)| disc_entity(stamp, format!("person_{j}"), &p, radius, tracked))
        .collect();
    SceneUpdate {
        deletions: delete_all(stamp),
        entities,
    }
}

fn boxes(stamp: Timestamp, step: &EpisodeStep) -> SceneUpdate {
    let entities = step
        .boxes
        .iter()
        .filter_map(|(id, o)| {
            // Drawn from the person's present position (the first box's centre without it).
            let now = step
                .people
                .iter()
                .find(|p| p.0 as u64 == *id)
                .map(|p| p.1)
                .or_else(|| o.centers.first().copied())?;
            Some(prediction_entity(
                stamp,
                format!("prediction_{id}"),
                &now,
                &o.centers,
                &o.half_widths,
                o.radius,
            ))
        })
        .collect();
    SceneUpdate {
        deletions: delete_all(stamp),
        entities,
    }
}

/// Writes `record` as an MCAP log to the file `path` (creating its folder), with a
/// `leapo.crowd_episode` metadata record: `scene`, `episode`, `predictor` and the episode's
/// measures as JSON.
///
/// # Errors
/// [`LogError::Io`] when the folder or file cannot be created or written, [`LogError::Mcap`]
/// when the MCAP writer fails.
pub fn write_episode_file(
    path: &Path,
    record: &EpisodeRecord,
    shape: &RobotShape,
    radius: f64,
    labels: [(&str, String); 3],
) -> Result<LogSummary, LogError> {
    let messages = episode_messages(record, shape, radius);
    let mut metadata: BTreeMap<String, String> = labels
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    metadata.insert("metrics".into(), metrics_json(&record.metrics)?);
    write_file(path, |file| {
        let file = write_messages(file, &messages, "leapo.crowd_episode", metadata)?;
        Ok((file, messages.len() as u64))
    })
}
