//! The robot between decisions: it follows its plan when τ is shorter than the period, and its
//! speed stays within the model's bounds.

use leapo_core::{
    planner::PlannerConfig,
    robot::{RobotInput, RobotState},
    runtime::{InputSource, Navigator, NavigatorSettings},
};
use leapo_sim::crowd::follow_decision;
use nalgebra::Vector2;

/// A pedestrian robot's decision from `state`, with no one around, along +x at 1 m/s.
fn decision(state: &RobotState) -> (PlannerConfig, leapo_core::runtime::Decision) {
    let settings = NavigatorSettings::pedestrian(leapo_core::predictor::PredictorKind::Cv);
    let cfg = settings.planner;
    let mut nav = Navigator::new(settings).unwrap();
    let reference: Vec<_> = nav
        .step_times()
        .iter()
        .map(|&t| state.position() + Vector2::new(t, 0.0))
        .collect();
    (cfg, nav.step(0.0, state, &reference, &[]).unwrap())
}

#[test]
fn a_plan_is_followed_input_by_input_through_a_longer_period() {
    let start = RobotState::new(0.0, 0.0, 0.0, 0.0);
    let (cfg, d) = decision(&start);
    assert_eq!(d.source, InputSource::Plan);
    let (m, tau) = (cfg.model, cfg.dt);
    let moved = follow_decision(&m, &start, &d, tau, 0.25, 4);
    // By hand: u_0 and u_1 for τ each, then u_2 for the last 0.05 s.
    let mut s = m.step_rk4(&start, &d.input, tau, 4);
    s = m.step_rk4(&s, &d.plan.inputs[1], tau, 4);
    s = m.step_rk4(&s, &d.plan.inputs[2], 0.25 - 2.0 * tau, 4);
    assert!(
        (moved.to_vector() - s.to_vector()).norm() < 1e-9,
        "{moved:?} {s:?}"
    );
    assert!(moved.v > 0.0);
    // With τ equal to the period it is the first input held.
    let held = follow_decision(&m, &start, &d, 0.25, 0.25, 4);
    let once = m.step_rk4(&start, &d.input, 0.25, 4);
    assert!((held.to_vector() - once.to_vector()).norm() < 1e-12);
}

#[test]
fn an_input_held_past_its_step_neither_reverses_nor_overspeeds_the_robot() {
    let slow = RobotState::new(0.0, 0.0, 0.0, 0.1);
    let (cfg, mut d) = decision(&slow);
    let m = cfg.model;
    // A recovery input, held for the whole period: full braking from 0.1 m/s, planned for 0.1 s.
    d.source = InputSource::Recovery;
    d.input = RobotInput::new(0.0, m.accel_min);
    let stopped = follow_decision(&m, &slow, &d, cfg.dt, 0.25, 4);
    assert!(stopped.v.abs() < 1e-12, "{}", stopped.v);
    assert!(stopped.x > 0.0 && stopped.x < 0.1 * 0.25);
    // Full acceleration just below the top speed ends at the top speed.
    let fast = RobotState::new(0.0, 0.0, 0.0, m.v_max - 0.05);
    d.input = RobotInput::new(0.0, m.accel_max);
    let capped = follow_decision(&m, &fast, &d, cfg.dt, 0.25, 4);
    assert!((capped.v - m.v_max).abs() < 1e-12, "{}", capped.v);
}

#[test]
fn a_bad_step_or_period_neither_hangs_nor_moves_the_robot_wildly() {
    let start = RobotState::new(0.0, 0.0, 0.0, 0.5);
    let (cfg, d) = decision(&start);
    let m = cfg.model;
    let held = follow_decision(&m, &start, &d, 0.25, 0.25, 4);
    for tau in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let moved = follow_decision(&m, &start, &d, tau, 0.25, 4);
        assert!(
            (moved.to_vector() - held.to_vector()).norm() < 1e-12,
            "τ {tau}"
        );
    }
    // A step of 1e-300 s is cut into at most 1000 pieces.
    assert!(follow_decision(&m, &start, &d, 1e-300, 0.25, 1).is_finite());
    for period in [0.0, -1.0, f64::NAN] {
        assert_eq!(follow_decision(&m, &start, &d, cfg.dt, period, 4), start);
    }
}
