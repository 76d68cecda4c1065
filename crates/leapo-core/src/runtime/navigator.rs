//! The navigator: tracks, predictions, planning and recovery, one `step` per control period.

use std::{
    collections::BTreeMap,
    fmt,
    time::{Duration, Instant},
};

use nalgebra::Vector2;

use super::{
    Decision, Goal, InputSource, NavigatorMessages, NavigatorSettings, NavigatorSink, Recovery,
    RuntimeError, TrackMessage, TrackedObject,
    period_grid::{boxes_at_steps, hold_beyond_horizon, reference_at_period},
    route::{Occupancy, route},
    track::Track,
};
use crate::{
    Error,
    chance::InflatedObstacle,
    nested,
    planner::{FallbackReason, Plan, Planner, PlannerError, ScpStatus},
    predictor::{Prediction, Predictor, PredictorError},
    robot::{RobotInput, RobotState},
};

/// Largest coordinate magnitude of an observed position \[m\]: positions are metres in the
/// robot's frame, and beyond this no predictor's arithmetic (squared distances, velocities)
/// stays meaningful in f64.
pub const MAX_COORDINATE: f64 = 1e9;

/// Builds the predictor of a new track, given the track's id.
pub type PredictorFactory<P> = Box<dyn FnMut(u64) -> Result<Box<P>, PredictorError> + Send>;

/// LEAP-O for a robot: call [`step`](Self::step) once per control period.
///
/// It keeps one predictor per object id, the planner (its warm start and solver instances)
/// and the recovery mode's state. A new id starts a track; a track not observed for
/// [`forget_after`](NavigatorSettings::forget_after) seconds is dropped, and its id, seen
/// again, starts afresh. Any call that returns an error changes nothing.
///
/// `P` is the type of the tracks' predictors: `dyn Predictor` (LEAP-O's, from
/// [`Navigator::new`]) unless [`Navigator::with_predictors`] is given a factory of another type.
///
/// ```
/// use leapo_core::robot::RobotState;
/// use leapo_core::runtime::{InputSource, Navigator, NavigatorSettings, TrackedObject};
/// use nalgebra::Vector2;
///
/// let mut nav = Navigator::new(NavigatorSettings::default())?;
/// let (h, dt) = (nav.horizon(), nav.dt());
/// let mut state = RobotState::new(0.0, 2.0, 0.0, 6.0);
/// for k in 0..3 {
///     let now = k as f64 * dt;
///     // The reference r_1..r_H: 6 m/s along y = 2.
///     let reference: Vec<Vector2<f64>> = (1..=h)
///         .map(|i| Vector2::new(6.0 * (now + i as f64 * dt), 2.0))
///         .collect();
///     // One pedestrian walking towards the robot, seen 30 ms ago.
///     let seen = now - 0.03;
///     let objects = [TrackedObject {
///         id: 42,
///         time: seen,
///         position: Vector2::new(15.0 - 1.5 * seen, 2.5),
///         radius: 0.5,
///     }];
///     let decision = nav.step(now, &state, &reference, &objects)?;
///     assert_eq!(decision.obstacles[0].0, 42);
///     assert_ne!(decision.source, InputSource::Fallback);
///     // Apply decision.input for one period (here: the planner's own prediction of it).
///     state = decision.plan.states[0];
/// }
/// assert_eq!(nav.tracked_ids(), vec![42]);
/// # Ok::<(), leapo_core::Error>(())
/// ```
pub struct Navigator<P: ?Sized + Predictor = dyn Predictor> {
    settings: NavigatorSettings,
    planner: Planner,
    recovery: Recovery,
    make_predictor: PredictorFactory<P>,
    /// By id: the planner sees the obstacles in id order.
    tracks: BTreeMap<u64, Track<P>>,
    /// The previous call's `now`.
    last_now: Option<f64>,
    /// The boxes of this period at every period up to p_N, reused between periods.
    period_boxes: Vec<InflatedObstacle>,
    /// The same at the plan's steps.
    boxes: Vec<InflatedObstacle>,
    /// Whether the reference to the goal follows the coarse route: from a period whose plan
    /// stopped short of the goal, until the route is the straight way again.
    routing: bool,
}

impl<P: ?Sized + Predictor> fmt::Debug for Navigator<P> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Navigator")
            .field("settings", &self.settings)
            .field("planner", &self.planner)
            .field("recovery", &self.recovery)
            .field("tracked_ids", &self.tracked_ids())
            .field("last_now", &self.last_now)
            .finish_non_exhaustive()
    }
}

impl Navigator {
    /// A navigator whose tracks use the predictor `settings.predictor`, at the planner's H and
    /// τ ([`NavigatorSettings::track_predictor`]).
    ///
    /// # Errors
    /// [`Error`] naming the first invalid setting (runtime, predictor or planner); an invalid
    /// setting is a [`RuntimeError::InvalidSetting`] with its full path (`predictor.gp.max_iterations`).
    pub fn new(settings: NavigatorSettings) -> Result<Self, Error> {
        let choice = settings.track_predictor();
        choice.validate().map_err(nested("predictor", |s| {
            Error::from(RuntimeError::InvalidSetting(s))
        }))?;
        Self::with_predictors(settings, Box::new(move |_| choice.build()))
    }
}

impl<P: ?Sized + Predictor> Navigator<P> {
    /// A navigator whose tracks' predictors come from `make_predictor` (called with the id of
    /// each new track; each predictor must hold no data and have the planner's horizon), for
    /// predictors outside the catalogue: `settings.predictor` is not used then.
    ///
    /// # Errors
    /// [`Error`] naming the first invalid setting (runtime or planner), as
    /// [`RuntimeError::InvalidSetting`] with its full path (`planner.scp.trust_min`).
    pub fn with_predictors(
        settings: NavigatorSettings,
        make_predictor: PredictorFactory<P>,
    ) -> Result<Self, Error> {
        settings.validate()?;
        settings.planner.validate().map_err(nested("planner", |s| {
            Error::from(RuntimeError::InvalidSetting(s))
        }))?;
        let planner = Planner::new(settings.planner)?;
        Ok(Self {
            recovery: Recovery::new(settings.recovery_settings),
            planner,
            make_predictor,
            tracks: BTreeMap::new(),
            last_now: None,
            period_boxes: Vec::new(),
            boxes: Vec::new(),
            routing: false,
            settings,
        })
    }

    /// The horizon H: the plan's fine steps.
    pub fn horizon(&self) -> usize {
        self.settings.planner.horizon
    }

    /// N: the plan's steps, and the points a reference has
    /// ([`PlannerConfig::steps`](crate::planner::PlannerConfig::steps)).
    pub fn steps(&self) -> usize {
        self.settings.planner.steps()
    }

    /// The times from now \[s\] of the plan's states and of a reference's points r_1..r_N
    /// ([`PlannerConfig::step_times`](crate::planner::PlannerConfig::step_times): i τ for a
    /// plan with no coarse step).
    pub fn step_times(&self) -> Vec<f64> {
        self.settings.planner.step_times().collect()
    }

    /// The control period τ, and the plan's fine step, in seconds.
    pub fn dt(&self) -> f64 {
        self.settings.planner.dt
    }

    /// The settings.
    pub fn settings(&self) -> &NavigatorSettings {
        &self.settings
    }

    /// The planner.
    pub fn planner(&self) -> &Planner {
        &self.planner
    }

    /// The ids of the current tracks, ascending.
    pub fn tracked_ids(&self) -> Vec<u64> {
        self.tracks.keys().copied().collect()
    }

    /// The predictor of track `id`.
    pub fn predictor(&self, id: u64) -> Option<&P> {
        self.tracks.get(&id).map(Track::predictor)
    }

    /// Track `id`'s prediction after its latest observation (steps 1..H after that
    /// observation's time, before re-timing), or the error its model failed with.
    pub fn prediction(&self, id: u64) -> Option<Result<&Prediction, &PredictorError>> {
        self.tracks.get(&id).map(|t| t.model().as_ref())
    }

    /// Drops track `id` now (for a perception that reports a lost object, or a world that
    /// deletes an object's data when it leaves the detection range, as the paper does); the id,
    /// seen again, starts afresh. Returns whether there was such a track.
    pub fn forget(&mut self, id: u64) -> bool {
        self.tracks.remove(&id).is_some()
    }

    /// Forgets every track, the warm start, the recovery manoeuvre, the route and the time.
    pub fn reset(&mut self) {
        self.tracks.clear();
        self.planner.reset();
        self.recovery.reset();
        self.last_now = None;
        self.routing = false;
    }

    /// One control period at time `now` \[s\]: takes the objects observed since the last call
    /// (each stamped at or before `now`), plans from `state` along `reference` (r_1..r_N at
    /// now plus [`Self::step_times`]: now + iτ without coarse steps) and decides the input to
    /// apply now.
    ///
    /// Objects may be stamped off the τ grid and late: every track's prediction is re-timed
    /// to now + iτ. A track missing from `objects` keeps its last prediction (re-timed) until
    /// it is forgotten. A track whose model fails (its refit errs, or it predicts a non-finite
    /// number) is avoided as a constant-velocity box instead, and
    /// [`Decision::predictor_failures`] lists it: that is not an error of the step. The
    /// planner's warm start is shifted by the periods elapsed since the last call (rounded);
    /// after a recovery input the planner is reset.
    ///
    /// # Errors
    /// For bad input, and then nothing changes: [`RuntimeError`] for a non-finite `now` or one
    /// before the last call's, a duplicate id, an object with a non-finite (or beyond
    /// [`MAX_COORDINATE`]) position, a non-finite time or a bad radius, stamped after `now` or
    /// before its track's last observation, or a new track's predictor that cannot be built;
    /// [`PlannerError`] for a non-finite state or a reference that is not N finite points.
    pub fn step(
        &mut self,
        now: f64,
        state: &RobotState,
        reference: &[Vector2<f64>],
        objects: &[TrackedObject],
    ) -> Result<Decision, Error> {
        self.step_with(now, state, Target::Reference(reference), objects)
    }

    /// As [`Self::step`], towards `goal`: the reference r_1..r_N is the way to the goal
    /// from its point nearest the robot, at the goal's speed and capped at the goal, and the
    /// plan's end is valued by its cost-to-go towards the point
    /// [`extension`](crate::planner::LookAheadSettings::extension) periods past the plan's end.
    /// With [`route`](NavigatorSettings::route) on and a goal without a path, the way is the
    /// coarse route around this period's boxes from a period whose plan stopped short of the
    /// goal (at rest more than two route cells from it) until the route is straight again;
    /// [`Decision::reference`] is the reference it planned along.
    ///
    /// # Errors
    /// As [`Self::step`], and [`RuntimeError::InvalidGoal`] for a bad goal.
    pub fn step_to_goal(
        &mut self,
        now: f64,
        state: &RobotState,
        goal: &Goal,
        objects: &[TrackedObject],
    ) -> Result<Decision, Error> {
        goal.validate()?;
        self.step_with(now, state, Target::Goal(goal), objects)
    }

    /// The reference r_1..r_N and the look-ahead point towards `goal` from `state`, and
    /// whether the way is routed around this period's boxes (when the navigator is routing and
    /// the goal has no path of its own) and not straight.
    fn reference_to(
        &self,
        state: &RobotState,
        goal: &Goal,
    ) -> (Vec<Vector2<f64>>, Vector2<f64>, bool) {
        let cfg = &self.settings.planner;
        let routed;
        let way = match &self.settings.route {
            Some(settings) if self.routing && goal.path.is_empty() => {
                let step_times: Vec<f64> = cfg.step_times().collect();
                let occupancy = Occupancy {
                    obstacles: &self.boxes,
                    step_times: &step_times,
                    robot_radius: cfg.shape.half_length.min(cfg.shape.half_width),
                };
                routed = Goal {
                    path: route(
                        settings,
                        state.position(),
                        goal.position,
                        goal.speed,
                        &occupancy,
                    ),
                    ..goal.clone()
                };
                &routed
            }
            _ => goal,
        };
        let beyond = cfg.look_ahead_periods() + cfg.look_ahead.extension;
        let periods = (1..=cfg.steps()).map(|i| cfg.period_of(i)).chain([beyond]);
        let distances = periods.map(|p| goal.speed * p as f64 * cfg.dt);
        let mut reference = way.points_along(state.position(), distances);
        let look_ahead = reference.pop().unwrap_or(goal.position);
        (
            reference,
            look_ahead,
            !way.path.is_empty() && goal.path.is_empty(),
        )
    }

    /// Whether `plan` stops short of `goal`: it ends at rest (within one step's largest
    /// acceleration or braking of standing still) more than two route cells from the goal.
    fn stops_short(&self, goal: &Goal, plan: &Plan) -> bool {
        let cfg = &self.settings.planner;
        let m = &cfg.model;
        let cell = self.settings.route.map_or(0.0, |r| r.cell);
        plan.states.last().is_some_and(|end| {
            end.v.abs() <= m.accel_max.max(-m.accel_min) * cfg.dt
                && (end.position() - goal.position).norm() > 2.0 * cell
        })
    }

    fn step_with(
        &mut self,
        now: f64,
        state: &RobotState,
        target: Target<'_>,
        objects: &[TrackedObject],
    ) -> Result<Decision, Error> {
        // The clock is read only behind a budget: without one the decision does not depend on it.
        let deadline = self
            .settings
            .step_budget
            .and_then(|share| Duration::try_from_secs_f64(share * self.dt()).ok())
            .and_then(|budget| Instant::now().checked_add(budget));
        self.check(now, state, target, objects)?;
        let cfg = self.settings.planner;
        let (h, dt) = (cfg.look_ahead_periods(), self.dt());
        let forget = self.settings.forget_after;
        // New tracks' predictors are built before anything changes, so that a failing factory
        // leaves the navigator as it was.
        let mut fresh = Vec::new();
        for o in objects {
            if !self.starts_track(o) {
                continue;
            }
            let predictor = (self.make_predictor)(o.id)?;
            if predictor.horizon() != h {
                return Err(RuntimeError::PredictorHorizon {
                    id: o.id,
                    expected: h,
                    got: predictor.horizon(),
                }
                .into());
            }
            fresh.push((o.id, predictor));
        }
        self.tracks
            .retain(|id, t| objects.iter().any(|o| o.id == *id) || now - t.last().time <= forget);
        for (id, predictor) in fresh {
            if let Some(o) = objects.iter().find(|o| o.id == id) {
                self.tracks.insert(id, Track::start(predictor, o));
            }
        }
        for o in objects {
            if let Some(t) = self.tracks.get_mut(&o.id)
                && t.last().time < o.time
            {
                t.observe(o);
            }
        }
        let mut predictor_failures = Vec::new();
        let n = self.tracks.len();
        for (boxes, len) in [(&mut self.period_boxes, h), (&mut self.boxes, cfg.steps())] {
            boxes.resize_with(n, || InflatedObstacle {
                centers: Vec::with_capacity(len),
                half_widths: Vec::with_capacity(len),
                radius: 0.0,
            });
            boxes.truncate(n);
        }
        let outs = self.period_boxes.iter_mut().zip(&mut self.boxes);
        for ((id, track), (per_period, out)) in self.tracks.iter().zip(outs) {
            track.obstacle_into(now, dt, h, self.settings.fallback_spread, per_period);
            hold_beyond_horizon(&cfg, self.settings.coarse_boxes, per_period);
            boxes_at_steps(&cfg, per_period, out);
            if let Err(e) = track.model() {
                predictor_failures.push((*id, e.clone()));
            }
        }
        // A goal's reference is built from the boxes: its route goes around them.
        let (reference, look_ahead, routed) = match target {
            Target::Reference(reference) => (reference.to_vec(), None, false),
            Target::Goal(goal) => {
                let (reference, point, routed) = self.reference_to(state, goal);
                (reference, Some(point), routed)
            }
        };
        let periods = match self.last_now {
            // Saturates for a gap of ages: the warm start is then wholly the last input.
            Some(previous) => ((now - previous) / dt).round() as usize,
            None => 1,
        };
        let plan = self.planner.plan_towards(
            periods,
            state,
            &reference,
            look_ahead,
            &self.boxes,
            deadline,
        )?;
        self.last_now = Some(now);
        self.routing = match target {
            Target::Goal(goal) if self.settings.route.is_some() && goal.path.is_empty() => {
                routed || self.stops_short(goal, &plan)
            }
            _ => false,
        };
        // Past the deadline the recovery search is skipped: the plan so far (or the planner's
        // fallback) is the decision.
        let spent = deadline.is_some_and(|d| Instant::now() >= d);
        let deadline_hit = spent
            || matches!(
                plan.status,
                ScpStatus::TimeBudget
                    | ScpStatus::Fallback {
                        reason: FallbackReason::TimeBudget,
                        ..
                    }
            );
        self.recovery.reset_contact();
        let recovered = if self.settings.recovery && !spent {
            let start = state.position();
            self.recovery
                .choose(&cfg, state, &plan, &self.period_boxes, |j| {
                    reference_at_period(&cfg, start, &reference, j)
                })
        } else {
            None
        };
        let (mut input, source) = match recovered {
            Some(input) => {
                // The planner's warm start is its own last plan, which no longer matches the
                // trajectory after another input.
                self.planner.reset();
                (input, InputSource::Recovery)
            }
            None if plan.is_fallback() => (plan.inputs[0], InputSource::Fallback),
            None => (plan.inputs[0], InputSource::Plan),
        };
        // Recovery searches for the most clearance first: when what it settled on overlaps a
        // box at the next step, so does every manoeuvre it tried, and braking changes only how
        // fast the robot meets it. (Contact later within H is not certain: the boxes are
        // conservative and people move; measured on 7 scenarios x 100 seeds, braking for any
        // contact within H stopped the car in the way of moving obstacles, 5 collision runs.)
        let contact = match source {
            InputSource::Recovery => self.recovery.first_contact() == Some(1),
            _ => plan
                .clearance
                .iter()
                .any(|c| c.first().is_some_and(|&d| d < 0.0)),
        };
        let passive_safety = self.settings.passive_safety && contact;
        if passive_safety {
            input = braking(&self.settings.planner, state, input);
            self.planner.reset();
        }
        let obstacles = self
            .tracks
            .keys()
            .copied()
            .zip(self.boxes.iter().cloned())
            .collect();
        Ok(Decision {
            input,
            source,
            passive_safety,
            deadline_hit,
            plan,
            reference,
            obstacles,
            predictor_failures,
        })
    }

    /// As [`Self::step`], then hands the period's messages (what it was given, the decision
    /// and every track) to `sink`, which publishes or logs them; a rejected step publishes
    /// nothing.
    ///
    /// # Errors
    /// As [`Self::step`].
    pub fn step_published(
        &mut self,
        now: f64,
        state: &RobotState,
        reference: &[Vector2<f64>],
        objects: &[TrackedObject],
        sink: &mut impl NavigatorSink<P>,
    ) -> Result<Decision, Error> {
        let decision = self.step(now, state, reference, objects)?;
        sink.publish(&self.messages(now, state, reference, &decision));
        Ok(decision)
    }

    /// The messages of the period that ended in `decision`.
    fn messages<'a>(
        &'a self,
        now: f64,
        state: &'a RobotState,
        reference: &'a [Vector2<f64>],
        decision: &'a Decision,
    ) -> NavigatorMessages<'a, P> {
        NavigatorMessages {
            now,
            state,
            reference,
            decision,
            tracks: self
                .tracks
                .iter()
                .map(|(id, t)| TrackMessage {
                    object: t.object(*id),
                    prediction: t.model().as_ref(),
                    predictor: t.predictor(),
                })
                .collect(),
        }
    }

    /// Whether `object` starts a track: a new id, or one whose track lapsed before `object`
    /// was seen.
    fn starts_track(&self, object: &TrackedObject) -> bool {
        self.tracks
            .get(&object.id)
            .is_none_or(|t| object.time - t.last().time > self.settings.forget_after)
    }

    fn check(
        &self,
        now: f64,
        state: &RobotState,
        target: Target<'_>,
        objects: &[TrackedObject],
    ) -> Result<(), Error> {
        if !now.is_finite() {
            return Err(RuntimeError::NonFiniteTime { now }.into());
        }
        if let Some(previous) = self.last_now
            && now < previous
        {
            return Err(RuntimeError::TimeWentBackwards { previous, now }.into());
        }
        if !state.is_finite() {
            return Err(PlannerError::NonFiniteState { state: *state }.into());
        }
        if let Target::Reference(reference) = target {
            let h = self.steps();
            if reference.len() != h {
                return Err(PlannerError::ReferenceLength {
                    expected: h,
                    got: reference.len(),
                }
                .into());
            }
            if let Some(k) = reference
                .iter()
                .position(|r| !r.iter().all(|v| v.is_finite()))
            {
                return Err(PlannerError::NonFiniteReference { step: k + 1 }.into());
            }
        }
        for (k, o) in objects.iter().enumerate() {
            let id = o.id;
            if objects[..k].iter().any(|p| p.id == id) {
                return Err(RuntimeError::DuplicateId { id }.into());
            }
            let invalid = |what, value| RuntimeError::InvalidObject { id, what, value };
            if !o.time.is_finite() {
                return Err(invalid("time", o.time).into());
            }
            for (what, value) in [("position.x", o.position.x), ("position.y", o.position.y)] {
                if !value.is_finite() || value.abs() > MAX_COORDINATE {
                    return Err(invalid(what, value).into());
                }
            }
            if !(o.radius.is_finite() && o.radius >= 0.0) {
                return Err(invalid("radius", o.radius).into());
            }
            if o.time > now {
                return Err(RuntimeError::ObservationInFuture {
                    id,
                    time: o.time,
                    now,
                }
                .into());
            }
            if let Some(t) = self.tracks.get(&id)
                && !self.starts_track(o)
            {
                let last = t.last();
                if o.time < last.time || (o.time == last.time && o.position != last.position) {
                    return Err(RuntimeError::ObservationOutOfOrder {
                        id,
                        time: o.time,
                        last: last.time,
                    }
                    .into());
                }
            }
        }
        Ok(())
    }
}

/// Where a step goes: along the caller's reference, or to a goal.
#[derive(Clone, Copy)]
enum Target<'a> {
    Reference(&'a [Vector2<f64>]),
    Goal(&'a Goal),
}

/// `input` with the largest deceleration towards standstill from `state` (never reversing).
fn braking(
    cfg: &crate::planner::PlannerConfig,
    state: &RobotState,
    input: RobotInput,
) -> RobotInput {
    let m = &cfg.model;
    RobotInput::new(
        input.steer,
        (-state.v / cfg.dt).clamp(m.accel_min, m.accel_max),
    )
}
