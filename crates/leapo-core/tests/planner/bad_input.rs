//! Tests of the planner on bad input: typed errors, flagged plans, speeds brought back in bounds.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig, PlannerError, ScpStatus},
    robot::RobotState,
};

use nalgebra::Vector2;

use super::{dynamics_error, reference, within_bounds};

fn setup() -> (Planner, PlannerConfig) {
    let cfg = PlannerConfig::default();
    (Planner::new(cfg).unwrap(), cfg)
}

#[test]
fn nan_state_is_an_error() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, f64::NAN, 0.0, 6.0);
    let r = reference(0.0, 0, cfg.horizon);
    assert!(matches!(
        p.plan(&s, &r, &[]),
        Err(PlannerError::NonFiniteState { .. })
    ));
}

#[test]
fn wrong_reference_length_is_an_error() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let r = reference(0.0, 0, cfg.horizon - 1);
    assert_eq!(
        p.plan(&s, &r, &[]),
        Err(PlannerError::ReferenceLength {
            expected: cfg.horizon,
            got: cfg.horizon - 1
        })
    );
    let mut r = reference(0.0, 0, cfg.horizon);
    r[3].y = f64::INFINITY;
    assert_eq!(
        p.plan(&s, &r, &[]),
        Err(PlannerError::NonFiniteReference { step: 4 })
    );
}

#[test]
fn obstacle_with_wrong_horizon_is_an_error() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let r = reference(0.0, 0, cfg.horizon);
    let obs = InflatedObstacle::stationary(Vector2::new(10.0, 2.0), 2.0, cfg.horizon + 2);
    assert!(matches!(
        p.plan(&s, &r, &[obs]),
        Err(PlannerError::ObstacleHorizon { obstacle: 0, .. })
    ));
}

#[test]
fn non_finite_or_negative_obstacle_data_is_an_error() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let r = reference(0.0, 0, cfg.horizon);
    let good = InflatedObstacle::stationary(Vector2::new(10.0, 2.0), 2.0, cfg.horizon);
    let mut nan_centre = good.clone();
    nan_centre.centers[2].x = f64::NAN;
    assert!(matches!(
        p.plan(&s, &r, &[good.clone(), nan_centre]),
        Err(PlannerError::InvalidObstacle {
            obstacle: 1,
            step: 3,
            ..
        })
    ));
    let mut neg = good.clone();
    neg.half_widths[0].y = -0.1;
    assert!(p.plan(&s, &r, &[neg]).is_err());
    let mut rad = good;
    rad.radius = f64::NAN;
    assert!(p.plan(&s, &r, &[rad]).is_err());
}

#[test]
fn obstacle_on_top_of_robot_gives_a_flagged_plan() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let r = reference(0.0, 0, cfg.horizon);
    let obs = InflatedObstacle::stationary(Vector2::new(0.5, 2.0), 2.0, cfg.horizon);
    let plan = p.plan(&s, &r, &[obs]).unwrap();
    assert!(!plan.ok(), "{:?}", plan.status);
    assert!(matches!(
        plan.status,
        ScpStatus::Infeasible { .. } | ScpStatus::Fallback { .. }
    ));
    assert!(plan.max_violation > 0.0);
    assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
    assert!(within_bounds(&cfg, &plan, 1e-9));
}

#[test]
fn speed_outside_bounds_is_brought_back() {
    let (mut p, cfg) = setup();
    let s = RobotState::new(0.0, 2.0, 0.0, 25.0);
    let r = reference(0.0, 0, cfg.horizon);
    let plan = p.plan(&s, &r, &[]).unwrap();
    assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
    // Braking at the largest rate is the best it can do.
    for (i, st) in plan.states.iter().enumerate() {
        assert!(st.v <= 25.0 + cfg.model.accel_min * cfg.dt * (i + 1) as f64 + 1e-9);
    }
}
