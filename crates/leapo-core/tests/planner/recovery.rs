//! Tests of the planner's restarts: converging obstacles give flagged least-violating plans.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig, ScpStatus},
    robot::RobotState,
};

use nalgebra::Vector2;

use super::{dynamics_error, reference, within_bounds};

/// Two obstacles closing in on the robot's path from both sides at 8 m/s; at k = 0 their
/// rounded boxes are 4 m from the straight-line path, and they meet on it within the horizon.
fn pincer(h: usize, k: usize) -> Vec<InflatedObstacle> {
    [1.0, -1.0]
        .iter()
        .map(|&side| InflatedObstacle {
            centers: (1..=h)
                .map(|i| {
                    let t = 0.1 * (k + i) as f64;
                    Vector2::new(6.0, 2.0 + side * (7.0 - 8.0 * t).max(0.0))
                })
                .collect(),
            half_widths: (1..=h)
                .map(|i| Vector2::repeat(0.1 + 0.05 * i as f64))
                .collect(),
            radius: 2.0,
        })
        .collect()
}

/// Σ margin shortfalls of a plan for lower bound `alpha_min`.
fn shortfall(clearance: &[Vec<f64>], alpha_min: f64) -> f64 {
    clearance
        .iter()
        .flatten()
        .map(|c| (alpha_min - c).max(0.0))
        .sum()
}

#[test]
fn two_converging_obstacles_give_flagged_least_violating_plans() {
    let cfg = PlannerConfig::default();
    let h = cfg.horizon;
    let (alpha_min, _) = cfg.risk.bounds();
    let mut planner = Planner::new(cfg).unwrap();
    // A probe planner that is always forced to fall back to braking, to compare with.
    let mut probe_cfg = cfg;
    probe_cfg.scp.solver_max_iter = 1;
    let mut s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let mut flagged = 0;
    for k in 0..12 {
        let obs = pincer(h, k);
        let plan = planner.plan(&s, &reference(0.0, k, h), &obs).unwrap();
        assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
        assert!(within_bounds(&cfg, &plan, 1e-9));
        eprintln!(
            "period {k}: {:?}, min clearance {:.3}",
            plan.status,
            plan.min_clearance()
        );
        if !plan.ok() {
            flagged += 1;
            assert!(matches!(
                plan.status,
                ScpStatus::Infeasible { .. } | ScpStatus::Fallback { .. }
            ));
        }
        if let ScpStatus::Infeasible { max_violation } = plan.status {
            assert!(max_violation > cfg.scp.tol_violation);
            // Least bad: no more total shortfall than braking.
            let mut probe = Planner::new(probe_cfg).unwrap();
            let brake = probe.plan(&s, &reference(0.0, k, h), &obs).unwrap();
            let ours = shortfall(&plan.clearance, alpha_min);
            assert!(ours <= shortfall(&brake.clearance, alpha_min) + 1e-6);
        }
        s = cfg.model.step_rk4(&s, &plan.inputs[0], cfg.dt, 4);
    }
    assert!(
        flagged > 0,
        "the pincer should make some periods infeasible"
    );
}

#[test]
fn restarts_share_the_per_plan_subproblem_budget() {
    let mut cfg = PlannerConfig::default();
    let h = cfg.horizon;
    // Each SCP run may use 4 subproblems, restarts included; the plan gets 6 in all, so an
    // infeasible first run leaves only 2 for the swerves.
    cfg.scp.max_iterations = 4;
    cfg.scp.restart_iterations = 4;
    cfg.scp.max_total_iterations = 6;
    let mut capped = Planner::new(cfg).unwrap();
    cfg.scp.max_total_iterations = 100;
    let mut free = Planner::new(cfg).unwrap();
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let (mut beyond_cap, mut at_cap) = (false, false);
    for k in 0..12 {
        let obs = pincer(h, k);
        let r = reference(0.0, k, h);
        let plan = capped.plan(&s, &r, &obs).unwrap();
        assert!(plan.iterations <= 6, "period {k}: {}", plan.iterations);
        at_cap |= plan.iterations == 6 && !plan.ok();
        beyond_cap |= free.plan(&s, &r, &obs).unwrap().iterations > 6;
        assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
    }
    assert!(
        beyond_cap,
        "without the cap some period should restart past 6"
    );
    assert!(
        at_cap,
        "with the cap some infeasible period should use all 6"
    );
}
