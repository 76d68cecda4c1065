//! The navigator's messages as Foxglove messages, for a robot stack that runs the Foxglove SDK:
//! [`FoxgloveSink`] logs every period on the stack's own [`Context`] (its WebSocket server, its
//! MCAP writer), with the log's topics and schemas.

use std::sync::Arc;

use foxglove::Context;
use leapo_core::{
    predictor::PredictorStats as CoreStats,
    robot::RobotShape,
    runtime::{NavigatorMessages, NavigatorSink},
};

use super::{
    LogError, LogMessage,
    channels::Channels,
    from_record::{
        deletion, model_stats, p3, plan_scene, plan_stats, prediction_entity, reference,
        robot_messages, timestamp,
    },
    payload::Payload,
    stats::{InputStats, ObstaclePredictorStats, PlannerStats, PredictorStats},
};

/// The Foxglove messages of one navigator period, at log time `now` \[ns\]: `/tf`,
/// `/robot/pose`, `/robot/footprint` (the robot's `shape`), `/reference` (r_1..r_H),
/// `/robot/plan`, `/obstacles/prediction` (entity `prediction_<id>` per track, and deletions of
/// the ids in `gone`), `/planner/stats` and `/predictor/stats` (named `predictor`, a track's
/// model statistics from `stats`). `period` numbers the period. The robot does not know the
/// true obstacles, so there is no `/obstacles/truth` and no true clearance.
pub fn navigator_messages<P: ?Sized>(
    messages: &NavigatorMessages<'_, P>,
    shape: &RobotShape,
    period: u32,
    predictor: &str,
    stats: &dyn Fn(&P) -> Option<CoreStats>,
    gone: &[u64],
) -> Vec<LogMessage> {
    let log_time = (messages.now * 1e9).round().max(0.0) as u64;
    let stamp = timestamp(log_time);
    let state = messages.state;
    let decision = messages.decision;
    let mut payloads: Vec<(&'static str, Payload)> = robot_messages(stamp, state, shape).into();
    let path: Vec<_> = messages
        .reference
        .iter()
        .map(|r| p3(r.x, r.y, 0.0))
        .collect();
    if let Some(first) = messages.reference.first() {
        payloads.push((
            "/reference",
            Payload::SceneUpdate(reference(stamp, &path, first)),
        ));
    }
    payloads.push((
        "/robot/plan",
        Payload::SceneUpdate(plan_scene(stamp, state, &decision.plan)),
    ));
    let mut update = foxglove::messages::SceneUpdate::default();
    for track in &messages.tracks {
        let id = format!("prediction_{}", track.object.id);
        match track.prediction {
            Ok(p) => update.entities.push(prediction_entity(
                stamp,
                id,
                &track.object.position,
                p.mean(),
                p.half_widths(),
                track.object.radius,
            )),
            Err(_) => update.deletions.push(deletion(stamp, id)),
        }
    }
    for id in gone {
        update
            .deletions
            .push(deletion(stamp, format!("prediction_{id}")));
    }
    payloads.push(("/obstacles/prediction", Payload::SceneUpdate(update)));
    let reference_now = messages.reference.first().copied().unwrap_or_default();
    payloads.push((
        "/planner/stats",
        Payload::PlannerStats(PlannerStats {
            recovery: decision.source == leapo_core::runtime::InputSource::Recovery,
            planned_obstacles: decision.obstacles.len() as u32,
            input: InputStats {
                steer: decision.input.steer,
                accel: decision.input.accel,
            },
            ..plan_stats(stamp, period, &decision.plan, state, &reference_now)
        }),
    ));
    payloads.push((
        "/predictor/stats",
        Payload::PredictorStats(PredictorStats {
            timestamp: stamp,
            step: period,
            predictor: predictor.into(),
            obstacles: messages
                .tracks
                .iter()
                .map(|track| ObstaclePredictorStats {
                    obstacle: u32::try_from(track.object.id).unwrap_or(u32::MAX),
                    tracked: track.prediction.is_ok(),
                    model: stats(track.predictor).as_ref().map(model_stats),
                })
                .collect(),
        }),
    ));
    payloads
        .into_iter()
        .map(|(topic, payload)| LogMessage {
            topic,
            log_time,
            payload,
        })
        .collect()
}

/// How a sink reads a predictor's model statistics.
type StatsOf<P> = dyn Fn(&P) -> Option<CoreStats> + Send;

/// A [`NavigatorSink`] that logs each period's [`navigator_messages`] on the channels of a
/// Foxglove [`Context`]: whatever sinks the context has (a WebSocket server, an MCAP writer)
/// get the log's topics and schemas. A track's entity is deleted once the navigator has
/// dropped it.
pub struct FoxgloveSink<P: ?Sized> {
    channels: Channels,
    shape: RobotShape,
    predictor: String,
    stats: Box<StatsOf<P>>,
    period: u32,
    shown: Vec<u64>,
    error: Option<LogError>,
}

impl<P: ?Sized> FoxgloveSink<P> {
    /// A sink on `context` for a robot of rectangle `shape`, whose predictors are named
    /// `predictor` and report their model statistics through `stats` (for LEAP-O's predictor,
    /// `|p: &ObstaclePredictor| p.stats().copied()`; `|_| None` for none).
    ///
    /// # Errors
    /// [`LogError::Mcap`] if a channel cannot be registered on `context` (one of the topics
    /// is already there with another schema, say).
    pub fn new(
        context: &Arc<Context>,
        shape: RobotShape,
        predictor: impl Into<String>,
        stats: impl Fn(&P) -> Option<CoreStats> + Send + 'static,
    ) -> Result<Self, LogError> {
        Ok(Self {
            channels: Channels::new(context)?,
            shape,
            predictor: predictor.into(),
            stats: Box::new(stats),
            period: 0,
            shown: Vec::new(),
            error: None,
        })
    }

    /// The first error logging met (a message the SDK could not encode), if any: publishing
    /// cannot return one, and the control loop must not stop for its log.
    pub fn error(&self) -> Option<&LogError> {
        self.error.as_ref()
    }
}

impl<P: ?Sized> NavigatorSink<P> for FoxgloveSink<P> {
    fn publish(&mut self, messages: &NavigatorMessages<'_, P>) {
        let ids: Vec<u64> = messages.tracks.iter().map(|t| t.object.id).collect();
        let gone: Vec<u64> = self
            .shown
            .iter()
            .copied()
            .filter(|id| !ids.contains(id))
            .collect();
        for message in navigator_messages(
            messages,
            &self.shape,
            self.period,
            &self.predictor,
            &*self.stats,
            &gone,
        ) {
            if let Err(e) = self.channels.log(&message) {
                self.error.get_or_insert(e);
            }
        }
        self.shown = ids;
        self.period = self.period.saturating_add(1);
    }
}
