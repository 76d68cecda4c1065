//! Screening of pairs that cannot become active: exact where it drops, never where it matters.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig},
    robot::RobotState,
};
use nalgebra::Vector2;
use proptest::prelude::*;

/// Along +x at `speed`, at the plan's step times.
fn straight_reference(cfg: &PlannerConfig, speed: f64) -> Vec<Vector2<f64>> {
    cfg.step_times()
        .map(|t| Vector2::new(speed * t, 0.0))
        .collect()
}

/// The pedestrian robot with its fine steps only: the reach below is that of 0.8 s.
fn fine_pedestrian() -> PlannerConfig {
    let mut cfg = PlannerConfig {
        coarse_steps: 0,
        ..PlannerConfig::pedestrian()
    };
    // Its plans are compared for equality: no budget, so that the machine's load cannot cut one.
    cfg.scp.time_budget_ms = f64::INFINITY;
    cfg
}

fn person(x: f64, y: f64, h: usize) -> InflatedObstacle {
    InflatedObstacle {
        centers: vec![Vector2::new(x, y); h],
        half_widths: vec![Vector2::repeat(0.1); h],
        radius: 0.3,
    }
}

#[test]
fn an_obstacle_beyond_reach_gives_the_plan_without_it_and_still_reports_its_clearance() {
    let cfg = fine_pedestrian();
    let h = cfg.steps();
    let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
    let r = straight_reference(&cfg, 1.2);
    // 1.2 m/s for 0.8 s reaches at most about 1.1 m; this person is 6 m ahead.
    let far = person(6.0, 0.0, h);
    let alone = Planner::new(cfg).unwrap().plan(&s0, &r, &[]).unwrap();
    let beside = Planner::new(cfg)
        .unwrap()
        .plan(&s0, &r, std::slice::from_ref(&far))
        .unwrap();
    assert_eq!(alone.states, beside.states);
    assert_eq!(alone.inputs, beside.inputs);
    assert_eq!(beside.clearance.len(), 1);
    let last = beside.clearance[0][h - 1];
    assert!(last > 4.0 && last < 6.0, "clearance {last}");
}

#[test]
fn an_obstacle_within_reach_is_kept_and_avoided() {
    let cfg = fine_pedestrian();
    let h = cfg.steps();
    let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
    let r = straight_reference(&cfg, 1.2);
    // Standing 1.3 m ahead, on the path: the reference runs into the person by step 6.
    let near = person(1.3, 0.0, h);
    let plan = Planner::new(cfg)
        .unwrap()
        .plan(&s0, &r, std::slice::from_ref(&near))
        .unwrap();
    let (alpha_min, _) = cfg.risk.bounds();
    assert!(plan.ok(), "{:?}", plan.status);
    for c in &plan.clearance[0] {
        assert!(*c >= alpha_min - 1e-3, "clearance {c}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Screening changes the subproblem, not what a plan guarantees: with it on, a plan that
    /// says it is ok keeps every margin, for every obstacle, screened or not.
    #[test]
    fn a_screened_plan_that_is_ok_keeps_every_margin(
        people in prop::collection::vec((-1.0f64..8.0, -4.0f64..4.0), 1..12),
        v0 in 0.0f64..1.5,
    ) {
        let cfg = PlannerConfig::pedestrian();
        let h = cfg.steps();
        let s0 = RobotState::new(0.0, 0.0, 0.0, v0);
        let r = straight_reference(&cfg, 1.2);
        let obstacles: Vec<_> = people
            .iter()
            .filter(|(x, y)| x.hypot(*y) > 1.0)
            .map(|&(x, y)| person(x, y, h))
            .collect();
        let plan = Planner::new(cfg).unwrap().plan(&s0, &r, &obstacles).unwrap();
        let (alpha_min, _) = cfg.risk.bounds();
        prop_assert_eq!(plan.clearance.len(), obstacles.len());
        if plan.ok() {
            for c in plan.clearance.iter().flatten() {
                prop_assert!(*c >= alpha_min - 1e-3, "clearance {}", c);
            }
        }
    }
}
