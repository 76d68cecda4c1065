//! What the navigator decided in one period.

use nalgebra::Vector2;

use crate::{
    chance::InflatedObstacle, planner::Plan, predictor::PredictorError, robot::RobotInput,
};

/// Where a decision's input comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputSource {
    /// The planner's plan, first input: the optimiser's plan (see its status for whether it
    /// meets the margins).
    Plan,
    /// The recovery mode's manoeuvre: a manoeuvre over a longer look-ahead keeps more clearance
    /// than the plan (not safe by the method's guarantee, or safe only within its horizon). The
    /// planner's warm start has been reset.
    Recovery,
    /// The planner's fallback plan (the previous plan shifted, or braking): the optimiser
    /// produced nothing usable.
    Fallback,
}

/// One period's result of [`Navigator::step`](super::Navigator::step).
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// The input to apply now.
    pub input: RobotInput,
    /// Where `input` comes from (before passive safety's braking).
    pub source: InputSource,
    /// Passive safety acted: neither the plan nor any recovery manoeuvre avoids contact with an
    /// inflated box at the next step, so `input` brakes to rest as fast as the limits allow
    /// (the largest deceleration towards standstill, never reversing; the steering is
    /// `source`'s) and the planner's warm start has been reset. If contact comes, the robot is
    /// then as slow as it can be. See
    /// [`NavigatorSettings::passive_safety`](super::NavigatorSettings::passive_safety).
    pub passive_safety: bool,
    /// The step's time budget ([`NavigatorSettings::step_budget`](super::NavigatorSettings::step_budget))
    /// or the planner's own ran out: the plan is the best one so far (status `TimeBudget`), or
    /// the planner's fallback when no step was accepted (reason `TimeBudget`), and when the
    /// budget was spent before the recovery search, that search was skipped.
    pub deadline_hit: bool,
    /// This period's plan (its status says what kind of plan it is).
    pub plan: Plan,
    /// The reference r_1..r_N it planned along: the caller's, or the one built towards the
    /// goal by [`Navigator::step_to_goal`](super::Navigator::step_to_goal) (along its coarse
    /// route, when it has one).
    pub reference: Vec<Vector2<f64>>,
    /// What was avoided, per track id (ascending): each track's predicted boxes at now + iτ,
    /// i = 1..H, grown by its radius. The order of `plan.clearance`.
    pub obstacles: Vec<(u64, InflatedObstacle)>,
    /// The tracks whose model failed at their latest observation, and why: each is avoided as
    /// a conservative constant-velocity box instead (see
    /// [`NavigatorSettings::fallback_spread`](super::NavigatorSettings::fallback_spread)).
    pub predictor_failures: Vec<(u64, PredictorError)>,
}
