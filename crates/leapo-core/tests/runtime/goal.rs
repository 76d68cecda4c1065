//! Goals: a bad goal is an error naming its field; a path is followed through its way points.

use leapo_core::{
    Error,
    planner::PlannerConfig,
    robot::RobotState,
    runtime::{Goal, Navigator, NavigatorSettings, RuntimeError},
};
use nalgebra::Vector2;

use super::reanchored;

#[test]
fn a_bad_goal_names_its_field_and_changes_nothing() {
    let mut nav = Navigator::new(NavigatorSettings::default()).unwrap();
    let state = RobotState::new(0.0, 0.0, 0.0, 0.0);
    let fine = Vector2::new(10.0, 0.0);
    let cases = [
        (Goal::new(fine, 0.0), "speed"),
        (Goal::new(fine, f64::NAN), "speed"),
        (
            Goal::new(Vector2::new(f64::INFINITY, 0.0), 1.0),
            "position.x",
        ),
        (
            Goal {
                path: vec![Vector2::new(1.0, 1.0), Vector2::new(2.0, f64::NAN)],
                ..Goal::new(fine, 1.0)
            },
            "path[1].y",
        ),
    ];
    for (goal, field) in cases {
        match nav.step_to_goal(0.0, &state, &goal, &[]) {
            Err(Error::Runtime(RuntimeError::InvalidGoal { what, .. })) => assert_eq!(what, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    // Nothing changed: the first valid call is the first period.
    assert!(
        nav.step_to_goal(0.0, &state, &Goal::new(fine, 1.0), &[])
            .is_ok()
    );
}

#[test]
fn a_path_is_followed_through_its_way_points_to_the_goal() {
    let planner = PlannerConfig::pedestrian();
    let settings = NavigatorSettings {
        planner,
        ..NavigatorSettings::default()
    };
    let mut nav = Navigator::new(settings).unwrap();
    let dt = nav.dt();
    // An L: 5 m along x, then 5 m up.
    let goal = Goal {
        path: vec![Vector2::new(0.0, 0.0), Vector2::new(5.0, 0.0)],
        ..Goal::new(Vector2::new(5.0, 5.0), 1.0)
    };
    let mut state = RobotState::new(0.0, 0.0, 0.0, 0.0);
    let mut closest_to_corner = f64::INFINITY;
    for k in 0..200 {
        let d = nav.step_to_goal(k as f64 * dt, &state, &goal, &[]).unwrap();
        state = planner.model.step_euler(&state, &d.input, dt);
        closest_to_corner =
            closest_to_corner.min((state.position() - Vector2::new(5.0, 0.0)).norm());
    }
    assert!(closest_to_corner < 0.5, "{closest_to_corner}");
    assert!((state.position() - goal.position).norm() < 0.3, "{state:?}");
}

/// The pedestrian robot at rest beside its goal, or just past it: the tracking cost's pull
/// fades near the goal, so without the cost-to-go's pull it stays where it stopped.
#[test]
fn a_robot_at_rest_beside_its_goal_reaches_it() {
    let planner = PlannerConfig::pedestrian();
    let settings = NavigatorSettings {
        planner,
        ..NavigatorSettings::default()
    };
    let goal = Goal::new(Vector2::new(0.0, 4.0), 1.0);
    // (x, y, heading): beside the goal, just past it and just short of it, as a robot that gave way
    // to people near its goal stops.
    let starts = [
        (0.32, 4.05, std::f64::consts::FRAC_PI_2),
        (-0.45, 4.0, std::f64::consts::FRAC_PI_2),
        (0.4, 3.9, 1.7),
        (-0.3, 3.7, std::f64::consts::FRAC_PI_2),
    ];
    for (as_reference, (x, y, heading)) in [false, true]
        .into_iter()
        .flat_map(|r| starts.map(|s| (r, s)))
    {
        let mut nav = Navigator::new(settings.clone()).unwrap();
        let dt = nav.dt();
        let times = nav.step_times();
        let mut state = RobotState::new(x, y, heading, 0.0);
        let mut closest = f64::INFINITY;
        for k in 0..100 {
            let t = k as f64 * dt;
            let d = if as_reference {
                let reference = reanchored(state.position(), goal.position, goal.speed, &times);
                nav.step(t, &state, &reference, &[]).unwrap()
            } else {
                nav.step_to_goal(t, &state, &goal, &[]).unwrap()
            };
            state = planner.model.step_euler(&state, &d.input, dt);
            closest = closest.min((state.position() - goal.position).norm());
        }
        assert!(
            closest < 0.15,
            "from ({x}, {y}, {heading}), reference form {as_reference}: {closest}"
        );
    }
}
