//! The coarse route of `step_to_goal`: a pair of people standing too close to pass between,
//! across the straight way to the goal, is gone around.

use leapo_core::{
    planner::box_clearance,
    robot::RobotState,
    runtime::{Goal, NavigatorSettings},
};
use nalgebra::Vector2;

use super::known_motion_navigator;

/// Seconds to the goal (within 0.3 m) and the least clearance to the pair, the pedestrian robot
/// starting at rest at the origin facing the goal 6 m ahead, or `None` when it has not arrived
/// within 20 s.
fn past_a_pair(settings: NavigatorSettings) -> (Option<f64>, f64) {
    let planner = settings.planner;
    let pair = [Vector2::new(3.0, 0.4), Vector2::new(3.0, -0.4)];
    let mut nav = known_motion_navigator(settings, Vector2::zeros(), 0.01);
    let dt = nav.dt();
    let goal = Goal::new(Vector2::new(6.0, 0.0), 1.0);
    let mut state = RobotState::new(0.0, 0.0, 0.0, 0.0);
    let mut closest = f64::INFINITY;
    for k in 0..(20.0 / dt).round() as usize {
        let now = k as f64 * dt;
        if (state.position() - goal.position).norm() <= 0.3 {
            return (Some(now), closest);
        }
        let seen: Vec<_> = (0..2)
            .map(|id| leapo_core::runtime::TrackedObject {
                id,
                time: now,
                position: pair[id as usize],
                radius: 0.3,
            })
            .collect();
        let d = nav.step_to_goal(now, &state, &goal, &seen).unwrap();
        state = planner.model.step_rk4(&state, &d.input, dt, 4);
        for p in &pair {
            let gap = box_clearance(&planner.shape, &state, p, &Vector2::zeros(), 0.3);
            closest = closest.min(gap);
        }
    }
    (None, closest)
}

#[test]
fn a_pair_too_close_to_pass_between_is_gone_around() {
    let settings = NavigatorSettings::pedestrian(Default::default());
    assert!(settings.route.is_some(), "the pedestrian preset routes");
    let (arrived, closest) = past_a_pair(settings.clone());
    let time = arrived.expect("the routed robot reaches the goal");
    assert!(closest > 0.0, "it keeps clear of the pair ({closest} m)");
    // Without the route it waits in front of them.
    let (straight, _) = past_a_pair(NavigatorSettings {
        route: None,
        ..settings
    });
    assert!(
        straight.is_none_or(|t| t > time + 2.0),
        "{straight:?} against {time}"
    );
}
