use leapo_core::predictor::{
    LinearDynamics, LinearDynamicsSettings, MeanFunction, MeanSource, ObstaclePredictor, Predictor,
    PredictorError, PredictorSettings,
};
use nalgebra::Vector2;

use super::track;

const W: f64 = std::f64::consts::FRAC_PI_4;

/// The paper's circle (scenario 1) and sine (scenario 2) velocities, noise-free.
fn circle_velocity(t: f64) -> Vector2<f64> {
    Vector2::new(5.0 * (W * t).cos(), 5.0 * (W * t).sin())
}

fn sine_velocity(t: f64) -> Vector2<f64> {
    Vector2::new(-5.0, 5.0 * (W * t).sin())
}

#[test]
fn with_a_weak_prior_it_recovers_a_rotation_and_an_oscillation_exactly() {
    let settings = LinearDynamicsSettings {
        ridge: 1e-9,
        ..LinearDynamicsSettings::default()
    };
    for velocity in [circle_velocity as fn(f64) -> Vector2<f64>, sine_velocity] {
        let v: Vec<_> = (0..30).map(|k| velocity(0.1 * k as f64)).collect();
        let mut model = LinearDynamics::new(settings).unwrap();
        model.fit(&v).unwrap();
        let mut future = Vec::new();
        model.rollout_into(&v, 8, &mut future);
        for (i, f) in future.iter().enumerate() {
            let truth = velocity(0.1 * (30 + i) as f64);
            assert!((f - truth).norm() < 1e-4, "step {i}: {f:?} vs {truth:?}");
        }
    }
}

#[test]
fn an_order_one_fit_of_a_turn_is_the_rotation() {
    let settings = LinearDynamicsSettings {
        order: 1,
        ridge: 1e-9,
        ..LinearDynamicsSettings::default()
    };
    let v: Vec<_> = (0..20).map(|k| circle_velocity(0.1 * k as f64)).collect();
    let mut model = LinearDynamics::new(settings).unwrap();
    model.fit(&v).unwrap();
    // Δv_{k+1} = (R(ωτ) − I) v_k.
    let g = model.gain(0).unwrap();
    let (s, c) = (W * 0.1).sin_cos();
    let generator = [[c - 1.0, -s], [s, c - 1.0]];
    for i in 0..2 {
        for j in 0..2 {
            assert!((g[i][j] - generator[i][j]).abs() < 1e-6, "{g:?}");
        }
    }
    assert!(model.gain(1).is_none());
    assert_eq!(model.offset(), Vector2::zeros());
}

#[test]
fn before_any_fit_and_after_reset_it_is_constant_velocity() {
    let mut model = LinearDynamics::new(LinearDynamicsSettings::default()).unwrap();
    let v = vec![Vector2::new(1.0, 2.0), Vector2::new(1.5, 2.5)];
    let mut future = Vec::new();
    model.rollout_into(&v, 3, &mut future);
    assert_eq!(future, vec![v[1]; 3]);
    let turning: Vec<_> = (0..20).map(|k| circle_velocity(0.1 * k as f64)).collect();
    model.fit(&turning).unwrap();
    assert_ne!(model.gain(0), Some([[0.0; 2]; 2]));
    model.reset();
    assert_eq!(model.gain(0), Some([[0.0; 2]; 2]));
    assert_eq!(model.gain(1), Some([[0.0; 2]; 2]));
}

#[test]
fn bad_settings_and_input_are_typed_errors() {
    for (settings, field) in [
        (
            LinearDynamicsSettings {
                order: 0,
                ..LinearDynamicsSettings::default()
            },
            "order",
        ),
        (
            LinearDynamicsSettings {
                ridge: 0.0,
                ..LinearDynamicsSettings::default()
            },
            "ridge",
        ),
        (
            LinearDynamicsSettings {
                min_speed: f64::NAN,
                ..LinearDynamicsSettings::default()
            },
            "min_speed",
        ),
    ] {
        match LinearDynamics::new(settings) {
            Err(PredictorError::InvalidSetting(s)) => assert_eq!(s.field, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    let mut model = LinearDynamics::new(LinearDynamicsSettings::default()).unwrap();
    let bad = [Vector2::new(1.0, 1.0), Vector2::new(f64::INFINITY, 0.0)];
    assert!(matches!(
        model.fit(&bad),
        Err(PredictorError::NonFinitePosition { .. })
    ));
    assert_eq!(model.gain(0), Some([[0.0; 2]; 2]));
}

/// The predictor with the learned mean (default settings: its ridge prior is set for noisy data),
/// fed 3 s of the noise-free circle or sine, predicts the next 0.8 s to within centimetres (the
/// prior towards constant velocity costs most on the sine: 6.6 cm).
#[test]
fn the_learned_mean_predicts_a_noise_free_circle_and_sine_after_three_seconds() {
    for velocity in [circle_velocity as fn(f64) -> Vector2<f64>, sine_velocity] {
        let positions = track(velocity, 40);
        let rmse = |mean: MeanFunction| -> f64 {
            let mut p = ObstaclePredictor::new(PredictorSettings {
                mean,
                ..PredictorSettings::default()
            })
            .unwrap();
            for (k, x) in positions.iter().take(31).enumerate() {
                p.observe(0.1 * k as f64, *x).unwrap();
            }
            if mean == MeanFunction::LinearDynamics {
                assert_eq!(p.stats().unwrap().mean_source, MeanSource::LinearDynamics);
            }
            let prediction = p.predict().unwrap();
            let sum: f64 = (0..8)
                .map(|i| (prediction.mean()[i] - positions[31 + i]).norm_squared())
                .sum();
            (sum / 8.0).sqrt()
        };
        let learned = rmse(MeanFunction::LinearDynamics);
        assert!(learned < 0.08, "learned mean RMSE {learned} m");
    }
}
