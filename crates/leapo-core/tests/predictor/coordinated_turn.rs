//! Tests of the coordinated-turn filter: circles and straight lines, growing boxes, bad input.

use leapo_core::predictor::{
    Calibration, CoordinatedTurnPredictor, CoordinatedTurnSettings, Predictor, PredictorError,
};
use nalgebra::Vector2;

use super::track;

/// Feeds the filter `observed` positions, set for noise-free data (the measured velocity is
/// trusted, the velocity follows the model exactly, and the turn rate may still move so that
/// the first linearisations are forgotten), and returns its worst miss over the horizon.
fn worst_miss(positions: &[Vector2<f64>], observed: usize) -> (f64, CoordinatedTurnPredictor) {
    let mut p = CoordinatedTurnPredictor::new(CoordinatedTurnSettings {
        calibration: Calibration::Model,
        velocity_noise: 1e-10,
        velocity_diffusion: 0.0,
        ..CoordinatedTurnSettings::default()
    })
    .unwrap();
    for (k, x) in positions.iter().take(observed).enumerate() {
        p.observe(0.1 * k as f64, *x).unwrap();
    }
    let prediction = p.predict().unwrap();
    let worst = (0..8)
        .map(|i| (prediction.mean()[i] - positions[observed + i]).norm())
        .fold(0.0, f64::max);
    (worst, p)
}

#[test]
fn a_noise_free_circle_is_predicted_to_rounding() {
    let w = std::f64::consts::FRAC_PI_4;
    let positions = track(
        |t| Vector2::new(5.0 * (w * t).cos(), 5.0 * (w * t).sin()),
        40,
    );
    let (worst, p) = worst_miss(&positions, 30);
    assert!(worst < 1e-9, "worst miss {worst} m");
    assert!((p.turn_rate().unwrap() - w).abs() < 1e-12);
}

#[test]
fn a_straight_line_is_predicted_exactly_with_no_turn() {
    let positions = track(|_| Vector2::new(3.0, -4.0), 30);
    let (worst, p) = worst_miss(&positions, 20);
    assert!(worst < 1e-9, "worst miss {worst} m");
    assert!(p.turn_rate().unwrap().abs() < 1e-12);
}

#[test]
fn boxes_grow_along_the_horizon_and_bad_input_is_rejected() {
    let mut p = CoordinatedTurnPredictor::new(CoordinatedTurnSettings::default()).unwrap();
    assert_eq!(p.predict().unwrap_err(), PredictorError::NoObservations);
    for k in 0..5 {
        p.observe(0.1 * k as f64, Vector2::new(k as f64 * 0.5, 0.0))
            .unwrap();
    }
    let prediction = p.predict().unwrap();
    for i in 1..8 {
        assert!(prediction.half_widths()[i].x > prediction.half_widths()[i - 1].x);
    }
    assert!(matches!(
        p.observe(0.4, Vector2::new(9.0, 0.0)),
        Err(PredictorError::NonIncreasingTime { .. })
    ));
    assert!(matches!(
        p.observe(0.5, Vector2::new(f64::NAN, 0.0)),
        Err(PredictorError::NonFinitePosition { .. })
    ));
    assert_eq!(p.n_observations(), 5);
    p.reset();
    assert_eq!(p.n_observations(), 0);
    assert!(p.turn_rate().is_none());
    let bad = CoordinatedTurnSettings {
        velocity_diffusion: -1.0,
        ..CoordinatedTurnSettings::default()
    };
    match CoordinatedTurnPredictor::new(bad) {
        Err(PredictorError::InvalidSetting(s)) => {
            assert_eq!(
                (s.field.as_str(), s.value.as_str()),
                ("velocity_diffusion", "-1")
            );
        }
        other => panic!("{other:?}"),
    }
}
