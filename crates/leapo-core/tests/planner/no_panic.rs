//! Issue 14: no panic from the planner on any configuration or input: a typed error, or a plan
//! whose states, inputs and clearances are finite and whose status says what it is.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig},
    robot::RobotState,
};
use nalgebra::Vector2;
use proptest::prelude::*;

use super::{dynamics_error, reference, within_bounds};
use crate::wild::{mostly, wild_f64, wild_len};

fn config() -> impl Strategy<Value = PlannerConfig> {
    (0usize..14, wild_f64(), wild_len()).prop_map(|(field, value, n)| {
        let mut c = PlannerConfig::default();
        match field {
            0 => c.horizon = n.min(40),
            1 => c.dt = value,
            2 => c.model.steer_max = value,
            3 => c.model.accel_min = value,
            4 => c.shape.half_width = value,
            5 => c.tracking_weight[0] = value,
            6 => c.scp.trust_init = value,
            7 => c.scp.max_iterations = n,
            8 => c.scp.solver_tolerance = value,
            9 => c.exact_obstacles = n,
            10 => c.half_planes_per_step = n,
            _ => {}
        }
        c
    })
}

/// An obstacle near the robot's path, with one field possibly wild and a possibly wrong length.
fn obstacle(h: usize) -> impl Strategy<Value = InflatedObstacle> {
    (
        mostly(-5.0, 5.0),
        mostly(-5.0, 5.0),
        mostly(0.5, 3.0),
        0usize..4,
        prop::bool::weighted(0.1),
    )
        .prop_map(move |(x, y, r, which, wrong_len)| {
            let mut o = InflatedObstacle::stationary(Vector2::new(8.0, 2.5), 2.0, h);
            match which {
                0 => o.centers[h / 2] = Vector2::new(x, y),
                1 => o.half_widths[0] = Vector2::new(x.abs(), y),
                2 => o.radius = r,
                _ => o
                    .centers
                    .iter_mut()
                    .for_each(|c| *c += Vector2::new(x, y).map(|v| v.clamp(-20.0, 20.0))),
            }
            if wrong_len {
                o.centers.pop();
            }
            o
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn plan_is_marked_and_finite_or_an_error(cfg in config(), x in mostly(-5.0, 5.0),
                                             v in mostly(-15.0, 25.0),
                                             obstacles in prop::collection::vec(obstacle(8), 0..3),
                                             bad_ref in mostly(-3.0, 3.0)) {
        let Ok(mut planner) = Planner::new(cfg) else { return Ok(()) };
        let state = RobotState::new(x, 2.0, 0.0, v);
        let mut r = reference(0.0, 0, cfg.horizon);
        if let Some(p) = r.get_mut(cfg.horizon / 2) {
            p.y = bad_ref;
        }
        for _ in 0..2 {
            if let Ok(plan) = planner.plan(&state, &r, &obstacles) {
                prop_assert_eq!(plan.states.len(), cfg.horizon);
                prop_assert!(plan.states.iter().all(RobotState::is_finite));
                prop_assert!(plan.inputs.iter().all(|u| u.is_finite()));
                prop_assert!(plan.clearance.iter().flatten().all(|c| !c.is_nan()));
                let m = cfg.model;
                prop_assert!(plan.inputs.iter().all(|u| m.input_within_bounds(u, 1e-9)));
                // A start outside the speed bounds is brought back at the largest rate.
                if (m.v_min..=m.v_max).contains(&v) {
                    prop_assert!(within_bounds(&cfg, &plan, 1e-6));
                }
                prop_assert!(dynamics_error(&cfg, &state, &plan) < 1e-6 * (1.0 + x.abs()));
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Issue 23: any number of people from 0 to 60 around the pedestrian robot, any K: a plan
    /// whose states are an exact roll-out, and a status that says whether it is safe.
    #[test]
    fn any_crowd_size_gives_a_marked_finite_plan(
        people in prop::collection::vec((mostly(-6.0, 6.0), -6.0f64..6.0, 0.0f64..7.0), 0..60),
        k in 1usize..8,
    ) {
        let cfg = PlannerConfig { exact_obstacles: k, ..PlannerConfig::pedestrian() };
        let times: Vec<f64> = cfg.step_times().collect();
        let state = RobotState::new(0.0, 0.0, 0.0, 1.0);
        let r: Vec<_> = times.iter().map(|t| Vector2::new(1.2 * t, 0.0)).collect();
        let obstacles: Vec<_> = people
            .iter()
            .map(|&(x, y, a)| InflatedObstacle {
                centers: times
                    .iter()
                    .map(|t| Vector2::new(x, y) + 1.3 * t * Vector2::new(a.cos(), a.sin()))
                    .collect(),
                half_widths: vec![Vector2::repeat(0.2); times.len()],
                radius: 0.3,
            })
            .collect();
        let mut planner = Planner::new(cfg).unwrap();
        for _ in 0..2 {
            match planner.plan(&state, &r, &obstacles) {
                Ok(plan) => {
                    prop_assert!(plan.states.iter().all(RobotState::is_finite));
                    prop_assert_eq!(plan.clearance.len(), obstacles.len());
                    prop_assert!(plan.clearance.iter().flatten().all(|c| !c.is_nan()));
                    prop_assert!(dynamics_error(&cfg, &state, &plan) < 1e-6);
                    if plan.ok() {
                        let (alpha_min, _) = cfg.risk.bounds();
                        prop_assert!(plan.min_clearance() >= alpha_min - 1e-3);
                    }
                }
                // Only a wild (non-finite) centre is bad input.
                Err(e) => prop_assert!(
                    people.iter().any(|p| !p.0.is_finite()),
                    "{}", e
                ),
            }
        }
    }
}
