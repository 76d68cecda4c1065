//! Settings of the navigator.

use serde::{Deserialize, Serialize};

use super::{CoarseBoxes, RecoverySettings, RouteSettings, RuntimeError};
use crate::{
    InvalidSetting,
    chance::ConfidenceSchedule,
    nested,
    planner::PlannerConfig,
    predictor::{PredictorChoice, PredictorKind, PredictorPreset},
};

/// Settings of [`Navigator`](super::Navigator), the one settings value of a robot's LEAP-O: the
/// predictor of every track, the planner, and the runtime's own policies. The defaults are the
/// car's ([`Self::car`]): H = 8, τ = 0.1 s, the `lds` predictor, the default planner, recovery
/// on.
///
/// ```
/// use leapo_core::{predictor::PredictorKind, runtime::NavigatorSettings};
/// let walker = NavigatorSettings::pedestrian(PredictorKind::Cv);
/// assert_eq!(walker.predictor.kind, PredictorKind::Cv);
/// assert!(walker.planner.model.v_max < NavigatorSettings::default().planner.model.v_max);
/// assert!(walker.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NavigatorSettings {
    /// The predictor of every track (a table with its `kind`). Its step is the planner's τ and
    /// its horizon the plan's look-ahead in periods, p_N.
    pub predictor: PredictorChoice,
    /// The planner. Its `dt` is the navigator's control period τ, for the predictors too.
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
    /// `None` (`step_budget = "none"` in a settings file) turns it off: a simulation that must
    /// not depend on the machine's load sets it off (and lifts
    /// [`time_budget_ms`](crate::planner::ScpSettings::time_budget_ms) too).
    #[serde(with = "crate::explicit_none")]
    pub step_budget: Option<f64>,
    /// For a track whose model failed: the speed \[m/s\] it may have beyond its constant-velocity
    /// estimate, so its box half width grows by this much per second ahead (default 3, three
    /// times the 1 m/s velocity noise of the built-in scenarios).
    pub fallback_spread: f64,
    /// The boxes at the plan's coarse steps, if it has any (default
    /// [`CoarseBoxes::Held`]).
    pub coarse_boxes: CoarseBoxes,
    /// The coarse route of [`step_to_goal`](super::Navigator::step_to_goal) around the
    /// predicted occupancy, taken when a plan stops short of a goal without a path of its own
    /// (the car's default: `None`, `route = "none"` in a settings file: straight to the goal;
    /// the pedestrian preset's: [`RouteSettings::default`], chosen on generated crowds,
    /// docs/results/route.md).
    #[serde(with = "crate::explicit_none")]
    pub route: Option<RouteSettings>,
}

impl Default for NavigatorSettings {
    fn default() -> Self {
        Self {
            predictor: PredictorChoice::default(),
            planner: PlannerConfig::default(),
            forget_after: 1.0,
            recovery: true,
            recovery_settings: RecoverySettings::default(),
            passive_safety: true,
            step_budget: Some(0.5),
            fallback_spread: 3.0,
            coarse_boxes: CoarseBoxes::default(),
            route: None,
        }
    }
}

/// A robot and the obstacles it meets, by name: where [`NavigatorSettings`] start from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NavigatorPreset {
    /// [`NavigatorSettings::car`].
    #[default]
    Car,
    /// [`NavigatorSettings::pedestrian`].
    Pedestrian,
}

impl NavigatorPreset {
    /// The preset's settings with predictor `kind`.
    pub fn settings(self, kind: PredictorKind) -> NavigatorSettings {
        match self {
            Self::Car => NavigatorSettings::car(kind),
            Self::Pedestrian => NavigatorSettings::pedestrian(kind),
        }
    }
}

impl NavigatorSettings {
    /// The paper's car among vehicles: [`PlannerConfig::default`] and predictor `kind` with
    /// the core settings ([`PredictorPreset::Core`]).
    pub fn car(kind: PredictorKind) -> Self {
        Self::with_robot(PlannerConfig::default(), kind, PredictorPreset::Core)
    }

    /// A pedestrian-sized robot among walkers: [`PlannerConfig::pedestrian`] and predictor
    /// `kind` with the walkers' settings ([`PredictorPreset::Pedestrian`]).
    pub fn pedestrian(kind: PredictorKind) -> Self {
        Self {
            route: Some(RouteSettings::default()),
            ..Self::with_robot(
                PlannerConfig::pedestrian(),
                kind,
                PredictorPreset::Pedestrian,
            )
        }
    }

    fn with_robot(planner: PlannerConfig, kind: PredictorKind, preset: PredictorPreset) -> Self {
        let confidence = ConfidenceSchedule::default();
        Self {
            predictor: PredictorChoice::preset(
                kind,
                preset,
                planner.look_ahead_periods(),
                planner.dt,
                confidence,
            ),
            planner,
            ..Self::default()
        }
    }

    /// The predictor of every track: [`Self::predictor`] at every period τ up to the plan's
    /// end, p_N ([`PlannerConfig::look_ahead_periods`](crate::planner::PlannerConfig::look_ahead_periods)).
    pub fn track_predictor(&self) -> PredictorChoice {
        self.predictor
            .clone()
            .with_timing(self.planner.look_ahead_periods(), self.planner.dt)
    }

    /// Checks the runtime's own fields (the predictor's and planner's own fields are checked
    /// when they are built).
    ///
    /// # Errors
    /// [`RuntimeError::InvalidSetting`] naming the first bad field.
    pub fn validate(&self) -> Result<(), RuntimeError> {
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
        if let Some(route) = &self.route {
            route
                .validate()
                .map_err(|e| RuntimeError::InvalidSetting(e.within("route")))?;
        }
        self.recovery_settings
            .validate()
            .map_err(nested("recovery_settings", RuntimeError::InvalidSetting))
    }

    /// The settings with horizon H = `horizon` and step τ = `dt`.
    pub fn with_timing(mut self, horizon: usize, dt: f64) -> Self {
        self.planner.horizon = horizon;
        self.planner.dt = dt;
        self
    }
}
