//! Planner behaviour tests and the helpers they share.

mod bad_input;
mod config;
mod dynamics_prop;
mod fallback;
mod geometry;
mod half_plane;
mod recovery;
mod screening;
mod static_obstacle;
mod step_times;
mod tracking;

use leapo_core::{
    planner::{Plan, PlannerConfig},
    robot::RobotState,
};

use nalgebra::Vector2;

/// r_i = (x0 + 0.6 (k + i), 2): the scenarios' reference at period k.
pub fn reference(x0: f64, k: usize, h: usize) -> Vec<Vector2<f64>> {
    (1..=h)
        .map(|i| Vector2::new(x0 + 0.6 * (k + i) as f64, 2.0))
        .collect()
}

/// Largest deviation of the plan from an Euler roll-out of its inputs from `s0` (each step at
/// its own length).
pub fn dynamics_error(cfg: &PlannerConfig, s0: &RobotState, plan: &Plan) -> f64 {
    let mut s = *s0;
    let mut err = 0.0_f64;
    for (i, (u, p)) in plan.inputs.iter().zip(&plan.states).enumerate() {
        s = cfg.model.step_euler(&s, u, cfg.dt_into(i + 1));
        err = err.max((s.to_vector() - p.to_vector()).amax());
    }
    err
}

/// Whether every input and every planned speed is within the model's bounds (up to `tol`).
pub fn within_bounds(cfg: &PlannerConfig, plan: &Plan, tol: f64) -> bool {
    plan.inputs
        .iter()
        .all(|u| cfg.model.input_within_bounds(u, tol))
        && plan
            .states
            .iter()
            .all(|s| s.v >= cfg.model.v_min - tol && s.v <= cfg.model.v_max + tol)
}
mod no_panic;
