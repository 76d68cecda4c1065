//! Tests of the navigator: tracks come and go, late observations, skipped periods, failed models.

use leapo_core::{
    planner::Planner,
    predictor::{Predictor, PredictorError},
    robot::RobotState,
    runtime::{InputSource, Navigator, NavigatorSettings, TrackedObject},
};
use nalgebra::Vector2;

use super::{VELOCITY, line_navigator, object, reference, timeless};

fn start() -> RobotState {
    RobotState::new(0.0, 2.0, 0.0, 6.0)
}

/// Track churn: a new id starts a track, a missing one is kept (its prediction re-timed) until
/// `forget_after` has passed, then dropped, and the id seen again starts afresh.
#[test]
fn tracks_appear_vanish_are_forgotten_and_come_back_fresh() {
    let settings = NavigatorSettings {
        forget_after: 0.25,
        ..NavigatorSettings::default()
    };
    let mut nav = line_navigator(settings, None);
    let state = start();
    let step = |nav: &mut Navigator<super::Line>, k: usize, ids: &[u64]| {
        let now = 0.1 * k as f64;
        let objects: Vec<TrackedObject> = ids.iter().map(|&id| object(id, now)).collect();
        nav.step(now, &state, &reference(now, 8, 0.1), &objects)
            .unwrap()
    };
    step(&mut nav, 0, &[1]);
    assert_eq!(nav.tracked_ids(), vec![1]);
    let d = step(&mut nav, 1, &[1, 7]);
    assert_eq!(nav.tracked_ids(), vec![1, 7]);
    assert_eq!(
        d.obstacles.iter().map(|o| o.0).collect::<Vec<_>>(),
        vec![1, 7]
    );
    assert_eq!(nav.predictor(1).unwrap().n_observations(), 2);
    // 7 vanishes: kept while unseen for up to 0.25 s, re-timed along its line.
    for k in 2..=3 {
        let d = step(&mut nav, k, &[1]);
        assert_eq!(nav.tracked_ids(), vec![1, 7], "step {k}");
        let (_, seven) = &d.obstacles[1];
        let expected = object(7, 0.1).position + VELOCITY * (0.1 * k as f64 + 0.1 - 0.1);
        assert!((seven.centers[0] - expected).norm() < 1e-9, "step {k}");
    }
    // 0.3 s after its last observation it is gone.
    let d = step(&mut nav, 4, &[1]);
    assert_eq!(nav.tracked_ids(), vec![1]);
    assert_eq!(d.obstacles.len(), 1);
    // Back: a fresh track, whose predictor has seen one observation.
    step(&mut nav, 5, &[1, 7]);
    assert_eq!(nav.tracked_ids(), vec![1, 7]);
    assert_eq!(nav.predictor(7).unwrap().n_observations(), 1);
    assert_eq!(nav.predictor(1).unwrap().n_observations(), 6);
    // With no call in between, a track seen again after more than forget_after restarts too.
    step(&mut nav, 6, &[7]);
    assert_eq!(nav.predictor(7).unwrap().n_observations(), 2);
    step(&mut nav, 9, &[1, 7]);
    assert_eq!(nav.predictor(1).unwrap().n_observations(), 1);
    assert_eq!(nav.predictor(7).unwrap().n_observations(), 1);
    nav.reset();
    assert!(nav.tracked_ids().is_empty());
}

/// Observations stamped off the τ grid and late are re-timed to now + iτ: for an object on a
/// line, the boxes' centres are where it is at those times, not iτ after the observation.
#[test]
fn late_and_off_grid_observations_are_re_timed_to_now() {
    let mut nav = line_navigator(NavigatorSettings::default(), None);
    let state = start();
    for (now, seen) in [(0.0, -0.013), (0.1, 0.071), (0.2, 0.137), (0.3, 0.137)] {
        let o = object(3, seen);
        let d = nav
            .step(now, &state, &reference(now, 8, 0.1), &[o])
            .unwrap();
        let (id, boxes) = &d.obstacles[0];
        assert_eq!(*id, 3);
        for (i, c) in boxes.centers.iter().enumerate() {
            let truth = o.position + VELOCITY * (now + (i + 1) as f64 * 0.1 - seen);
            assert!(
                (c - truth).norm() < 1e-9,
                "now {now}, step {}: {c} vs {truth}",
                i + 1
            );
        }
        // The model's own prediction is for iτ after the observation; the boxes only grow
        // when re-timed later.
        let model = nav.prediction(3).unwrap().unwrap();
        assert_eq!(model.times()[0], seen + 0.1);
        for (d, m) in boxes.half_widths.iter().zip(model.half_widths()) {
            assert!(d.x >= m.x - 1e-12 && d.y >= m.y - 1e-12);
        }
    }
}

/// A skipped period: the warm start is shifted by the two periods that elapsed, as a planner
/// given the same calls with `plan_after(2, ..)` does (and not as one shifted by one).
#[test]
fn a_skipped_period_shifts_the_warm_start_by_two() {
    let settings = NavigatorSettings::default();
    let mut nav = line_navigator(settings.clone(), None);
    let mut elapsed = Planner::new(settings.planner).unwrap();
    let mut one_step = Planner::new(settings.planner).unwrap();
    let state = |k: usize| RobotState::new(0.6 * k as f64, 2.0 + 0.05 * k as f64, 0.02, 6.0);
    for (k, periods) in [(0, 1), (1, 1), (2, 1), (4, 2)] {
        let now = 0.1 * k as f64;
        let r = reference(now, 8, 0.1);
        let d = nav.step(now, &state(k), &r, &[object(0, now)]).unwrap();
        assert_eq!(d.source, InputSource::Plan);
        let boxes: Vec<_> = d.obstacles.iter().map(|o| o.1.clone()).collect();
        let mut right = elapsed.plan_after(periods, &state(k), &r, &boxes).unwrap();
        let mut wrong = one_step.plan(&state(k), &r, &boxes).unwrap();
        right.solve_time = Default::default();
        wrong.solve_time = Default::default();
        let plan = timeless(d).plan;
        assert_eq!(plan, right, "period {k}");
        if k == 4 {
            assert_ne!(plan, wrong);
        }
    }
}

/// A forced model failure of one of two tracks is not an error of the step: that track is
/// avoided as a constant-velocity box that grows by `fallback_spread` per second, the other
/// keeps its model, and the decision says which failed.
#[test]
fn a_failed_model_gets_a_constant_velocity_box_and_is_reported() {
    let settings = NavigatorSettings::default();
    let spread = settings.fallback_spread;
    let mut nav = line_navigator(settings, Some(2));
    let state = start();
    for k in 0..3 {
        let now = 0.1 * k as f64;
        let objects = [object(1, now), object(2, now)];
        let d = nav
            .step(now, &state, &reference(now, 8, 0.1), &objects)
            .unwrap();
        assert_eq!(d.predictor_failures.len(), 1);
        assert_eq!(d.predictor_failures[0].0, 2);
        assert!(matches!(d.predictor_failures[0].1, PredictorError::Gp(_)));
        let (_, good) = &d.obstacles[0];
        let (_, failed) = &d.obstacles[1];
        let model = nav.prediction(1).unwrap().unwrap();
        assert_eq!(good.centers, model.mean());
        // Velocity from the last two observations (none at the first: it stays put).
        let v = if k == 0 { Vector2::zeros() } else { VELOCITY };
        for (i, (c, w)) in failed.centers.iter().zip(&failed.half_widths).enumerate() {
            let ahead = (i + 1) as f64 * 0.1;
            assert!((c - (objects[1].position + v * ahead)).norm() < 1e-9);
            assert!((w - Vector2::repeat(spread * ahead)).norm() < 1e-12);
        }
        assert!(nav.prediction(2).unwrap().is_err());
    }
}

/// The default navigator (LEAP-O's predictor) runs a pedestrian crossing without error, every
/// box finite and of the horizon's length.
#[test]
fn the_default_navigator_runs_a_crossing() {
    let mut nav = Navigator::new(NavigatorSettings::default()).unwrap();
    let (h, dt) = (nav.horizon(), nav.dt());
    let mut state = start();
    let settings = nav.settings().clone();
    for k in 0..30 {
        let now = k as f64 * dt;
        let objects = [TrackedObject {
            id: 5,
            time: now,
            position: Vector2::new(14.0, -4.0 + 2.0 * now),
            radius: 0.5,
        }];
        let d = nav
            .step(now, &state, &reference(now, h, dt), &objects)
            .unwrap();
        assert!(d.predictor_failures.is_empty());
        let boxes = &d.obstacles[0].1;
        assert_eq!(boxes.centers.len(), h);
        assert!(
            boxes
                .centers
                .iter()
                .all(|c| c.iter().all(|x| x.is_finite()))
        );
        state = settings.planner.model.step_euler(&state, &d.input, dt);
    }
}
