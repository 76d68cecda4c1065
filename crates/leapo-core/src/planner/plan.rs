//! A plan: the states and inputs over the horizon, its status, clearances and cost.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::ScpStatus;
use crate::robot::{RobotInput, RobotState};

/// The planner's output for one control period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Planned states s_1..s_H. They satisfy the Euler dynamics exactly (they are a roll-out of
    /// `inputs` from the given state), whatever the status.
    pub states: Vec<RobotState>,
    /// Planned inputs u_0..u_{H−1}, within their bounds; apply `inputs[0]` now.
    pub inputs: Vec<RobotInput>,
    /// How the call ended, and whether this is the optimiser's plan or a fallback.
    pub status: ScpStatus,
    /// Convex subproblems solved.
    pub iterations: usize,
    /// Wall time of the whole call.
    pub solve_time: Duration,
    /// Per obstacle, per step i = 1..H: the exact signed distance between the robot rectangle at
    /// s_i and the obstacle's box grown by its radius \[m\] (negative = overlap).
    pub clearance: Vec<Vec<f64>>,
    /// Objective of the NLP at the plan: tracking, input, input-rate and risk terms, without the
    /// slack penalty.
    pub cost: f64,
    /// Largest shortfall of a margin α below its lower bound \[m\]; 0 when feasible.
    pub max_violation: f64,
}

impl Plan {
    /// Whether the plan is a fallback rather than the optimiser's.
    pub fn is_fallback(&self) -> bool {
        self.status.is_fallback()
    }

    /// Whether the plan is the optimiser's and meets the collision constraints.
    pub fn ok(&self) -> bool {
        self.status.ok()
    }

    /// The smallest clearance over all obstacles and steps (`f64::INFINITY` with no obstacle).
    pub fn min_clearance(&self) -> f64 {
        self.clearance
            .iter()
            .flatten()
            .fold(f64::INFINITY, |a, &b| a.min(b))
    }
}
