//! What a closed-loop run keeps, step by step: enough to replay it (logs, plots).

use std::collections::BTreeMap;

use leapo_core::{
    planner::Plan,
    predictor::{Prediction, PredictorStats},
    robot::{RobotInput, RobotState},
};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::RunMetrics;

/// One obstacle at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstacleStep {
    /// Its true centre \[m\].
    pub truth: Vector2<f64>,
    /// Its disc radius c_r \[m\].
    pub radius: f64,
    /// Whether it was within the detection range (observed and predicted) this step.
    pub tracked: bool,
    /// Exact signed clearance between the robot rectangle and the true disc \[m\] (< 0: collision).
    pub clearance: f64,
    /// The predictor's output this step (`None` when not tracked).
    pub prediction: Option<Prediction>,
    /// The predictor's statistics after this step's update, where it has any.
    pub stats: Option<PredictorStats>,
}

/// One control period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// Step index k.
    pub step: usize,
    /// Time t_k = k τ \[s\].
    pub time: f64,
    /// The robot's true state s_k.
    pub state: RobotState,
    /// The reference r(t_k) \[m\].
    pub reference: Vector2<f64>,
    /// Every obstacle of the scenario, in scenario order.
    pub obstacles: Vec<ObstacleStep>,
    /// For each obstacle the planner saw, its index in `obstacles` (the order of
    /// `plan.clearance`).
    pub planned_obstacles: Vec<usize>,
    /// The plan made this period (`None` at the final step, which is only observed).
    pub plan: Option<Plan>,
    /// The input applied over [t_k, t_{k+1}) (`None` at the final step).
    pub input: Option<RobotInput>,
    /// Whether the loop's recovery mode chose the input (the plan was not usable).
    pub recovery: bool,
}

/// A whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Scenario name.
    pub scenario: String,
    /// Seed of the obstacle noise (and the GRU's initial weights).
    pub seed: u64,
    /// Predictor name.
    pub predictor: String,
    /// Planner preset name.
    pub planner: String,
    /// Horizon H.
    pub horizon: usize,
    /// Control period τ \[s\].
    pub dt: f64,
    /// Steps k = 0..=N: N control periods and the final state.
    pub steps: Vec<StepRecord>,
    /// Summary of the run.
    pub metrics: RunMetrics,
}

/// Counts of each status name over `plans`.
pub(crate) fn count_statuses<'a>(plans: impl Iterator<Item = &'a Plan>) -> BTreeMap<String, usize> {
    let mut counts = BTreeMap::new();
    for p in plans {
        *counts.entry(p.status.name().to_string()).or_insert(0) += 1;
    }
    counts
}
