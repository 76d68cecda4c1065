//! The robot-side runtime: everything a robot stack needs each control period, behind one call.
//!
//! [`Navigator::step`] takes the time, the robot's state, the reference r_1..r_H and the objects
//! the perception reports ([`TrackedObject`]s, keyed by id), and returns a [`Decision`]: the
//! input to apply and where it comes from ([`InputSource`]), the plan, and what was avoided.
//! Inside it keeps one predictor per id (starting, continuing and forgetting tracks), re-times
//! each prediction to the planner's step times now + iτ, gives a track whose model failed a
//! conservative constant-velocity box, shifts the planner's warm start by the periods that
//! elapsed, and runs the [`Recovery`] mode (resetting the planner after a recovery input).
//!
//! [`Navigator::step_published`] also hands the period's messages (the decision, every track's
//! last observation, prediction and predictor) to a [`NavigatorSink`] the caller implements, for
//! a robot stack that publishes them on its own server or log.
//!
//! Time is passed in, never read from a clock; there is no I/O.

mod coarse_boxes;
mod decision;
mod error;
mod goal;
mod messages;
mod navigator;
mod period_grid;
mod recovery;
mod route;
mod settings;
mod track;
mod tracked_object;

pub use coarse_boxes::CoarseBoxes;
pub use decision::{Decision, InputSource};
pub use error::RuntimeError;
pub use goal::Goal;
pub use messages::{NavigatorMessages, NavigatorSink, TrackMessage};
pub use navigator::{MAX_COORDINATE, Navigator, PredictorFactory};
pub use recovery::{Recovery, RecoverySettings};
pub use route::RouteSettings;
pub use settings::{NavigatorPreset, NavigatorSettings};
pub use tracked_object::TrackedObject;
