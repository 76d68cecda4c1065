//! Tests of reference tracking with no obstacle, and of a reset planner.

use leapo_core::{
    planner::{Planner, PlannerConfig, ScpStatus},
    robot::RobotState,
};

use super::{dynamics_error, reference};

#[test]
fn no_obstacle_tracks_straight_line() {
    for cfg in [PlannerConfig::default(), PlannerConfig::reference()] {
        let mut planner = Planner::new(cfg).unwrap();
        let s0 = RobotState::new(0.0, 2.0, 0.0, 6.0);
        let r = reference(0.0, 0, cfg.horizon);
        let plan = planner.plan(&s0, &r, &[]).unwrap();
        assert_eq!(plan.status, ScpStatus::Converged);
        for (s, p) in plan.states.iter().zip(&r) {
            assert!((s.position() - p).norm() < 1e-3, "{s:?} vs {p}");
        }
        assert!(dynamics_error(&cfg, &s0, &plan) < 1e-9);
        assert!(plan.clearance.is_empty());
    }
}

#[test]
fn no_obstacle_offset_start_closes_in_on_the_reference() {
    let cfg = PlannerConfig::default();
    let mut planner = Planner::new(cfg).unwrap();
    let mut s = RobotState::new(0.0, 0.0, 0.0, 6.0);
    for k in 0..40 {
        let plan = planner
            .plan(&s, &reference(0.0, k, cfg.horizon), &[])
            .unwrap();
        assert!(plan.ok(), "period {k}: {:?}", plan.status);
        s = cfg.model.step_euler(&s, &plan.inputs[0], cfg.dt);
    }
    let r_end = reference(0.0, 39, cfg.horizon)[0];
    assert!((s.position() - r_end).norm() < 0.3, "{s:?} vs {r_end}");
}

#[test]
fn reset_gives_the_same_plan_as_a_fresh_planner() {
    let cfg = PlannerConfig::default();
    let s0 = RobotState::new(0.0, 0.5, 0.1, 5.0);
    let r = reference(0.0, 0, cfg.horizon);
    let mut fresh = Planner::new(cfg).unwrap();
    let first = fresh.plan(&s0, &r, &[]).unwrap();
    let mut used = Planner::new(cfg).unwrap();
    used.plan(&RobotState::new(3.0, 3.0, -0.5, 2.0), &r, &[])
        .unwrap();
    used.reset();
    let again = used.plan(&s0, &r, &[]).unwrap();
    // Equal up to the solver's scaling, which is fixed when its instance is built: the first
    // state's cost-to-go (facing away from the reference) gives the instance another scaling,
    // and the plans then agree within the solver's tolerance (1e-4), not to 1e-6.
    for (a, b) in first.inputs.iter().zip(&again.inputs) {
        assert!((a.steer - b.steer).abs() < 1e-3 && (a.accel - b.accel).abs() < 1e-3);
    }
}
