//! A person standing on the robot's path, and one crossing it, are avoided by both presets.

use leapo_core::{
    planner::{PlannerConfig, box_clearance},
    robot::RobotState,
    runtime::{NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;

use super::known_motion_navigator;

/// A person: where it is at time 0, its velocity, its radius.
#[derive(Debug, Clone, Copy)]
struct Person {
    start: Vector2<f64>,
    velocity: Vector2<f64>,
    radius: f64,
}

impl Person {
    fn at(&self, t: f64) -> Vector2<f64> {
        self.start + self.velocity * t
    }
}

/// The smallest true clearance between the robot and `person` over `seconds`, the robot
/// following r_i = (speed (now + i τ), 0) with the navigator (its predictor knows the person's
/// velocity, with a standard deviation of 0.1 m per step, as a person's walk is predicted over
/// 0.8 s), and how far along x the robot got.
fn closest_approach(
    planner: PlannerConfig,
    speed: f64,
    person: Person,
    seconds: f64,
) -> (f64, f64) {
    let settings = NavigatorSettings {
        planner,
        ..NavigatorSettings::default()
    };
    let mut nav = known_motion_navigator(settings, person.velocity, 0.01);
    let (times, dt) = (nav.step_times(), nav.dt());
    let mut state = RobotState::new(0.0, 0.0, 0.0, speed);
    let mut closest = f64::INFINITY;
    for k in 0..(seconds / dt).round() as usize {
        let now = k as f64 * dt;
        let reference: Vec<Vector2<f64>> = times
            .iter()
            .map(|t| Vector2::new(speed * (now + t), 0.0))
            .collect();
        let seen = TrackedObject {
            id: 1,
            time: now,
            position: person.at(now),
            radius: person.radius,
        };
        let d = nav.step(now, &state, &reference, &[seen]).unwrap();
        state = planner.model.step_rk4(&state, &d.input, dt, 4);
        let gap = box_clearance(
            &planner.shape,
            &state,
            &person.at(now + dt),
            &Vector2::zeros(),
            person.radius,
        );
        closest = closest.min(gap);
    }
    (closest, state.x)
}

fn check(name: &str, planner: PlannerConfig, speed: f64, person: Person, seconds: f64) {
    let (closest, reached) = closest_approach(planner, speed, person, seconds);
    assert!(closest > 0.0, "{name}: closest clearance {closest} m");
    // It went past the person rather than stopping short.
    assert!(
        reached > person.start.x + 1.0,
        "{name}: reached only x = {reached}"
    );
}

#[test]
fn the_car_avoids_a_person_standing_on_its_path_and_one_crossing_it() {
    let car = PlannerConfig::default();
    let standing = Person {
        start: Vector2::new(20.0, 0.0),
        velocity: Vector2::zeros(),
        radius: 0.3,
    };
    check("car, standing", car, 6.0, standing, 6.0);
    // Walks across at 1.5 m/s and is on the path when the robot gets there (t ≈ 3.3 s).
    let crossing = Person {
        start: Vector2::new(20.0, -5.0),
        velocity: Vector2::new(0.0, 1.5),
        radius: 0.3,
    };
    check("car, crossing", car, 6.0, crossing, 6.0);
}

#[test]
fn the_pedestrian_robot_avoids_a_person_standing_on_its_path_and_one_crossing_it() {
    let robot = PlannerConfig::pedestrian();
    let standing = Person {
        start: Vector2::new(4.0, 0.0),
        velocity: Vector2::zeros(),
        radius: 0.3,
    };
    // 12 s for 5 m: with the default recovery settings (clearance cap 1 m, twice the preset's
    // desired clearance) the recovery mode takes over near the person and detours slowly.
    check("pedestrian, standing", robot, 1.2, standing, 12.0);
    // Walks across at 1 m/s and is on the path when the robot gets there (t ≈ 3.3 s).
    let crossing = Person {
        start: Vector2::new(4.0, -3.3),
        velocity: Vector2::new(0.0, 1.0),
        radius: 0.3,
    };
    check("pedestrian, crossing", robot, 1.2, crossing, 12.0);
}
