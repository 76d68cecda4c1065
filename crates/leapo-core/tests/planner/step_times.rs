//! Tests of the plan's coarse steps: the grid, its validation, and what the longer look-ahead
//! buys.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Plan, Planner, PlannerConfig, PlannerError},
    robot::RobotState,
};

use nalgebra::Vector2;

use super::{dynamics_error, within_bounds};

/// The default car looking 2 s ahead: 8 steps of 0.1 s, then 6 of 0.2 s.
fn two_seconds() -> PlannerConfig {
    PlannerConfig {
        coarse_steps: 6,
        coarse_stride: 2,
        ..PlannerConfig::default()
    }
}

#[test]
fn the_grid_is_fine_then_coarse() {
    let cfg = two_seconds();
    assert_eq!(cfg.steps(), 14);
    assert_eq!(cfg.look_ahead_periods(), 20);
    let times: Vec<f64> = cfg.step_times().collect();
    let lengths: Vec<f64> = (1..=cfg.steps()).map(|i| cfg.dt_into(i)).collect();
    for (i, t) in times.iter().enumerate() {
        let expected: f64 = lengths[..=i].iter().sum();
        assert!(
            (t - expected).abs() < 1e-12,
            "step {}: {t} vs {expected}",
            i + 1
        );
    }
    assert!(lengths[..8].iter().all(|&l| (l - 0.1).abs() < 1e-12));
    assert!(lengths[8..].iter().all(|&l| (l - 0.2).abs() < 1e-12));
    // Without coarse steps the grid is the paper's.
    let paper = PlannerConfig::default();
    assert_eq!(paper.steps(), paper.horizon);
    assert_eq!(paper.look_ahead_periods(), paper.horizon);
}

#[test]
fn a_bad_coarse_grid_is_named() {
    for (cfg, field) in [
        (
            PlannerConfig {
                coarse_stride: 0,
                ..two_seconds()
            },
            "coarse_stride",
        ),
        (
            PlannerConfig {
                coarse_stride: 1000,
                ..two_seconds()
            },
            "coarse_stride",
        ),
        (
            PlannerConfig {
                coarse_steps: usize::MAX,
                ..two_seconds()
            },
            "coarse_steps",
        ),
    ] {
        let Err(PlannerError::InvalidSetting(e)) = cfg.validate() else {
            panic!("{cfg:?} accepted");
        };
        assert_eq!(e.field, field);
        assert!(Planner::new(cfg).is_err());
    }
}

/// The reference at 6 m/s along y = 2 at the plan's step times, period k.
fn reference(cfg: &PlannerConfig, k: usize) -> Vec<Vector2<f64>> {
    (1..=cfg.steps())
        .map(|i| Vector2::new(0.6 * (k + cfg.period_of(i)) as f64, 2.0))
        .collect()
}

/// A 0.5 m disc crossing the road at 3 m/s that meets the reference at 1.6 s, at the
/// plan's step times.
fn crosser(cfg: &PlannerConfig) -> InflatedObstacle {
    let centers = cfg
        .step_times()
        .map(|t| Vector2::new(9.6, 2.0 + 3.0 * (1.6 - t)))
        .collect();
    InflatedObstacle {
        centers,
        half_widths: vec![Vector2::zeros(); cfg.steps()],
        radius: 0.5,
    }
}

/// How much the first input of a plan cruising at 6 m/s, changes with `obstacles`, its clearance and the plan.
fn first_inputs(cfg: PlannerConfig, obstacles: &[InflatedObstacle]) -> (f64, f64, Plan) {
    let s = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let free = Planner::new(cfg)
        .unwrap()
        .plan(&s, &reference(&cfg, 0), &[])
        .unwrap();
    let plan = Planner::new(cfg)
        .unwrap()
        .plan(&s, &reference(&cfg, 0), obstacles)
        .unwrap();
    assert!(dynamics_error(&cfg, &s, &plan) < 1e-9);
    assert!(within_bounds(&cfg, &plan, 1e-6));
    let change = |u: &leapo_core::robot::RobotInput, v: &leapo_core::robot::RobotInput| {
        (u.steer - v.steer).abs() + (u.accel - v.accel).abs()
    };
    let first = change(&free.inputs[0], &plan.inputs[0]);
    (first, plan.min_clearance(), plan)
}

#[test]
fn boxes_at_the_coarse_steps_shape_the_plan_now() {
    let short = PlannerConfig::default();
    let (change, _, _) = first_inputs(short, &[crosser(&short)]);
    // Within 0.8 s the crosser is far from the robot: the plan ignores it.
    assert!(change < 1e-6, "the 0.8 s plan reacted: {change}");
    let long = two_seconds();
    let (change, clearance, plan) = first_inputs(long, &[crosser(&long)]);
    // At 1.6 s, a coarse step, it stands on the reference: the 2 s plan acts now and keeps
    // the margin there.
    let (alpha_min, _) = long.risk.bounds();
    assert!(change > 1e-2, "the 2 s plan did not react: {change}");
    assert!(plan.ok(), "{:?}", plan.status);
    assert!(clearance >= alpha_min - 1e-3, "clearance {clearance}");
}
