//! Tests of the constant-velocity predictor: extrapolation, variance from its misses, bad settings.

use leapo_core::predictor::{ConstantVelocityPredictor, ConstantVelocitySettings, Predictor};
use nalgebra::Vector2;

#[test]
fn extrapolates_the_last_displacement() {
    let mut p = ConstantVelocityPredictor::new(ConstantVelocitySettings::default()).unwrap();
    p.observe(0.0, Vector2::new(1.0, 1.0)).unwrap();
    p.observe(0.1, Vector2::new(1.5, 0.8)).unwrap();
    let pred = p.predict().unwrap();
    assert!((pred.mean()[0] - Vector2::new(2.0, 0.6)).norm() < 1e-12);
    assert!((pred.mean()[7] - Vector2::new(5.5, -0.8)).norm() < 1e-12);
}

#[test]
fn variance_is_learned_from_its_own_misses() {
    // Constant acceleration a along x: the i-step miss is exactly a τ² i (i + 1) / 2 every time.
    let (a, dt) = (2.0, 0.1);
    // A short memory, so the misses of the first prediction (no velocity yet) are forgotten.
    let mut p = ConstantVelocityPredictor::new(ConstantVelocitySettings {
        error_window: 10,
        min_std: 0.0,
        ..Default::default()
    })
    .unwrap();
    let before = {
        p.observe(0.0, Vector2::zeros()).unwrap();
        p.predict().unwrap().variance()[0].x
    };
    for k in 1..40 {
        let t = k as f64 * dt;
        p.observe(t, Vector2::new(0.5 * a * t * t, 0.0)).unwrap();
    }
    let pred = p.predict().unwrap();
    for i in 1..=8 {
        let miss = 0.5 * a * dt * dt * (i * (i + 1)) as f64;
        assert!(
            (pred.variance()[i - 1].x - miss * miss).abs() < 1e-9,
            "step {i}: {}",
            pred.variance()[i - 1].x
        );
        assert!(pred.variance()[i - 1].y.abs() < 1e-18);
    }
    // Before any miss it uses the prior, (2 m/s · τ)² at step 1.
    assert!((before - 0.04).abs() < 1e-12);
}

#[test]
fn a_standing_target_keeps_a_minimum_box() {
    let mut p = ConstantVelocityPredictor::new(ConstantVelocitySettings::default()).unwrap();
    for k in 0..30 {
        p.observe(0.1 * k as f64, Vector2::new(1.0, 1.0)).unwrap();
    }
    let pred = p.predict().unwrap();
    for i in 1..=8 {
        let floor = (0.01 * i as f64).powi(2);
        assert!((pred.variance()[i - 1].x - floor).abs() < 1e-15, "step {i}");
        assert!(pred.half_widths()[i - 1].y > 0.0);
    }
}

#[test]
fn bad_settings_are_named() {
    let err = ConstantVelocityPredictor::new(ConstantVelocitySettings {
        velocity_window: 0,
        ..Default::default()
    })
    .unwrap_err();
    assert!(err.to_string().contains("velocity_window"), "{err}");
}
