//! Tests of the planner's fallbacks: braking, then the shifted previous plan.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{FallbackKind, FallbackReason, Planner, PlannerConfig, ScpStatus},
    robot::RobotState,
};

use nalgebra::Vector2;

use super::{dynamics_error, reference, within_bounds};

#[test]
fn forced_solver_failure_brakes_then_shifts() {
    let mut cfg = PlannerConfig::default();
    cfg.scp.solver_max_iter = 1;
    let h = cfg.horizon;
    let obs = [InflatedObstacle::stationary(
        Vector2::new(12.0, 2.0),
        2.0,
        h,
    )];
    let mut planner = Planner::new(cfg).unwrap();
    let s0 = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let plan = planner.plan(&s0, &reference(0.0, 0, h), &obs).unwrap();
    assert!(plan.is_fallback() && !plan.ok());
    match &plan.status {
        ScpStatus::Fallback {
            reason: FallbackReason::SolverFailed { solver_status },
            kind: FallbackKind::Braking,
        } => assert_eq!(solver_status, "MaxIterations"),
        other => panic!("unexpected status {other:?}"),
    }
    assert!(
        plan.inputs
            .iter()
            .all(|u| u.steer == 0.0 && u.accel == cfg.model.accel_min)
    );
    assert!(dynamics_error(&cfg, &s0, &plan) < 1e-12);

    // The next call shifts the previous (braking) plan.
    let s1 = plan.states[0];
    let next = planner.plan(&s1, &reference(0.0, 1, h), &obs).unwrap();
    assert!(matches!(
        next.status,
        ScpStatus::Fallback {
            kind: FallbackKind::ShiftedPrevious,
            ..
        }
    ));
    assert_eq!(next.inputs[..h - 1], plan.inputs[1..]);
    assert!(dynamics_error(&cfg, &s1, &next) < 1e-12);
    assert!(within_bounds(&cfg, &next, 0.0));
}

#[test]
fn braking_fallback_stops_without_reversing() {
    let mut cfg = PlannerConfig::default();
    cfg.scp.solver_max_iter = 1;
    let mut planner = Planner::new(cfg).unwrap();
    let s0 = RobotState::new(0.0, 2.0, 0.0, 0.5);
    let plan = planner
        .plan(&s0, &reference(0.0, 0, cfg.horizon), &[])
        .unwrap();
    assert!(plan.is_fallback());
    assert!(plan.states.iter().all(|s| s.v >= -1e-12));
    assert!(plan.states.last().unwrap().v.abs() < 1e-12);
}
