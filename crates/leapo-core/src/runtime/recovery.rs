//! The recovery mode: what to apply when the plan is not safe by the method's guarantee, or
//! safe only within its horizon.
//!
//! The planner looks H steps (0.8 s at the defaults) ahead. When it cannot keep the margin
//! within that horizon (status `Infeasible`, or a fallback), it returns the least violating plan
//! it found, which is local: it may brake while turning into the side an obstacle is drifting
//! to, and stay infeasible for many periods (two obstacles converging, or the sine obstacle's
//! upward drift). The evasive recovery then searches a small set of manoeuvres over a longer
//! look-ahead (the predictions extrapolated beyond H at their last velocity, their boxes held at
//! their size at H) and applies the first input of the one that keeps the most clearance, when
//! it keeps more than the plan itself continued over the same look-ahead.
//!
//! A plan that keeps the margin is safe only for its H steps: an obstacle closing faster than
//! that shows (crossing or chasing at speed) can let the planner brake or swerve into a trap
//! that becomes infeasible only once no escape is left. So a plan that is [`Plan::ok`] is
//! scored over the look-ahead too, with its best continuation (its last input held, or any
//! manoeuvre after H), and a manoeuvre that beats that is applied instead
//! ([`RecoverySettings::check_ok_plans`]).
//!
//! [`Navigator`](super::Navigator) runs it every period (unless
//! [`NavigatorSettings::recovery`](super::NavigatorSettings::recovery) is off) and resets the
//! planner's warm start after a recovery input; a stack with its own loop can use [`Recovery`]
//! directly, and must then do that reset itself.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::RuntimeError;
use crate::{
    InvalidSetting,
    chance::InflatedObstacle,
    planner::{Plan, PlannerConfig, box_clearance, manoeuvres},
    robot::{RobotInput, RobotState},
    runtime::period_grid::inputs_per_period,
};

/// Settings of the evasive search, with the defaults the closed-loop batch was measured with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RecoverySettings {
    /// Look-ahead of the search, steps (default 20, 2 s at τ = 0.1 s); 0 turns the search off.
    pub lookahead: usize,
    /// Clearance beyond which a manoeuvre counts as safe and is judged on tracking only \[m\]
    /// (default 1: above the default planner's required margin of 0.5 m).
    pub clearance_cap: f64,
    /// Whether a plan that keeps the margin is also scored over the look-ahead, with its best
    /// continuation after H, and replaced by a manoeuvre that beats it (default true): a plan
    /// safe for its H steps can still lead into a trap just past them; without the check the
    /// default boxes collide in the built-in scenarios (figures in `docs/results/closed-loop.md`).
    pub check_ok_plans: bool,
}

impl Default for RecoverySettings {
    fn default() -> Self {
        Self {
            lookahead: 20,
            clearance_cap: 1.0,
            check_ok_plans: true,
        }
    }
}

impl RecoverySettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`RuntimeError::InvalidSetting`] for a clearance cap that is not finite.
    ///
    /// ```
    /// use leapo_core::runtime::{RecoverySettings, RuntimeError};
    ///
    /// assert!(RecoverySettings::default().validate().is_ok());
    /// let bad = RecoverySettings { clearance_cap: f64::NAN, ..RecoverySettings::default() };
    /// let Err(RuntimeError::InvalidSetting(e)) = bad.validate() else { panic!() };
    /// assert_eq!(e.field, "clearance_cap");
    /// ```
    pub fn validate(&self) -> Result<(), RuntimeError> {
        if !self.clearance_cap.is_finite() {
            return Err(
                InvalidSetting::new("clearance_cap", self.clearance_cap, "must be finite").into(),
            );
        }
        Ok(())
    }
}

/// The recovery mode's state: its settings and the manoeuvre it is carrying out, if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Recovery {
    settings: RecoverySettings,
    /// The rest of the manoeuvre recovery applied last period, while it is in charge.
    committed: Option<Vec<RobotInput>>,
    /// The look-ahead step (1-based) of the first overlap of what the last call chose (the
    /// plan continued, or its manoeuvre), if any and if it scored one.
    first_contact: Option<usize>,
}

impl Recovery {
    /// A recovery mode with no manoeuvre under way.
    pub fn new(settings: RecoverySettings) -> Self {
        Self {
            settings,
            committed: None,
            first_contact: None,
        }
    }

    /// Its settings.
    pub fn settings(&self) -> &RecoverySettings {
        &self.settings
    }

    /// Forgets the manoeuvre under way.
    pub fn reset(&mut self) {
        self.committed = None;
        self.first_contact = None;
    }

    /// The look-ahead step (1-based, τ apart from now) at which what the last
    /// [`choose`](Self::choose) settled on (the plan with its best continuation, or the
    /// manoeuvre it returned) first overlaps an obstacle's inflated box, or `None` when it
    /// overlaps none within the look-ahead or the last call scored nothing. The manoeuvres are
    /// searched for the most clearance first, so an overlap here means none of them avoids it.
    pub fn first_contact(&self) -> Option<usize> {
        self.first_contact
    }

    /// Forgets the last call's [`first_contact`](Self::first_contact), for a period in which
    /// [`choose`](Self::choose) is not called.
    pub fn reset_contact(&mut self) {
        self.first_contact = None;
    }
}

/// The obstacle's box centre and half widths at look-ahead step `i` (1-based): the prediction
/// up to H, then the centre extrapolated at the last predicted velocity and the box held at
/// its size at H (growing it further makes every manoeuvre look hopeless).
fn extrapolate(o: &InflatedObstacle, i: usize) -> (Vector2<f64>, Vector2<f64>) {
    let h = o.centers.len();
    if i <= h {
        return (o.centers[i - 1], o.half_widths[i - 1]);
    }
    let (c, d) = (o.centers[h - 1], o.half_widths[h - 1]);
    let dc = if h >= 2 {
        c - o.centers[h - 2]
    } else {
        Vector2::zeros()
    };
    (c + dc * (i - h) as f64, d)
}

/// How good a manoeuvre is; compared clearance first, then safe time, then tracking.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Score {
    /// Worst clearance over the look-ahead, capped \[m\].
    clearance: f64,
    /// Look-ahead steps before the first overlap with an inflated box (the look-ahead + 1 when
    /// none): time left to replan.
    safe_steps: usize,
    /// Σ ||p_i − r_i||², to be small.
    tracking: f64,
}

impl Score {
    /// Whether `self` is better than `other` by more than the hysteresis: 5 cm more (capped)
    /// clearance, else a step more of safe time, else 1% less tracking cost.
    fn beats(&self, other: &Self) -> bool {
        if (self.clearance - other.clearance).abs() > 0.05 {
            return self.clearance > other.clearance;
        }
        if self.safe_steps != other.safe_steps {
            return self.safe_steps > other.safe_steps;
        }
        self.tracking < 0.99 * other.tracking
    }
}

/// The score of `inputs` rolled out from `state` (Euler, as the planner predicts).
fn score(
    cfg: &PlannerConfig,
    state: &RobotState,
    inputs: &[RobotInput],
    reference: &[Vector2<f64>],
    obstacles: &[InflatedObstacle],
    cap: f64,
) -> Score {
    let mut s = *state;
    let mut worst = f64::INFINITY;
    let mut tracking = 0.0;
    let mut safe_steps = inputs.len() + 1;
    let extent = cfg.shape.bounding_radius();
    // A clearance known to be at least this counts as it: capped, and not an overlap.
    let enough = cap.max(0.0);
    for (i, (u, r)) in inputs.iter().zip(reference).enumerate() {
        s = cfg.model.step_euler(&s, u, cfg.dt);
        s.v = s.v.clamp(cfg.model.v_min, cfg.model.v_max);
        for o in obstacles.iter().filter(|o| !o.centers.is_empty()) {
            let (c, d) = extrapolate(o, i + 1);
            // The centres' distance less both shapes' circumradii bounds the clearance from
            // below; where that is enough the exact separation changes nothing, and it is most
            // of the cost (most pairs are far apart).
            let bound = (s.position() - c).norm() - extent - d.norm() - o.radius;
            let clearance = if bound >= enough {
                enough
            } else {
                box_clearance(&cfg.shape, &s, &c, &d, o.radius)
            };
            if clearance < 0.0 && safe_steps > inputs.len() {
                safe_steps = i;
            }
            worst = worst.min(clearance);
        }
        tracking += (s.position() - r).norm_squared();
    }
    Score {
        safe_steps,
        clearance: worst.min(cap),
        tracking,
    }
}

impl Recovery {
    /// The input recovery applies instead of the plan's first one, or `None` to keep the plan's.
    ///
    /// `plan` is this period's plan from `state` with planner settings `cfg`; `obstacles` are
    /// its obstacles' boxes at every period τ (not at the plan's coarse steps), and
    /// `reference(j)` is the reference j periods ahead, j = 1..max(lookahead, p_N). Recovery acts only when there is an
    /// obstacle and the plan is not [`Plan::ok`], or (with
    /// [`check_ok_plans`](RecoverySettings::check_ok_plans)) it is but a manoeuvre beats its
    /// best continuation over the look-ahead. After it returns an input, the planner's warm
    /// start no longer matches the trajectory: call
    /// [`Planner::reset`](crate::planner::Planner::reset).
    pub fn choose(
        &mut self,
        cfg: &PlannerConfig,
        state: &RobotState,
        plan: &Plan,
        obstacles: &[InflatedObstacle],
        reference: impl Fn(usize) -> Vector2<f64>,
    ) -> Option<RobotInput> {
        let RecoverySettings {
            lookahead,
            clearance_cap,
            check_ok_plans,
        } = self.settings;
        self.first_contact = None;
        if (plan.ok() && !check_ok_plans)
            || obstacles.is_empty()
            || lookahead == 0
            || plan.inputs.is_empty()
        {
            self.committed = None;
            return None;
        }
        let planned = inputs_per_period(cfg, &plan.inputs);
        let n = lookahead.max(planned.len());
        let reference: Vec<Vector2<f64>> = (1..=n).map(reference).collect();
        let score_of =
            |inputs: &[RobotInput]| score(cfg, state, inputs, &reference, obstacles, clearance_cap);
        let last = |v: &[RobotInput]| v.last().copied().unwrap_or_default();
        // The plan continued with its last input is what recovery has to beat.
        let mut own = planned.clone();
        own.resize(n, last(&planned));
        let mut best = score_of(&own);
        let mut choice: Option<Vec<RobotInput>> = None;
        if plan.ok() {
            // The plan keeps the margin within H, and the planner would find the same
            // manoeuvres after H: it is judged by its best continuation.
            let mut continued = planned.clone();
            for tail in manoeuvres(cfg, n - planned.len()) {
                continued.truncate(planned.len());
                continued.extend(tail);
                let s = score_of(&continued);
                if s.beats(&best) {
                    best = s;
                }
            }
        } else if let Some(mut previous) = self.committed.take() {
            // The manoeuvre under way, shifted one step, is kept unless another one beats it.
            let tail = last(&previous);
            previous.remove(0);
            previous.resize(n, tail);
            let s = score_of(&previous);
            if !best.beats(&s) {
                best = s;
                choice = Some(previous);
            }
        }
        for inputs in manoeuvres(cfg, n) {
            let s = score_of(&inputs);
            if s.beats(&best) {
                best = s;
                choice = Some(inputs);
            }
        }
        // The manoeuvres brake or accelerate fully; the roll-out above keeps the speed within
        // its bounds, and so must the input applied (braking at v_min must not reverse faster).
        let m = &cfg.model;
        let input = choice.as_ref().map(|inputs| {
            let mut u = inputs[0];
            let lo = ((m.v_min - state.v) / cfg.dt).min(0.0);
            let hi = ((m.v_max - state.v) / cfg.dt).max(0.0);
            u.accel = u.accel.max(lo).min(hi);
            u
        });
        self.committed = choice;
        self.first_contact = (best.safe_steps < n).then_some(best.safe_steps + 1);
        input
    }
}
