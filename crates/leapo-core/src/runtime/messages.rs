//! What the navigator hands out each period for a caller to log or publish (a Foxglove
//! server, ROS topics, a file): no I/O here, the caller's [`NavigatorSink`] does it.

use nalgebra::Vector2;

use super::{Decision, TrackedObject};
use crate::{
    predictor::{Prediction, PredictorError},
    robot::RobotState,
};

/// One period of [`Navigator::step_published`](super::Navigator::step_published): what it
/// was given, what it decided, and every track it keeps. Borrowed from the navigator for the
/// duration of [`NavigatorSink::publish`].
#[derive(Debug)]
pub struct NavigatorMessages<'a, P: ?Sized> {
    /// The period's time `now` \[s\].
    pub now: f64,
    /// The robot state planned from.
    pub state: &'a RobotState,
    /// The reference r_1..r_H at now + iτ.
    pub reference: &'a [Vector2<f64>],
    /// The decision: input and its source, the plan (with its status) and the boxes avoided
    /// per track id.
    pub decision: &'a Decision,
    /// Every current track, by ascending id.
    pub tracks: Vec<TrackMessage<'a, P>>,
}

/// One track of a [`NavigatorMessages`].
#[derive(Debug)]
pub struct TrackMessage<'a, P: ?Sized> {
    /// The track's latest observation (id, time, position, radius).
    pub object: TrackedObject,
    /// Its model's prediction after that observation (steps 1..H after `object.time`, before
    /// re-timing), or the error its model failed with.
    pub prediction: Result<&'a Prediction, &'a PredictorError>,
    /// Its predictor, for statistics of the caller's predictor type
    /// (`ObstaclePredictor::stats`, say).
    pub predictor: &'a P,
}

/// Where a navigator's messages go: implemented by the caller, called once per successful
/// [`Navigator::step_published`](super::Navigator::step_published).
pub trait NavigatorSink<P: ?Sized> {
    /// Takes one period's messages.
    fn publish(&mut self, messages: &NavigatorMessages<'_, P>);
}

/// A closure is a sink.
impl<P: ?Sized, F: FnMut(&NavigatorMessages<'_, P>)> NavigatorSink<P> for F {
    fn publish(&mut self, messages: &NavigatorMessages<'_, P>) {
        self(messages)
    }
}
