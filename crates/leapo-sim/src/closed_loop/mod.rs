//! The closed loop: the robot (continuous model, RK4), the obstacles (seeded truth), detection,
//! one predictor per obstacle, the planner every control period, and the measures of the run.
//!
//! Per period k (t_k = kτ): each obstacle within R_d of the robot is observed at its true
//! centre ([`detect`]); the robot's [`Navigator`] (one predictor per obstacle, forgotten as soon
//! as it leaves range as the paper does, the planner and the recovery mode) decides the input from the true state
//! s_k along r(t_k + iτ), i = 1..H; and the state is integrated over τ with RK4 sub-steps of
//! the continuous model (20). The exact clearance of the robot rectangle to every true disc is
//! measured at every step. This is the loop a robot runs: only the world around it is simulated.

mod loop_options;
mod metrics;
mod record;
mod run_error;

use leapo_core::{
    InvalidSetting,
    chance::ConfidenceSchedule,
    planner::PlannerConfig,
    predictor::{Calibration, Prediction, Predictor, PredictorError, PredictorStats},
    runtime::{InputSource, Navigator, NavigatorMessages, NavigatorSettings},
};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

pub use loop_options::{LoopOptions, PlannerSource, SettingsSource};
pub use metrics::RunMetrics;
pub use record::{ObstacleStep, RunRecord, StepRecord};
pub use run_error::RunError;

use crate::{
    collision::robot_disc_clearance,
    detection::detect,
    predictor_kind::PredictorKind,
    scenario::{Scenario, obstacle_trajectories},
    sim_predictor_choice::SimPredictorChoice,
};

/// The planner settings a run can be given by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlannerPreset {
    /// [`PlannerConfig::default`].
    Default,
    /// [`PlannerConfig::reference`]: the NLP of the paper's public code.
    Reference,
}

impl PlannerPreset {
    /// Its name on the command line and in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }

    /// Its configuration.
    pub fn config(&self) -> PlannerConfig {
        match self {
            Self::Default => PlannerConfig::default(),
            Self::Reference => PlannerConfig::reference(),
        }
    }
}

/// Everything a closed-loop run needs besides the scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopConfig {
    /// The robot's settings: every obstacle's predictor, the planner (its `horizon` is the
    /// loop's H; its `dt` is overwritten by the scenario's τ), recovery.
    pub settings: NavigatorSettings,
    /// Whether every obstacle's predictor is the oracle, which reads the true motion, instead
    /// of `settings.predictor`.
    pub oracle: bool,
    /// A name for the planner settings in reports.
    pub planner_name: String,
    /// Seed of the obstacle noise and of the GRU's initial weights.
    pub seed: u64,
    /// RK4 sub-steps per control period for the world's motion (default 10).
    pub rk4_substeps: usize,
}

impl Default for LoopConfig {
    fn default() -> Self {
        Self::new(PredictorKind::default(), PlannerPreset::Default, 8, 0)
    }
}

impl LoopConfig {
    /// The default loop with `predictor`, planner `preset`, horizon and seed.
    ///
    /// The planner's real-time budget is lifted (`scp.time_budget_ms = ∞`): a simulation's
    /// outcome must not depend on how loaded the machine is, and the same seed must give the same
    /// run. Planner times are still measured and reported; set a budget to study its effect.
    pub fn new(predictor: PredictorKind, preset: PlannerPreset, horizon: usize, seed: u64) -> Self {
        let mut settings = NavigatorSettings {
            planner: preset.config(),
            ..NavigatorSettings::default()
        };
        settings.planner.horizon = horizon;
        settings.planner.scp.time_budget_ms = f64::INFINITY;
        let mut config = Self {
            settings,
            oracle: false,
            planner_name: preset.name().to_string(),
            seed,
            rk4_substeps: 10,
        };
        config.set_predictor(predictor);
        config
    }

    /// The same loop with another seed.
    pub fn with_seed(&self, seed: u64) -> Self {
        Self {
            seed,
            ..self.clone()
        }
    }

    /// Every obstacle's predictor: the oracle, or `kind` of the catalogue (its settings kept).
    pub fn set_predictor(&mut self, kind: PredictorKind) {
        self.oracle = kind == PredictorKind::Oracle;
        if let Some(model) = kind.model() {
            self.settings.predictor.kind = model;
        }
    }

    /// Every obstacle's predictor, by name.
    pub fn predictor(&self) -> PredictorKind {
        if self.oracle {
            PredictorKind::Oracle
        } else {
            PredictorKind::from(self.settings.predictor.kind)
        }
    }

    /// Horizon H of the predictors and the planner.
    pub fn horizon(&self) -> usize {
        self.settings.planner.horizon
    }

    /// γ of the boxes.
    pub fn confidence(&self) -> ConfidenceSchedule {
        self.settings.predictor.confidence()
    }

    /// The box calibration of the GP-based predictors.
    pub fn calibration(&self) -> Calibration {
        self.settings.predictor.leapo.calibration
    }

    /// The predictor of every obstacle for control period `dt`.
    pub(crate) fn predictor_choice(&self, dt: f64) -> SimPredictorChoice {
        let catalogue = self
            .settings
            .predictor
            .clone()
            .with_timing(self.settings.planner.look_ahead_periods(), dt);
        SimPredictorChoice::new(self.predictor(), catalogue.with_seed(self.seed))
    }

    /// The navigator's settings for control period `dt`. The step's budget is on (at its
    /// default) only when the planner's is: a lifted budget means a run that must not depend on
    /// the clock.
    pub(crate) fn navigator_settings(&self, dt: f64) -> NavigatorSettings {
        let mut settings = self.settings.clone().with_timing(self.horizon(), dt);
        if !settings.planner.scp.time_budget_ms.is_finite() {
            settings.step_budget = None;
        }
        settings
    }
}

/// Runs `scenario` in closed loop with `config`.
///
/// # Errors
/// As [`run_closed_loop_observed`].
pub fn run_closed_loop(scenario: &Scenario, config: &LoopConfig) -> Result<RunRecord, RunError> {
    run_closed_loop_observed(scenario, config, &mut |_| {})
}

/// As [`run_closed_loop`], calling `on_step` with each step's record as soon as the step is
/// done (before the next one is computed): how `leapo-sim run --live` publishes while the loop
/// runs.
///
/// # Errors
/// [`RunError`] for an invalid scenario or setting ([`RunError::InvalidOption`] for a zero
/// horizon or sub-step count), a predictor or planner rejecting its input (a non-finite state,
/// say), or [`RunError::StartsInCollision`] when an obstacle overlaps the robot at t = 0.
/// Solver trouble is never an error: it is the plan's status, and the run goes on.
pub fn run_closed_loop_observed(
    scenario: &Scenario,
    config: &LoopConfig,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<RunRecord, RunError> {
    scenario.validate()?;
    if config.horizon() == 0 {
        return Err(RunError::InvalidOption {
            option: "horizon",
            reason: "must be at least 1".into(),
        });
    }
    let dt = scenario.dt;
    let settings = config.navigator_settings(dt);
    let step_times: Vec<f64> = settings.planner.step_times().collect();
    let shape = settings.planner.shape;
    let model = settings.planner.model;
    let predictors = config.predictor_choice(dt);
    // Checked here, once, so that a bad setting fails before the first obstacle is seen.
    if let SimPredictorChoice::Model(choice) = &predictors {
        choice.validate()?;
    }
    let specs = scenario.obstacles.clone();
    let mut navigator: Navigator<dyn Predictor> = Navigator::with_predictors(
        settings,
        Box::new(move |id| {
            let spec = usize::try_from(id).ok().and_then(|j| specs.get(j));
            let spec = spec.ok_or_else(|| {
                PredictorError::from(InvalidSetting::new(
                    "id",
                    id,
                    "the scenario has no obstacle of this index",
                ))
            })?;
            predictors.build(Some(spec))
        }),
    )?;
    let truth = obstacle_trajectories(scenario, config.seed, scenario.steps);
    let mut state = scenario.robot_start_state();
    for (j, o) in scenario.obstacles.iter().enumerate() {
        let clearance = robot_disc_clearance(&shape, &state, &truth[j][0], o.radius);
        if clearance.is_nan() || clearance < 0.0 {
            return Err(RunError::StartsInCollision {
                obstacle: j,
                clearance,
            });
        }
    }
    let mut steps = Vec::with_capacity(scenario.steps + 1);
    for k in 0..=scenario.steps {
        let t = k as f64 * dt;
        let centres = truth.iter().map(|c| c[k]);
        let mut record = StepRecord {
            step: k,
            time: t,
            state,
            reference: scenario.reference.at(t),
            obstacles: Vec::with_capacity(truth.len()),
            planned_obstacles: Vec::new(),
            plan: None,
            input: None,
            recovery: false,
        };
        let observed = detect(
            t,
            state.position(),
            centres
                .clone()
                .zip(scenario.obstacles.iter().map(|o| o.radius)),
            scenario.detection_range,
        );
        // The paper deletes an obstacle's recordings as soon as it leaves the detection range.
        for id in navigator.tracked_ids() {
            if !observed.iter().any(|o| o.id == id) {
                navigator.forget(id);
            }
        }
        // What the navigator publishes of its tracks: the prediction and model statistics of
        // each track observed this period.
        let mut published: Vec<(u64, Option<Prediction>, Option<PredictorStats>)> = Vec::new();
        let decision = if k < scenario.steps {
            let reference: Vec<Vector2<f64>> = step_times
                .iter()
                .map(|ahead| scenario.reference.at(t + ahead))
                .collect();
            let mut sink = |m: &NavigatorMessages<'_, dyn Predictor>| {
                published = m
                    .tracks
                    .iter()
                    .filter(|track| observed.iter().any(|o| o.id == track.object.id))
                    .map(|track| {
                        let prediction = track.prediction.ok().cloned();
                        let stats = prediction.as_ref().and(track.predictor.model_stats());
                        (track.object.id, prediction, stats)
                    })
                    .collect();
            };
            Some(navigator.step_published(t, &state, &reference, &observed, &mut sink)?)
        } else {
            // The final state: observed, but no plan is made from it.
            None
        };
        for (j, (centre, spec)) in centres.zip(&scenario.obstacles).enumerate() {
            let (prediction, stats) = match published.iter_mut().find(|p| p.0 == j as u64) {
                Some((_, prediction, stats)) => (prediction.take(), stats.take()),
                None => (None, None),
            };
            record.obstacles.push(ObstacleStep {
                truth: centre,
                radius: spec.radius,
                tracked: prediction.is_some(),
                clearance: robot_disc_clearance(&shape, &state, &centre, spec.radius),
                stats,
                prediction,
            });
        }
        let Some(decision) = decision else {
            on_step(&record);
            steps.push(record);
            break;
        };
        let next = model.step_rk4(&state, &decision.input, dt, config.rk4_substeps);
        record.planned_obstacles = decision
            .obstacles
            .iter()
            .map(|(id, _)| *id as usize)
            .collect();
        record.input = Some(decision.input);
        record.recovery = decision.source == InputSource::Recovery;
        record.plan = Some(decision.plan);
        on_step(&record);
        steps.push(record);
        state = next;
    }
    let metrics = RunMetrics::of(&steps);
    Ok(RunRecord {
        scenario: scenario.name.clone(),
        seed: config.seed,
        predictor: config.predictor().name().to_string(),
        planner: config.planner_name.clone(),
        horizon: config.horizon(),
        dt,
        steps,
        metrics,
    })
}
