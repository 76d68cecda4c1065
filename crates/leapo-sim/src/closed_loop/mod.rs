//! The closed loop: the robot (continuous model, RK4), the obstacles (seeded truth), detection,
//! one predictor per obstacle, the planner every control period, and the measures of the run.
//!
//! Per period k (t_k = kτ): each obstacle within R_d of the robot is observed at its true
//! centre and predicted H steps ahead (an obstacle that leaves range is forgotten); each
//! prediction is inflated by its disc radius; the planner plans from the true state s_k along
//! r(t_k + iτ), i = 1..H; the first input is applied (or the recovery mode's, see [`Recovery`])
//! and the state is integrated over τ with RK4 sub-steps of the continuous model (20). The
//! exact clearance of the robot rectangle to every true disc is measured at every step.

mod metrics;
mod record;
mod recovery;

use leapo_core::{
    chance::{ConfidenceSchedule, InflatedObstacle},
    planner::{Planner, PlannerConfig},
    predictor::{Calibration, Propagation},
};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

pub use metrics::RunMetrics;
pub use record::{ObstacleStep, RunRecord, StepRecord};
pub use recovery::Recovery;

use crate::{
    PredictorConfig, PredictorKind, SimError, SimPredictor, TrackedObstacle,
    collision::robot_disc_clearance,
    scenario::{Scenario, obstacle_trajectories},
};

/// The planner settings a run can be given by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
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
        match self {
            Self::Default => "default",
            Self::Reference => "reference",
        }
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
    /// The predictor of every obstacle.
    pub predictor: PredictorKind,
    /// The planner's settings; `horizon` and `dt` are overwritten by this config's horizon and
    /// the scenario's τ.
    pub planner: PlannerConfig,
    /// A name for `planner` in reports.
    pub planner_name: String,
    /// Horizon H of the predictors and the planner (default 8).
    pub horizon: usize,
    /// Seed of the obstacle noise and of the GRU's initial weights.
    pub seed: u64,
    /// γ of the boxes (default 0.95).
    pub confidence: f64,
    /// RK4 sub-steps per control period for the world's motion (default 10).
    pub rk4_substeps: usize,
    /// What the loop does when the plan is not safe by the method's own guarantee.
    pub recovery: Recovery,
}

impl Default for LoopConfig {
    fn default() -> Self {
        Self::new(PredictorKind::Lds, PlannerPreset::Default, 8, 0)
    }
}

impl LoopConfig {
    /// The default loop with `predictor`, planner `preset`, horizon and seed.
    ///
    /// The planner's real-time budget is lifted (`scp.time_budget_ms = ∞`): a simulation's
    /// outcome must not depend on how loaded the machine is, and the same seed must give the same
    /// run. Planner times are still measured and reported; set a budget to study its effect.
    pub fn new(predictor: PredictorKind, preset: PlannerPreset, horizon: usize, seed: u64) -> Self {
        let mut planner = preset.config();
        planner.scp.time_budget_ms = f64::INFINITY;
        Self {
            predictor,
            planner,
            planner_name: preset.name().to_string(),
            horizon,
            seed,
            confidence: 0.95,
            rk4_substeps: 10,
            recovery: Recovery::default(),
        }
    }

    /// The same loop with another seed.
    pub fn with_seed(&self, seed: u64) -> Self {
        Self {
            seed,
            ..self.clone()
        }
    }

    fn predictor_config(&self, dt: f64) -> PredictorConfig {
        PredictorConfig {
            kind: self.predictor,
            horizon: self.horizon,
            dt,
            propagation: Propagation::Joint,
            confidence: ConfidenceSchedule::Constant(self.confidence),
            calibration: Calibration::default(),
            seed: self.seed,
        }
    }

    fn planner_config(&self, dt: f64) -> PlannerConfig {
        PlannerConfig {
            horizon: self.horizon,
            dt,
            ..self.planner
        }
    }
}

/// Runs `scenario` in closed loop with `config`.
///
/// # Errors
/// [`SimError`] for an invalid scenario or setting ([`SimError::InvalidOption`] for a zero
/// horizon or sub-step count), a predictor or planner rejecting its input (a non-finite state,
/// say), or [`SimError::StartsInCollision`] when an obstacle overlaps the robot at t = 0.
/// Solver trouble is never an error: it is the plan's status, and the run goes on.
pub fn run_closed_loop(scenario: &Scenario, config: &LoopConfig) -> Result<RunRecord, SimError> {
    scenario.validate()?;
    if config.horizon == 0 {
        return Err(SimError::InvalidOption {
            option: "horizon",
            reason: "must be at least 1".into(),
        });
    }
    let dt = scenario.dt;
    let h = config.horizon;
    let planner_config = config.planner_config(dt);
    let mut planner = Planner::new(planner_config)?;
    let model = planner_config.model;
    let shape = planner_config.shape;
    let predictors = config.predictor_config(dt);
    let mut tracked: Vec<TrackedObstacle<dyn SimPredictor>> = scenario
        .obstacles
        .iter()
        .map(|o| predictors.build_sim(o).map(TrackedObstacle::with_predictor))
        .collect::<Result<_, _>>()?;
    let truth = obstacle_trajectories(scenario, config.seed, scenario.steps);
    let mut state = scenario.robot_start_state();
    for (j, o) in scenario.obstacles.iter().enumerate() {
        let clearance = robot_disc_clearance(&shape, &state, &truth[j][0], o.radius);
        if clearance.is_nan() || clearance < 0.0 {
            return Err(SimError::StartsInCollision {
                obstacle: j,
                clearance,
            });
        }
    }
    let mut recovery = config.recovery.start();
    let mut steps = Vec::with_capacity(scenario.steps + 1);
    for k in 0..=scenario.steps {
        let t = k as f64 * dt;
        let mut obstacles = Vec::with_capacity(tracked.len());
        let mut inflated: Vec<InflatedObstacle> = Vec::new();
        let mut planned_obstacles = Vec::new();
        for (j, (track, spec)) in tracked.iter_mut().zip(&scenario.obstacles).enumerate() {
            let centre = truth[j][k];
            let prediction = if k < scenario.steps {
                track.update(t, state.position(), centre, scenario.detection_range)?
            } else {
                None
            };
            if let Some(p) = &prediction {
                inflated.push(p.inflate(spec.radius));
                planned_obstacles.push(j);
            }
            obstacles.push(ObstacleStep {
                truth: centre,
                radius: spec.radius,
                tracked: prediction.is_some(),
                clearance: robot_disc_clearance(&shape, &state, &centre, spec.radius),
                stats: prediction.as_ref().and(track.predictor().model_stats()),
                prediction,
            });
        }
        let mut record = StepRecord {
            step: k,
            time: t,
            state,
            reference: scenario.reference.at(t),
            obstacles,
            planned_obstacles,
            plan: None,
            input: None,
            recovery: false,
        };
        if k == scenario.steps {
            // The final state: no plan is made from it.
            steps.push(record);
            break;
        }
        let reference: Vec<Vector2<f64>> = (1..=h)
            .map(|i| scenario.reference.at(t + i as f64 * dt))
            .collect();
        let plan = planner.plan(&state, &reference, &inflated)?;
        let (input, recovered) = recovery.choose(&planner_config, &state, &plan, &inflated, |i| {
            scenario.reference.at(t + i as f64 * dt)
        });
        if recovered {
            // The planner's warm start is its own last plan; after a recovery input it no
            // longer matches the trajectory, so let it start afresh.
            planner.reset();
        }
        let next = model.step_rk4(&state, &input, dt, config.rk4_substeps);
        record.plan = Some(plan);
        record.input = Some(input);
        record.recovery = recovered;
        steps.push(record);
        state = next;
    }
    let metrics = RunMetrics::of(&steps);
    Ok(RunRecord {
        scenario: scenario.name.clone(),
        seed: config.seed,
        predictor: config.predictor.name().to_string(),
        planner: config.planner_name.clone(),
        horizon: h,
        dt,
        steps,
        metrics,
    })
}
