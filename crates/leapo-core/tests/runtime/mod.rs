//! Navigator behaviour tests and the helpers they share.

mod bad_input;
mod coarse_steps;
mod deadline;
mod goal;
mod messages;
mod navigator;
mod passive_safety;
mod person_on_path;
mod recovery;
mod route;
mod settings;
mod start_from_rest;

use leapo_core::{
    chance::ConfidenceSchedule,
    gp::GpError,
    predictor::{Prediction, Predictor, PredictorError},
    runtime::{Decision, Navigator, NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;

/// The reference r_i = position + min(t_i v, d) towards `goal` at `speed` (d the distance to
/// it), at the plan's step times `times`: a goal given as a reference re-anchored every period.
pub fn reanchored(
    position: Vector2<f64>,
    goal: Vector2<f64>,
    speed: f64,
    times: &[f64],
) -> Vec<Vector2<f64>> {
    let to_goal = goal - position;
    let (length, dir) = (to_goal.norm(), to_goal.normalize());
    times
        .iter()
        .map(|t| position + dir * (speed * t).min(length))
        .collect()
}

/// A navigator whose every track is predicted by a [`Line`] at `velocity`, with `variance` per
/// step, over the plan's look-ahead.
pub fn known_motion_navigator(
    settings: NavigatorSettings,
    velocity: Vector2<f64>,
    variance: f64,
) -> Navigator<Line> {
    let horizon = settings.planner.look_ahead_periods();
    Navigator::with_predictors(
        settings,
        Box::new(move |_| {
            Ok(Box::new(Line {
                variance,
                horizon,
                ..Line::new(velocity, false)
            }))
        }),
    )
    .unwrap()
}

/// A predictor that knows its object moves at `velocity`: it predicts the line through the last
/// observation exactly, with `variance` per step (1 from [`Line::new`]); with `fail` every
/// refit fails.
pub struct Line {
    pub horizon: usize,
    pub dt: f64,
    pub velocity: Vector2<f64>,
    pub variance: f64,
    pub fail: bool,
    pub last: Option<(f64, Vector2<f64>)>,
    pub observations: usize,
}

impl Line {
    pub fn new(velocity: Vector2<f64>, fail: bool) -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            velocity,
            variance: 1.0,
            fail,
            last: None,
            observations: 0,
        }
    }
}

impl Predictor for Line {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.last = Some((time, position));
        self.observations += 1;
        if self.fail {
            return Err(GpError::NotPositiveDefinite { n: 1, jitter: 1.0 }.into());
        }
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        if self.fail {
            return Err(PredictorError::ModelUnavailable);
        }
        let (t, p) = self.last.ok_or(PredictorError::NoObservations)?;
        let steps = 1..=self.horizon;
        Prediction::new(
            steps.clone().map(|i| t + i as f64 * self.dt).collect(),
            steps
                .clone()
                .map(|i| p + self.velocity * (i as f64 * self.dt))
                .collect(),
            steps.map(|_| Vector2::repeat(self.variance)).collect(),
            &ConfidenceSchedule::Constant(0.95),
        )
    }

    fn reset(&mut self) {
        self.last = None;
        self.observations = 0;
    }

    fn n_observations(&self) -> usize {
        self.observations
    }

    fn horizon(&self) -> usize {
        self.horizon
    }
}

/// Velocity of the [`Line`] objects: 1.5 m/s towards the robot, 0.5 m/s across.
pub const VELOCITY: Vector2<f64> = Vector2::new(-1.5, 0.5);

/// A navigator whose track `fail_id` (if any) fails and the others are [`Line`]s.
pub fn line_navigator(settings: NavigatorSettings, fail_id: Option<u64>) -> Navigator<Line> {
    Navigator::with_predictors(
        settings,
        Box::new(move |id| Ok(Box::new(Line::new(VELOCITY, Some(id) == fail_id)))),
    )
    .unwrap()
}

/// The object `id` moving along [`VELOCITY`] from (20, 2 + 3 id), seen at `time`.
pub fn object(id: u64, time: f64) -> TrackedObject {
    TrackedObject {
        id,
        time,
        position: Vector2::new(20.0, 2.0 + 3.0 * id as f64) + VELOCITY * time,
        radius: 1.0,
    }
}

/// r_1..r_H at `now`: 6 m/s along y = 2.
pub fn reference(now: f64, h: usize, dt: f64) -> Vec<Vector2<f64>> {
    (1..=h)
        .map(|i| Vector2::new(6.0 * (now + i as f64 * dt), 2.0))
        .collect()
}

/// A decision with its planner time zeroed, for comparing two runs.
pub fn timeless(mut d: Decision) -> Decision {
    d.plan.solve_time = Default::default();
    d
}
