//! Per-run measures of a closed-loop run.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::record::{StepRecord, count_statuses};
use crate::percentiles::Percentiles;

/// What one run measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Control periods simulated.
    pub periods: usize,
    /// Steps k (of 0..=N) at which the robot rectangle overlaps some obstacle disc.
    pub collision_steps: usize,
    /// Smallest exact signed clearance to any obstacle over the run \[m\] (`inf` with none).
    pub min_clearance: f64,
    /// Mean over k = 1..=N of ||p_k − r(t_k)|| \[m\].
    pub tracking_error_mean: f64,
    /// Largest ||p_k − r(t_k)|| \[m\].
    pub tracking_error_max: f64,
    /// Length of the driven path \[m\].
    pub path_length: f64,
    /// Detour: the driven path's length minus the straight distance from start to end \[m\].
    pub detour: f64,
    /// Largest lateral deviation from the reference \[m\]: the part of p_k − r(t_k) across the
    /// reference's direction of travel at t_k (all of it where the reference stands still).
    pub max_deviation: f64,
    /// Planner wall time per period \[ms\].
    pub plan_ms: Percentiles,
    /// Mean SCP iterations (convex subproblems) per period.
    pub scp_iterations_mean: f64,
    /// Periods per plan status name.
    pub statuses: BTreeMap<String, usize>,
    /// Periods whose plan was a fallback (braking or shifted previous plan).
    pub fallbacks: usize,
    /// Periods in which the loop's recovery mode chose the input.
    pub recoveries: usize,
}

/// The largest lateral deviation of the run (see [`RunMetrics::max_deviation`]); the direction
/// of travel at step k is that of the reference from step k − 1 to k + 1 (one-sided at the ends).
fn max_deviation(steps: &[StepRecord]) -> f64 {
    let n = steps.len();
    (0..n)
        .map(|k| {
            let offset = steps[k].state.position() - steps[k].reference;
            let along = steps[(k + 1).min(n - 1)].reference - steps[k.saturating_sub(1)].reference;
            let length = along.norm();
            if length > 1e-12 {
                (along.x * offset.y - along.y * offset.x).abs() / length
            } else {
                offset.norm()
            }
        })
        .fold(0.0, f64::max)
}

impl RunMetrics {
    /// Measures a run from its records.
    pub fn of(steps: &[StepRecord]) -> Self {
        let plans: Vec<_> = steps.iter().filter_map(|s| s.plan.as_ref()).collect();
        let collision_steps = steps
            .iter()
            .filter(|s| s.obstacles.iter().any(|o| o.clearance < 0.0))
            .count();
        let min_clearance = steps
            .iter()
            .flat_map(|s| s.obstacles.iter().map(|o| o.clearance))
            .fold(f64::INFINITY, f64::min);
        let errors: Vec<f64> = steps
            .iter()
            .skip(1)
            .map(|s| (s.state.position() - s.reference).norm())
            .collect();
        let tracking_error_mean = if errors.is_empty() {
            0.0
        } else {
            errors.iter().sum::<f64>() / errors.len() as f64
        };
        let path_length: f64 = steps
            .windows(2)
            .map(|w| (w[1].state.position() - w[0].state.position()).norm())
            .sum();
        let straight = match (steps.first(), steps.last()) {
            (Some(a), Some(b)) => (b.state.position() - a.state.position()).norm(),
            _ => 0.0,
        };
        let iterations: usize = plans.iter().map(|p| p.iterations).sum();
        Self {
            periods: plans.len(),
            collision_steps,
            min_clearance,
            tracking_error_mean,
            tracking_error_max: errors.iter().copied().fold(0.0, f64::max),
            path_length,
            detour: path_length - straight,
            max_deviation: max_deviation(steps),
            plan_ms: Percentiles::of(
                plans
                    .iter()
                    .map(|p| p.solve_time.as_secs_f64() * 1e3)
                    .collect(),
            ),
            scp_iterations_mean: if plans.is_empty() {
                0.0
            } else {
                iterations as f64 / plans.len() as f64
            },
            statuses: count_statuses(plans.iter().copied()),
            fallbacks: plans.iter().filter(|p| p.is_fallback()).count(),
            recoveries: steps.iter().filter(|s| s.recovery).count(),
        }
    }

    /// Whether the robot collided at any step.
    pub fn collided(&self) -> bool {
        self.collision_steps > 0
    }
}
