//! Property tests: every plan satisfies the dynamics and the bounds.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig},
    robot::RobotState,
};

use nalgebra::Vector2;
use proptest::prelude::*;

use super::{dynamics_error, within_bounds};

/// An obstacle moving at constant velocity with a box growing over the horizon.
fn obstacle(h: usize, p: (f64, f64), v: (f64, f64), grow: f64, radius: f64) -> InflatedObstacle {
    InflatedObstacle {
        centers: (1..=h)
            .map(|i| Vector2::new(p.0 + 0.1 * v.0 * i as f64, p.1 + 0.1 * v.1 * i as f64))
            .collect(),
        half_widths: (1..=h).map(|i| Vector2::repeat(grow * i as f64)).collect(),
        radius,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]
    #[test]
    fn plan_satisfies_dynamics_and_bounds(
        x in -5.0f64..5.0,
        y in -5.0f64..5.0,
        theta in -3.1f64..3.1,
        v in -3.0f64..14.0,
        ref_heading in -0.5f64..0.5,
        ref_speed in 0.0f64..10.0,
        n_obs in 0usize..=2,
        obs_data in proptest::collection::vec(
            ((-10.0f64..20.0, -10.0f64..10.0), (-6.0f64..6.0, -6.0f64..6.0), 0.0f64..0.08, 0.5f64..2.5),
            2,
        ),
        periods in 1usize..4,
    ) {
        let cfg = PlannerConfig::default();
        let h = cfg.horizon;
        let mut planner = Planner::new(cfg).unwrap();
        let mut s = RobotState::new(x, y, theta, v);
        for k in 0..periods {
            let dir = Vector2::new((theta + ref_heading).cos(), (theta + ref_heading).sin());
            let reference: Vec<Vector2<f64>> = (1..=h)
                .map(|i| Vector2::new(x, y) + dir * (ref_speed * 0.1 * (k + i) as f64))
                .collect();
            let obs: Vec<InflatedObstacle> = obs_data[..n_obs]
                .iter()
                .map(|&(p, vel, grow, r)| {
                    let p = (p.0 + 0.1 * vel.0 * k as f64, p.1 + 0.1 * vel.1 * k as f64);
                    obstacle(h, p, vel, grow, r)
                })
                .collect();
            let plan = planner.plan(&s, &reference, &obs).unwrap();
            prop_assert_eq!(plan.states.len(), h);
            prop_assert_eq!(plan.inputs.len(), h);
            prop_assert!(dynamics_error(&cfg, &s, &plan) < 1e-6, "dynamics {:?}", plan.status);
            prop_assert!(within_bounds(&cfg, &plan, 1e-9), "bounds {:?}", plan.inputs);
            prop_assert_eq!(plan.clearance.len(), n_obs);
            prop_assert!(plan.cost.is_finite());
            s = plan.states[0];
        }
    }
}
