//! Issue 23: beyond the K nearest obstacles, one half-plane per (obstacle, step) keeps the same
//! margin conservatively; with at most K the subproblem is the exact one.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Plan, Planner, PlannerConfig, RiskCost, box_clearance},
    robot::{RobotShape, RobotState},
};
use nalgebra::Vector2;
use proptest::prelude::*;

fn standing(x: f64, y: f64, h: usize) -> InflatedObstacle {
    InflatedObstacle {
        centers: vec![Vector2::new(x, y); h],
        half_widths: vec![Vector2::repeat(0.1); h],
        radius: 0.3,
    }
}

/// The smallest exact clearance of the plan's states to every obstacle at every step.
fn min_exact_clearance(
    cfg: &PlannerConfig,
    states: &[RobotState],
    obs: &[InflatedObstacle],
) -> f64 {
    obs.iter()
        .flat_map(|o| {
            states.iter().enumerate().map(move |(k, s)| {
                box_clearance(&cfg.shape, s, &o.centers[k], &o.half_widths[k], o.radius)
            })
        })
        .fold(f64::INFINITY, f64::min)
}

/// The pedestrian robot of `shape` with only the hard margin (no risk cost) and one exact
/// person.
fn hard_margin(shape: RobotShape) -> PlannerConfig {
    PlannerConfig {
        shape,
        exact_obstacles: 1,
        risk: RiskCost::Hinge {
            weight: 0.0,
            desired: 0.5,
            alpha_min: 0.1,
        },
        ..PlannerConfig::pedestrian()
    }
}

/// The robot at 1.2 m/s drawn by its reference (0.6 m to the left) towards a row of people
/// 1.1 m to its left, along the whole look-ahead (3 s at up to 1.5 m/s): the plan, checked ok
/// and clear of every person by the exact geometry, and the people.
fn plan_along_wall(cfg: PlannerConfig) -> (Plan, Vec<InflatedObstacle>) {
    let reference: Vec<_> = cfg
        .step_times()
        .map(|t| Vector2::new(1.2 * t, 0.6))
        .collect();
    let wall: Vec<_> = (0..14)
        .map(|k| standing(0.2 + 0.4 * k as f64, 1.1, cfg.steps()))
        .collect();
    let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
    let plan = Planner::new(cfg)
        .unwrap()
        .plan(&s0, &reference, &wall)
        .unwrap();
    assert!(plan.ok(), "{:?}", plan.status);
    let (alpha_min, _) = cfg.risk.bounds();
    assert!(min_exact_clearance(&cfg, &plan.states, &wall) >= alpha_min - 1e-4);
    (plan, wall)
}

/// The plan's largest y: how near it comes to the wall.
fn highest(plan: &Plan) -> f64 {
    plan.states.iter().map(|s| s.y).fold(f64::MIN, f64::max)
}

#[test]
fn a_wall_of_half_plane_people_is_kept_clear_of_conservatively() {
    let cfg = hard_margin(PlannerConfig::pedestrian().shape);
    let (plan, wall) = plan_along_wall(cfg);
    let (alpha_min, _) = cfg.risk.bounds();
    // A half-plane keeps the centre 1.1 − 0.1 − 0.3 − 0.1 − ρ = 0.21 m off the people's line
    // (ρ = 0.39 m, the robot's half diagonal), an exact pair lets it reach about
    // 1.1 − 0.1 − 0.3 − 0.1 − 0.25 = 0.35 m when parallel: the half-planes bind, and
    // conservatively.
    let rho = cfg.shape.half_length.hypot(cfg.shape.half_width);
    let half_plane_limit = 1.1 - 0.1 - 0.3 - alpha_min - rho;
    // Between two people the nearest point is a corner and the half-plane tilts: up to a
    // centimetre more there.
    assert!(highest(&plan) <= half_plane_limit + 1e-2);
    assert!(
        highest(&plan) >= half_plane_limit - 0.05,
        "the wall does not bind"
    );
    let exact = PlannerConfig {
        exact_obstacles: wall.len(),
        ..cfg
    };
    let (exact_plan, _) = plan_along_wall(exact);
    assert!(highest(&exact_plan) > half_plane_limit + 0.05);
}

#[test]
fn a_disc_robot_keeps_its_own_margin_from_the_wall_not_its_squares() {
    // The wall of the test above, for a disc of radius 0.3 m: every pair is a half-plane, and
    // for a disc it is exact at the iterate. Its centre may come to 1.1 − 0.1 − 0.3 − 0.1 − 0.3
    // = 0.3 m of the people's line (the 0.6 m square's half-plane: 0.18 m).
    let cfg = hard_margin(RobotShape::disc(0.3));
    let (plan, wall) = plan_along_wall(cfg);
    let (alpha_min, _) = cfg.risk.bounds();
    let limit = 1.1 - 0.1 - 0.3 - alpha_min - 0.3;
    assert!(highest(&plan) <= limit + 1e-2, "{}", highest(&plan));
    assert!(highest(&plan) >= limit - 0.05, "the wall does not bind");
    // The claimed clearance is the disc's own.
    let claimed = plan.min_clearance();
    let exact = min_exact_clearance(&cfg, &plan.states, &wall);
    assert!(
        (claimed - exact).abs() < 1e-3,
        "claimed {claimed}, exact {exact}"
    );
}

#[test]
fn with_one_half_plane_row_per_step_the_wall_is_still_kept_clear() {
    // The disc beside the wall of the tests above, its subproblems holding one half-plane row
    // per step (of up to 14 people): the merit still counts every person, so the plan keeps
    // its margin from all of them and comes as near the wall as with a row for each.
    let cfg = hard_margin(RobotShape::disc(0.3));
    let (all, _) = plan_along_wall(cfg);
    let (one, wall) = plan_along_wall(PlannerConfig {
        half_planes_per_step: 1,
        ..cfg
    });
    let (alpha_min, _) = cfg.risk.bounds();
    assert!(min_exact_clearance(&cfg, &one.states, &wall) >= alpha_min - 1e-4);
    assert!(
        (highest(&one) - highest(&all)).abs() < 0.05,
        "{} against {}",
        highest(&one),
        highest(&all)
    );
}

#[test]
fn with_at_most_k_obstacles_the_plan_is_the_exact_one() {
    let mut base = PlannerConfig::pedestrian();
    // Plans compared for equality must not depend on the machine's load (a budget cut one
    // short in a loaded CI run).
    base.scp.time_budget_ms = f64::INFINITY;
    let h = base.steps();
    let s0 = RobotState::new(0.0, 0.0, 0.0, 1.2);
    let reference: Vec<_> = base
        .step_times()
        .map(|t| Vector2::new(1.2 * t, 0.0))
        .collect();
    let people = [standing(1.3, 0.1, h), standing(0.8, -0.9, h)];
    let plan = |k: usize| {
        let cfg = PlannerConfig {
            exact_obstacles: k,
            ..base
        };
        Planner::new(cfg)
            .unwrap()
            .plan(&s0, &reference, &people)
            .unwrap()
    };
    let (two, many, one) = (plan(2), plan(50), plan(1));
    assert_eq!(two.states, many.states);
    assert_eq!(two.inputs, many.inputs);
    // With one exact obstacle the other is a half-plane: another subproblem.
    assert_ne!(one.states, two.states);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]
    /// Among up to 40 walking people (most of them half-plane pairs; every one for a disc robot),
    /// a plan that says it is ok keeps every (obstacle, step) clear of its inflated box by the
    /// exact geometry.
    #[test]
    fn an_ok_plan_in_a_crowd_keeps_every_margin(
        people in prop::collection::vec(
            (-4.0f64..6.0, -4.0f64..4.0, 0.0f64..std::f64::consts::TAU), 10..40),
        v0 in 0.0f64..1.5,
        disc in any::<bool>(),
    ) {
        let walker = PlannerConfig::pedestrian();
        let cfg = if disc {
            PlannerConfig { shape: RobotShape::disc(0.3), ..walker }
        } else {
            walker
        };
        let times: Vec<f64> = cfg.step_times().collect();
        let s0 = RobotState::new(0.0, 0.0, 0.0, v0);
        let reference: Vec<_> = times.iter().map(|t| Vector2::new(1.2 * t, 0.0)).collect();
        let obstacles: Vec<_> = people
            .iter()
            .filter(|(x, y, _)| x.hypot(*y) > 1.0)
            .map(|&(x, y, a)| InflatedObstacle {
                centers: times
                    .iter()
                    .map(|t| Vector2::new(x, y) + 1.3 * t * Vector2::new(a.cos(), a.sin()))
                    .collect(),
                half_widths: times.iter().map(|t| Vector2::repeat(0.5 * t)).collect(),
                radius: 0.3,
            })
            .collect();
        let mut planner = Planner::new(cfg).unwrap();
        for _ in 0..2 {
            let plan = planner.plan_after(0, &s0, &reference, &obstacles).unwrap();
            let (alpha_min, _) = cfg.risk.bounds();
            if plan.ok() {
                prop_assert!(min_exact_clearance(&cfg, &plan.states, &obstacles) >= alpha_min - 1e-3);
            }
        }
    }
}
