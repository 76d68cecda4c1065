//! Tests of the recovery mode's check of plans that keep the margin.

use std::time::Duration;

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Plan, PlannerConfig, ScpStatus},
    robot::{RobotInput, RobotState},
    runtime::{Recovery, RecoverySettings},
};
use nalgebra::Vector2;

/// A plan from `s0` that holds speed and heading for H steps, with `status`.
fn straight_plan(cfg: &PlannerConfig, s0: &RobotState, status: ScpStatus) -> Plan {
    let inputs = vec![RobotInput::new(0.0, 0.0); cfg.horizon];
    let mut s = *s0;
    let states = inputs
        .iter()
        .map(|u| {
            s = cfg.model.step_euler(&s, u, cfg.dt);
            s
        })
        .collect();
    Plan {
        states,
        inputs,
        status,
        iterations: 1,
        solve_time: Duration::ZERO,
        clearance: Vec::new(),
        cost: 0.0,
        max_violation: 0.0,
    }
}

/// An obstacle on the robot's line y = 2 at x = 40, coming at it at `speed`.
fn oncoming(cfg: &PlannerConfig, speed: f64) -> InflatedObstacle {
    InflatedObstacle {
        centers: (1..=cfg.horizon)
            .map(|i| Vector2::new(40.0 - speed * cfg.dt * i as f64, 2.0))
            .collect(),
        half_widths: vec![Vector2::repeat(0.5); cfg.horizon],
        radius: 1.0,
    }
}

/// r_i: 6 m/s along y = 2 from x = 0.
fn reference(i: usize) -> Vector2<f64> {
    Vector2::new(0.6 * i as f64, 2.0)
}

#[test]
fn a_plan_that_keeps_the_margin_but_meets_a_fast_obstacle_beyond_the_horizon_is_replaced() {
    let cfg = PlannerConfig::default();
    let s0 = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let plan = straight_plan(&cfg, &s0, ScpStatus::Converged);
    assert!(plan.ok());
    // At 20 m/s the obstacle's rounded box is still 15 m from the robot's front at H (0.8 s),
    // and meets it 1.4 s from now: too soon to get out of its way after H, not to swerve now.
    let fast = [oncoming(&cfg, 20.0)];
    let mut recovery = Recovery::new(RecoverySettings::default());
    let input = recovery.choose(&cfg, &s0, &plan, &fast, reference);
    let input = input.expect("the collision beyond the horizon should be avoided");
    assert!(input.steer.abs() > 0.1, "{input:?}");
    // Without the check, a plan that keeps the margin is always kept.
    let mut unchecked = Recovery::new(RecoverySettings {
        check_ok_plans: false,
        ..RecoverySettings::default()
    });
    assert_eq!(unchecked.choose(&cfg, &s0, &plan, &fast, reference), None);
}

#[test]
fn a_plan_that_keeps_the_margin_and_can_still_escape_after_the_horizon_is_kept() {
    let cfg = PlannerConfig::default();
    let s0 = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let plan = straight_plan(&cfg, &s0, ScpStatus::Converged);
    let mut recovery = Recovery::new(RecoverySettings::default());
    // At 2 m/s the obstacle meets the robot's straight continuation after about 4 s, beyond
    // the look-ahead (2 s); at 8 m/s, in about 2 s, which the planner can still avoid after H
    // as well as any manoeuvre now.
    for speed in [2.0, 8.0] {
        let slow = [oncoming(&cfg, speed)];
        assert_eq!(
            recovery.choose(&cfg, &s0, &plan, &slow, reference),
            None,
            "{speed} m/s"
        );
    }
}
