//! The navigator on a plan grid with coarse steps: predictions at every period up to the
//! plan's end, boxes and references at the plan's steps.

use leapo_core::{
    Error,
    planner::{PlannerConfig, PlannerError},
    robot::RobotState,
    runtime::{CoarseBoxes, Navigator, NavigatorSettings, RuntimeError},
};
use nalgebra::Vector2;

use super::{Line, VELOCITY, object};

/// The car looking 2 s ahead: 8 steps of 0.1 s, then 6 of 0.2 s (20 periods).
fn settings() -> NavigatorSettings {
    NavigatorSettings {
        planner: PlannerConfig {
            coarse_steps: 6,
            coarse_stride: 2,
            ..PlannerConfig::default()
        },
        ..NavigatorSettings::default()
    }
}

fn line_navigator(horizon: usize) -> Navigator<Line> {
    Navigator::with_predictors(
        settings(),
        Box::new(move |_| {
            Ok(Box::new(Line {
                horizon,
                ..Line::new(VELOCITY, false)
            }))
        }),
    )
    .unwrap()
}

/// 6 m/s along y = 2 at the navigator's step times.
fn reference<P: ?Sized + leapo_core::predictor::Predictor>(
    nav: &Navigator<P>,
    now: f64,
) -> Vec<Vector2<f64>> {
    nav.step_times()
        .iter()
        .map(|t| Vector2::new(6.0 * (now + t), 2.0))
        .collect()
}

#[test]
fn the_boxes_are_the_prediction_at_the_plan_steps() {
    let mut nav = line_navigator(20);
    assert_eq!((nav.horizon(), nav.steps()), (8, 14));
    let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let seen = object(0, 0.0);
    let d = nav
        .step(0.0, &state, &reference(&nav, 0.0), &[seen])
        .unwrap();
    assert_eq!(d.plan.states.len(), 14);
    let boxes = &d.obstacles[0].1;
    assert_eq!(boxes.centers.len(), 14);
    for (i, (c, t)) in boxes.centers.iter().zip(nav.step_times()).enumerate() {
        let expected = seen.position + VELOCITY * t;
        assert!(
            (c - expected).norm() < 1e-9,
            "step {}: {c} vs {expected}",
            i + 1
        );
    }
}

#[test]
fn a_reference_or_a_predictor_off_the_grid_is_an_error() {
    let mut nav = line_navigator(20);
    let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
    let fine_only: Vec<_> = (1..=8).map(|i| Vector2::new(0.6 * i as f64, 2.0)).collect();
    let e = nav.step(0.0, &state, &fine_only, &[]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Planner(PlannerError::ReferenceLength {
                expected: 14,
                got: 8
            })
        ),
        "{e:?}"
    );
    // A predictor of the fine steps only cannot fill the coarse ones.
    let mut short = line_navigator(8);
    let e = short
        .step(0.0, &state, &reference(&short, 0.0), &[object(0, 0.0)])
        .unwrap_err();
    assert!(
        matches!(
            e,
            Error::Runtime(RuntimeError::PredictorHorizon {
                expected: 20,
                got: 8,
                ..
            })
        ),
        "{e:?}"
    );
}

#[test]
fn the_catalogue_predicts_every_period_to_the_plan_end_and_the_coarse_boxes_are_held() {
    assert_eq!(settings().track_predictor().build().unwrap().horizon(), 20);
    let widths = |coarse: CoarseBoxes| {
        let mut nav = Navigator::new(NavigatorSettings {
            coarse_boxes: coarse,
            ..settings()
        })
        .unwrap();
        let state = RobotState::new(0.0, 2.0, 0.0, 6.0);
        let mut last = Vec::new();
        for k in 0..10 {
            let now = k as f64 * 0.1;
            let d = nav
                .step(now, &state, &reference(&nav, now), &[object(0, now)])
                .unwrap();
            assert_eq!(d.obstacles[0].1.centers.len(), 14);
            last = d.obstacles[0].1.half_widths.clone();
        }
        last
    };
    let held = widths(CoarseBoxes::Held);
    assert!(held[8..].iter().all(|w| *w == held[7]), "{held:?}");
    let predicted = widths(CoarseBoxes::Predicted);
    assert_eq!(predicted[..8], held[..8]);
    // The prediction's boxes grow with time ahead; held ones stop at step H's.
    assert!(
        predicted[13].x > held[13].x && predicted[13].y > held[13].y,
        "{predicted:?}"
    );
}
