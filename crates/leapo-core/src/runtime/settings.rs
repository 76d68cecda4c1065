//! Settings of the navigator.

use serde::{Deserialize, Serialize};

use super::{RecoverySettings, RuntimeError};
use crate::{InvalidSetting, nested, planner::PlannerConfig, predictor::PredictorSettings};

/// Settings of [`Navigator`](super::Navigator): the predictor of every track, the planner, and
/// the runtime's own policies. The defaults are LEAP-O's (H = 8, τ = 0.1 s, GP with GRU mean),
/// the default planner and recovery on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NavigatorSettings {
    /// The predictor of every track. Its `horizon` and `dt` must equal the planner's.
    pub predictor: PredictorSettings,
    /// The planner. Its `horizon` and `dt` are the navigator's H and τ.
    pub planner: PlannerConfig,
    /// Seconds since a track's last observation after which it is dropped (default 1.0); an id
    /// seen again later starts a fresh track.
    pub forget_after: f64,
    /// Whether the recovery mode may replace the plan's input when the plan is not safe by the
    /// method's guarantee, or safe only within its horizon (default on).
    pub recovery: bool,
    /// The recovery mode's search.
    pub recovery_settings: RecoverySettings,
    /// Passive safety (default on): when neither the plan nor any recovery manoeuvre avoids
    /// contact with an inflated box at the next step, brake to rest as fast as the limits
    /// allow ([`Decision::passive_safety`](super::Decision::passive_safety)).
    pub passive_safety: bool,
    /// Wall-time budget of one [`step`](super::Navigator::step), as a share of the period τ
    /// (default 0.5: half the period). No planner subproblem begins after it, and the recovery
    /// search is skipped once it is spent ([`Decision::deadline_hit`](super::Decision::deadline_hit)).
    /// `None` turns it off: a simulation that must not depend on the machine's load sets it off
    /// (and lifts [`time_budget_ms`](crate::planner::ScpSettings::time_budget_ms) too).
    pub step_budget: Option<f64>,
    /// For a track whose model failed: the speed \[m/s\] it may have beyond its constant-velocity
    /// estimate, so its box half width grows by this much per second ahead (default 3, three
    /// times the 1 m/s velocity noise of the built-in scenarios).
    pub fallback_spread: f64,
}

impl Default for NavigatorSettings {
    fn default() -> Self {
        Self {
            predictor: PredictorSettings::default(),
            planner: PlannerConfig::default(),
            forget_after: 1.0,
            recovery: true,
            recovery_settings: RecoverySettings::default(),
            passive_safety: true,
            step_budget: Some(0.5),
            fallback_spread: 3.0,
        }
    }
}

impl NavigatorSettings {
    /// Checks the runtime's own fields and that predictor and planner agree on H and τ (the
    /// predictor's and planner's own fields are checked when they are built).
    ///
    /// # Errors
    /// [`RuntimeError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), RuntimeError> {
        if self.predictor.horizon != self.planner.horizon {
            return Err(InvalidSetting::new(
                "predictor.horizon",
                self.predictor.horizon,
                format!("differs from planner.horizon = {}", self.planner.horizon),
            )
            .into());
        }
        // τ must be the same number: predictions are made for the planner's step times.
        if self.predictor.dt != self.planner.dt {
            return Err(InvalidSetting::new(
                "predictor.dt",
                self.predictor.dt,
                format!("differs from planner.dt = {}", self.planner.dt),
            )
            .into());
        }
        if !(self.forget_after.is_finite() && self.forget_after > 0.0) {
            return Err(InvalidSetting::new(
                "forget_after",
                self.forget_after,
                "must be finite and > 0",
            )
            .into());
        }
        if !(self.fallback_spread.is_finite() && self.fallback_spread >= 0.0) {
            return Err(InvalidSetting::new(
                "fallback_spread",
                self.fallback_spread,
                "must be finite and >= 0",
            )
            .into());
        }
        if let Some(share) = self.step_budget
            && !(share.is_finite() && share > 0.0)
        {
            return Err(InvalidSetting::new("step_budget", share, "must be finite and > 0").into());
        }
        self.recovery_settings
            .validate()
            .map_err(nested("recovery_settings", RuntimeError::InvalidSetting))
    }

    /// The settings with horizon `horizon` and step `dt` for both predictor and planner.
    pub fn with_timing(mut self, horizon: usize, dt: f64) -> Self {
        self.predictor.horizon = horizon;
        self.predictor.dt = dt;
        self.planner.horizon = horizon;
        self.planner.dt = dt;
        self
    }
}
