//! Starting from rest at any heading: the robot parked facing anywhere reaches a goal 20 m away,
//! given the goal or the re-anchored reference towards it.

use leapo_core::{
    planner::PlannerConfig,
    robot::RobotState,
    runtime::{Goal, Navigator, NavigatorSettings},
};
use nalgebra::Vector2;

use super::reanchored;

const GOAL: Vector2<f64> = Vector2::new(20.0, 0.0);
const SPEED: f64 = 3.0;
/// Within this of the goal counts as there \[m\].
const THERE: f64 = 0.5;

/// How the robot is told where to go.
#[derive(Debug, Clone, Copy)]
enum Form {
    Goal,
    /// r_i = the robot's position + min(i τ v, d) towards the goal, re-anchored every period.
    Reference,
}

/// Seconds until the robot, at rest at the origin facing `heading_deg`, is within [`THERE`] of
/// the goal (the navigator's input applied with the planner's own model), or `None` within
/// `limit` seconds.
fn time_to_goal(planner: PlannerConfig, form: Form, heading_deg: f64, limit: f64) -> Option<f64> {
    let settings = NavigatorSettings {
        planner,
        ..NavigatorSettings::default()
    };
    let mut nav = Navigator::new(settings).unwrap();
    let (times, dt) = (nav.step_times(), nav.dt());
    let model = planner.model;
    let mut state = RobotState::new(0.0, 0.0, heading_deg.to_radians(), 0.0);
    let goal = Goal::new(GOAL, SPEED);
    let steps = (limit / dt).ceil() as usize;
    for k in 0..steps {
        if (state.position() - GOAL).norm() <= THERE {
            return Some(k as f64 * dt);
        }
        let now = k as f64 * dt;
        let decision = match form {
            Form::Goal => nav.step_to_goal(now, &state, &goal, &[]),
            Form::Reference => {
                let reference = reanchored(state.position(), GOAL, SPEED, &times);
                nav.step(now, &state, &reference, &[])
            }
        }
        .unwrap();
        state = model.step_euler(&state, &decision.input, dt);
    }
    None
}

fn check_all_headings(name: &str, planner: PlannerConfig) {
    for form in [Form::Goal, Form::Reference] {
        let straight = time_to_goal(planner, form, 0.0, 60.0)
            .unwrap_or_else(|| panic!("{name} {form:?}: not there from heading 0"));
        let limit = 1.5 * straight + 4.0;
        let mut times = Vec::new();
        for k in 0..24 {
            let heading = 15.0 * f64::from(k);
            let t = time_to_goal(planner, form, heading, limit + 1.0);
            times.push((heading, t));
        }
        eprintln!("start_from_rest {name} {form:?} limit {limit:.1} s: {times:?}");
        for (heading, t) in times {
            assert!(
                t.is_some_and(|t| t <= limit),
                "{name} {form:?} from {heading} deg: {t:?} s, limit {limit:.1} s"
            );
        }
    }
}

#[test]
fn car_reaches_goal_from_any_heading() {
    check_all_headings("car", PlannerConfig::default());
}

#[test]
fn pedestrian_reaches_goal_from_any_heading() {
    check_all_headings("pedestrian", PlannerConfig::pedestrian());
}
