//! Passive safety: when no plan avoids contact, brake to rest as fast as the limits allow.

use leapo_core::{
    robot::RobotState,
    runtime::{Navigator, NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;

use super::Line;

/// A navigator whose objects stand still.
fn still_navigator(settings: NavigatorSettings) -> Navigator<Line> {
    Navigator::with_predictors(
        settings,
        Box::new(|_| Ok(Box::new(Line::new(Vector2::zeros(), false)))),
    )
    .unwrap()
}

/// A standing object of radius `radius` at (`x`, 2), seen just now.
fn standing(x: f64, radius: f64) -> TrackedObject {
    TrackedObject {
        id: 1,
        time: 0.0,
        position: Vector2::new(x, 2.0),
        radius,
    }
}

fn reference() -> Vec<Vector2<f64>> {
    (1..=8).map(|i| Vector2::new(0.6 * i as f64, 2.0)).collect()
}

#[test]
fn an_unavoidable_contact_brakes_at_the_largest_rate() {
    let settings = NavigatorSettings::default();
    let accel_min = settings.planner.model.accel_min;
    let mut nav = still_navigator(settings);
    // At 6 m/s the car needs 9 m to stop; a 6 m wide obstacle 5 m ahead cannot be passed.
    let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let d = nav
        .step(0.0, &state, &reference(), &[standing(5.0, 3.0)])
        .unwrap();
    assert!(d.passive_safety, "{:?} {:?}", d.source, d.plan.status);
    assert_eq!(d.input.accel, accel_min);
}

#[test]
fn a_clear_road_or_passive_safety_off_leaves_the_input_alone() {
    let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let mut nav = still_navigator(NavigatorSettings::default());
    let d = nav
        .step(0.0, &state, &reference(), &[standing(60.0, 1.0)])
        .unwrap();
    assert!(!d.passive_safety);
    assert!(d.input.accel > -1.0, "{:?}", d.input);
    let off = NavigatorSettings {
        passive_safety: false,
        ..NavigatorSettings::default()
    };
    let mut nav = still_navigator(off);
    let d = nav
        .step(0.0, &state, &reference(), &[standing(5.0, 3.0)])
        .unwrap();
    assert!(!d.passive_safety);
}

#[test]
fn braking_to_rest_stops_at_rest_and_does_not_reverse() {
    let mut nav = still_navigator(NavigatorSettings::default());
    // Nearly at rest, facing an obstacle it already touches: one period's braking reaches 0.
    let state = RobotState::new(0.0, 2.0, 0.0, 0.05);
    let d = nav
        .step(0.0, &state, &reference(), &[standing(2.0, 1.0)])
        .unwrap();
    assert!(d.passive_safety, "{:?} {:?}", d.source, d.plan.status);
    assert!((d.input.accel + 0.5).abs() < 1e-12, "{:?}", d.input);
}
