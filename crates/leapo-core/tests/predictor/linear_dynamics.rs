//! Tests of the learned linear dynamics: rotations and oscillations recovered, symmetries.

use leapo_core::gp::GpSettings;
use leapo_core::predictor::{
    LinearDynamics, LinearDynamicsSettings, MeanFunction, MeanSource, ObstaclePredictor, Predictor,
    PredictorError, PredictorSettings, Symmetry, rotation_and_general_dynamics,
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

/// Noise variance given for noise-free data: the filter then follows the data.
const EXACT: f64 = 1e-8;

/// A weak prior and enough EM iterations for the fit to converge on clean data.
fn converging(order: usize) -> LinearDynamicsSettings {
    LinearDynamicsSettings {
        order,
        ridge: 1e-9,
        em_iterations: 50,
        ..LinearDynamicsSettings::default()
    }
}

#[test]
fn with_a_weak_prior_it_recovers_a_rotation_and_an_oscillation() {
    for velocity in [circle_velocity as fn(f64) -> Vector2<f64>, sine_velocity] {
        let v: Vec<_> = (0..30).map(|k| velocity(0.1 * k as f64)).collect();
        let mut model = LinearDynamics::new(converging(2)).unwrap();
        model.fit(&v, EXACT).unwrap();
        let mut future = Vec::new();
        model.rollout_into(8, &mut future);
        assert_eq!(future.len(), 8);
        for (i, f) in future.iter().enumerate() {
            let truth = velocity(0.1 * (30 + i) as f64);
            assert!((f - truth).norm() < 1e-2, "step {i}: {f:?} vs {truth:?}");
        }
    }
}

/// The same weak prior, with gains that commute with rotations.
fn converging_rotation(order: usize, offset: bool) -> LinearDynamicsSettings {
    LinearDynamicsSettings {
        symmetry: Symmetry::Rotation,
        offset,
        ..converging(order)
    }
}

#[test]
fn an_order_one_fit_of_a_turn_is_the_rotation_with_either_symmetry() {
    let v: Vec<_> = (0..20).map(|k| circle_velocity(0.1 * k as f64)).collect();
    for settings in [converging(1), converging_rotation(1, false)] {
        let mut model = LinearDynamics::new(settings).unwrap();
        model.fit(&v, EXACT).unwrap();
        // Δv_{k+1} = (R(ωτ) − I) v_k.
        let g = model.gain(0).unwrap();
        let (s, c) = (W * 0.1).sin_cos();
        let generator = [[c - 1.0, -s], [s, c - 1.0]];
        for i in 0..2 {
            for j in 0..2 {
                assert!((g[i][j] - generator[i][j]).abs() < 1e-4, "{g:?}");
            }
        }
        assert!(model.gain(1).is_none());
        assert_eq!(model.offset(), Vector2::zeros());
    }
}

#[test]
fn with_rotation_symmetry_order_one_predicts_the_turn_and_order_two_with_offset_the_sine() {
    // The sine is an oscillation of v_y about a drift along x: no rotation-commuting dynamics
    // of order 1 holds it, order 2 with the offset does.
    for (velocity, settings) in [
        (
            circle_velocity as fn(f64) -> Vector2<f64>,
            converging_rotation(1, false),
        ),
        (sine_velocity, converging_rotation(2, true)),
    ] {
        let v: Vec<_> = (0..30).map(|k| velocity(0.1 * k as f64)).collect();
        let mut model = LinearDynamics::new(settings).unwrap();
        model.fit(&v, EXACT).unwrap();
        let mut future = Vec::new();
        model.rollout_into(8, &mut future);
        for (i, f) in future.iter().enumerate() {
            let truth = velocity(0.1 * (30 + i) as f64);
            assert!((f - truth).norm() < 1e-2, "step {i}: {f:?} vs {truth:?}");
        }
    }
}

#[test]
fn with_rotation_symmetry_every_gain_commutes_with_a_right_angle() {
    // An anisotropic motion: the general fit would give a gain with a preferred axis.
    let v: Vec<_> = (0..30)
        .map(|k| {
            let t = 0.1 * k as f64;
            Vector2::new(3.0 + t, (2.0 * t).sin())
        })
        .collect();
    for offset in [false, true] {
        let mut model = LinearDynamics::new(LinearDynamicsSettings {
            order: 2,
            offset,
            symmetry: Symmetry::Rotation,
            ..LinearDynamicsSettings::default()
        })
        .unwrap();
        for n in 3..=v.len() {
            model.fit(&v[..n], 0.5).unwrap();
        }
        for j in 0..2 {
            let g = model.gain(j).unwrap();
            assert!((g[0][0] - g[1][1]).abs() < 1e-12, "{g:?}");
            assert!((g[0][1] + g[1][0]).abs() < 1e-12, "{g:?}");
        }
        assert!(
            model.gain(0).unwrap()[1][0].abs() > 1e-6,
            "a turn is fitted"
        );
    }
}

/// Errors in variables: the same noisy circle (σ = 1 m/s per axis, 6 s), fitted as latent
/// dynamics, finds the turn (the skew part of G_0, sin ωτ = 0.078) within 25 %; a regression of
/// the noisy velocities on themselves would find a fraction of it.
#[test]
fn from_noisy_velocities_the_turn_is_found_without_the_errors_in_variables_bias() {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut skews = Vec::new();
    for _ in 0..20 {
        let v: Vec<_> = (0..60)
            .map(|k| {
                let noise: Vector2<f64> = Vector2::from_fn(|_, _| StandardNormal.sample(&mut rng));
                circle_velocity(0.1 * k as f64) + noise
            })
            .collect();
        let mut model = LinearDynamics::new(LinearDynamicsSettings {
            order: 1,
            em_iterations: 30,
            ..LinearDynamicsSettings::default()
        })
        .unwrap();
        model.fit(&v, 1.0).unwrap();
        let g = model.gain(0).unwrap();
        skews.push(0.5 * (g[1][0] - g[0][1]));
    }
    let mean = skews.iter().sum::<f64>() / skews.len() as f64;
    let truth = (W * 0.1).sin();
    assert!(
        (mean - truth).abs() < 0.25 * truth,
        "mean skew {mean} vs {truth}"
    );
}

#[test]
fn before_any_fit_and_after_reset_it_is_constant_velocity_with_no_state() {
    let mut model = LinearDynamics::new(LinearDynamicsSettings::default()).unwrap();
    let mut future = vec![Vector2::new(1.0, 1.0)];
    model.rollout_into(3, &mut future);
    assert!(future.is_empty());
    assert!(model.log_likelihood().is_none());
    // Too short to fit: only filtered, with the constant-velocity dynamics.
    let v = vec![Vector2::new(1.0, 2.0), Vector2::new(1.0, 2.0)];
    model.fit(&v, EXACT).unwrap();
    model.rollout_into(3, &mut future);
    for f in &future {
        assert!((f - v[1]).norm() < 1e-6, "{f:?}");
    }
    let turning: Vec<_> = (0..20).map(|k| circle_velocity(0.1 * k as f64)).collect();
    model.fit(&turning, EXACT).unwrap();
    assert_ne!(model.gain(0), Some([[0.0; 2]; 2]));
    assert!(model.log_likelihood().unwrap().is_finite());
    model.reset();
    assert_eq!(model.gain(0), Some([[0.0; 2]; 2]));
    assert_eq!(model.gain(1), Some([[0.0; 2]; 2]));
    model.rollout_into(3, &mut future);
    assert!(future.is_empty());
}

/// The filter's predictive covariance of the future velocities is symmetric, and each axis's
/// variance grows along the horizon (the innovations accumulate).
#[test]
fn the_future_covariance_is_symmetric_and_grows() {
    let v: Vec<_> = (0..30)
        .map(|k| circle_velocity(0.1 * k as f64) + Vector2::new((k % 3) as f64 - 1.0, 0.0))
        .collect();
    let mut model = LinearDynamics::new(LinearDynamicsSettings::default()).unwrap();
    model.fit(&v, 1.0).unwrap();
    let mut covariance = [Vec::new(), Vec::new()];
    model.future_covariance_into(8, &mut covariance);
    for c in &covariance {
        assert_eq!(c.len(), 64);
        for i in 0..8 {
            for j in 0..8 {
                assert!((c[i + 8 * j] - c[j + 8 * i]).abs() < 1e-12);
            }
            if i > 0 {
                assert!(c[i + 8 * i] > c[(i - 1) + 8 * (i - 1)], "{c:?}");
            }
        }
    }
    assert!(model.process_noise() >= LinearDynamicsSettings::default().min_process_noise);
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
        (
            LinearDynamicsSettings {
                em_iterations: 1000,
                ..LinearDynamicsSettings::default()
            },
            "em_iterations",
        ),
        (
            LinearDynamicsSettings {
                min_process_noise: 0.0,
                ..LinearDynamicsSettings::default()
            },
            "min_process_noise",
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
        model.fit(&bad, 1.0),
        Err(PredictorError::NonFinitePosition { .. })
    ));
    let good = [Vector2::new(1.0, 1.0), Vector2::new(1.0, 1.0)];
    for noise in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            model.fit(&good, noise),
            Err(PredictorError::InvalidSetting(s)) if s.field == "noise_variance"
        ));
    }
    assert_eq!(model.gain(0), Some([[0.0; 2]; 2]));
}

/// The predictor with the learned mean, fed 3 s of the noise-free circle or sine, predicts the
/// next 0.8 s to within centimetres, with the default dynamics and with the rotation-commuting
/// option averaged in. The default hyperprior says the velocity is observed with noise of
/// variance 1 (m/s)²; without it the GPs find the noise-free data's noise, and so does the
/// filter, which reads the GPs' noise variance.
#[test]
fn the_learned_mean_predicts_a_noise_free_circle_and_sine_after_three_seconds() {
    let candidates = [
        PredictorSettings::default().linear_dynamics,
        rotation_and_general_dynamics(),
    ];
    for (velocity, dynamics) in [circle_velocity as fn(f64) -> Vector2<f64>, sine_velocity]
        .into_iter()
        .flat_map(|v| candidates.iter().map(move |d| (v, d)))
    {
        let positions = track(velocity, 40);
        let rmse = |mean: MeanFunction| -> f64 {
            let defaults = PredictorSettings::default();
            let mut p = ObstaclePredictor::new(PredictorSettings {
                mean,
                gp: GpSettings {
                    prior: None,
                    ..defaults.gp
                },
                linear_dynamics: dynamics.clone(),
                ..defaults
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
        assert!(
            learned < 0.05,
            "learned mean RMSE {learned} m with {} dynamics",
            dynamics.len()
        );
    }
}

proptest::proptest! {
    /// The fit has no preferred direction: rotating the observed velocities rotates the
    /// predicted ones, for either symmetry (the ridge prior and s_0's prior are isotropic).
    #[test]
    fn rotating_the_data_rotates_the_prediction(
        velocities in proptest::collection::vec((-10.0f64..10.0, -10.0f64..10.0), 3..40),
        angle in -3.2f64..3.2,
        rotation: bool,
        offset: bool,
    ) {
        let settings = LinearDynamicsSettings {
            symmetry: if rotation { Symmetry::Rotation } else { Symmetry::General },
            offset,
            ..LinearDynamicsSettings::default()
        };
        let turn = nalgebra::Rotation2::new(angle);
        let v: Vec<_> = velocities.iter().map(|&(x, y)| Vector2::new(x, y)).collect();
        let turned: Vec<_> = v.iter().map(|x| turn * x).collect();
        let predict = |data: &[Vector2<f64>]| {
            let mut model = LinearDynamics::new(settings).unwrap();
            // Warm starts too: the fit after each new point, as online.
            for n in 1..=data.len() {
                model.fit(&data[..n], 1.0).unwrap();
            }
            let mut future = Vec::new();
            model.rollout_into(8, &mut future);
            future
        };
        let (plain, rotated) = (predict(&v), predict(&turned));
        proptest::prop_assert_eq!(plain.len(), 8);
        for (p, r) in plain.iter().zip(&rotated) {
            proptest::prop_assert!((turn * p - r).norm() < 1e-6 * (1.0 + p.norm()), "{p:?} {r:?}");
        }
    }
}
