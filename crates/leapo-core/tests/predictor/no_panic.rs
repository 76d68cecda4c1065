//! Issue 14: no panic from the predictors' public functions on any input, and every returned
//! prediction finite.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
        CoordinatedTurnSettings, LinearDynamics, LinearDynamicsSettings, MeanFunction,
        ObstaclePredictor, Prediction, Predictor, PredictorError, PredictorSettings, Propagation,
        Symmetry,
    },
};
use nalgebra::{DMatrix, DVector, Vector2};
use proptest::prelude::*;

use crate::wild::{all_finite, wild_f64, wild_len};

/// One observation: an ordinary step of a walk, or (when `wild`) arbitrary values.
#[derive(Debug, Clone)]
struct Step {
    wild: bool,
    dt: f64,
    x: f64,
    y: f64,
}

fn steps() -> impl Strategy<Value = Vec<Step>> {
    prop::collection::vec(
        (
            prop::bool::weighted(0.15),
            wild_f64(),
            wild_f64(),
            wild_f64(),
        )
            .prop_map(|(wild, dt, x, y)| Step { wild, dt, x, y }),
        0..40,
    )
}

/// Feeds `steps` and checks the contract after each: `observe` and `predict` return a typed
/// error or, for `predict`, a finite prediction of the predictor's horizon.
fn check_contract(p: &mut dyn Predictor, steps: &[Step]) -> Result<(), TestCaseError> {
    let (mut t, mut pos) = (0.0, Vector2::new(0.0, 0.0));
    for s in steps {
        let (time, position) = if s.wild {
            (t + s.dt, Vector2::new(s.x, s.y))
        } else {
            // An ordinary walk: 0.1 s steps, bounded speeds.
            let v = Vector2::new(s.x.clamp(-50.0, 50.0), s.y.clamp(-50.0, 50.0)) * 0.02;
            (t + 0.1, pos + v)
        };
        if p.observe(time, position).is_ok() {
            t = time;
            pos = position;
        }
        match p.predict() {
            Ok(pred) => {
                prop_assert_eq!(pred.len(), p.horizon());
                prop_assert!(all_finite(pred.mean()) && all_finite(pred.variance()));
                prop_assert!(all_finite(pred.half_widths()));
                prop_assert!(pred.times().iter().all(|t| t.is_finite()));
            }
            Err(
                PredictorError::NoObservations
                | PredictorError::ModelUnavailable
                | PredictorError::NonFinitePrediction { .. },
            ) => {}
            Err(e) => prop_assert!(false, "predict() gave an unexpected error: {e}"),
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn obstacle_predictor_is_finite_or_an_error(steps in steps()) {
        let mut p = ObstaclePredictor::new(PredictorSettings::default()).unwrap();
        check_contract(&mut p, &steps)?;
    }

    #[test]
    fn every_mean_function_is_finite_or_an_error(steps in steps(), which in 0usize..3) {
        let mean = [MeanFunction::LinearDynamics, MeanFunction::Gru, MeanFunction::Constant][which];
        let mut p = ObstaclePredictor::new(PredictorSettings { mean, ..Default::default() }).unwrap();
        check_contract(&mut p, &steps)?;
    }

    #[test]
    fn coordinated_turn_is_finite_or_an_error(steps in steps()) {
        let mut p = CoordinatedTurnPredictor::new(CoordinatedTurnSettings::default()).unwrap();
        check_contract(&mut p, &steps)?;
    }

    #[test]
    fn constant_velocity_is_finite_or_an_error(steps in steps()) {
        let mut p = ConstantVelocityPredictor::new(ConstantVelocitySettings::default()).unwrap();
        check_contract(&mut p, &steps)?;
    }

    /// The linear dynamics on any velocities and noise variance: a typed error, or finite
    /// predictions.
    #[test]
    fn linear_dynamics_fit_is_finite_or_an_error(
        velocities in prop::collection::vec((wild_f64(), wild_f64()), 0..40),
        noise in wild_f64(),
        order in 1usize..4,
        offset: bool,
        rotation: bool,
    ) {
        let mut model = LinearDynamics::new(LinearDynamicsSettings {
            order,
            offset,
            symmetry: if rotation { Symmetry::Rotation } else { Symmetry::General },
            ..LinearDynamicsSettings::default()
        })
        .unwrap();
        let v: Vec<_> = velocities.iter().map(|&(x, y)| Vector2::new(x, y)).collect();
        if model.fit(&v, noise).is_ok() {
            let mut future = Vec::new();
            model.rollout_into(8, &mut future);
            prop_assert!(future.is_empty() || future.len() == 8);
            prop_assert!(all_finite(&future), "{future:?}");
            let mut covariance = [Vec::new(), Vec::new()];
            model.future_covariance_into(8, &mut covariance);
            prop_assert!(covariance.iter().flatten().all(|c| c.is_finite()));
        }
    }

    /// Any single setting set to any value: refused by `new`, or a predictor that keeps the
    /// contract.
    #[test]
    fn any_setting_is_refused_or_works(field in 0usize..12, value in wild_f64(), n in wild_len(),
                                       steps in steps()) {
        let mut s = PredictorSettings::default();
        let count = n.min(64);
        match field {
            0 => s.horizon = count,
            1 => s.dt = value,
            2 => s.window = count,
            3 => s.gru_min_points = count,
            4 => s.confidence = ConfidenceSchedule::Constant(value),
            5 => s.confidence = ConfidenceSchedule::Linear { first: 0.99, last: value },
            6 => s.gp.initial.length_scale = value,
            7 => s.gp.bounds.lower.length_scale = value,
            8 => s.gp.bounds.upper.noise_variance = value,
            9 => s.gp.gradient_tolerance = value,
            10 => s.gru.learning_rate = value,
            _ => s.gru.hidden = count,
        }
        if let Ok(mut p) = ObstaclePredictor::new(s) {
            check_contract(&mut p, &steps[..steps.len().min(15)])?;
        }
    }

    #[test]
    fn prediction_new_is_valid_or_an_error(h in wild_len(), extra in 0usize..2, value in wild_f64()) {
        let times: Vec<f64> = (1..=h).map(|i| i as f64 * 0.1).collect();
        let mut mean = vec![Vector2::new(1.0, 2.0); h + extra];
        let variance = vec![Vector2::new(value, 0.5); h];
        if let Some(m) = mean.first_mut() {
            m.x = value;
        }
        match Prediction::new(times, mean, variance, &ConfidenceSchedule::default()) {
            Ok(p) => {
                prop_assert!(all_finite(p.mean()) && all_finite(p.half_widths()));
                prop_assert_eq!(p.variance().len(), p.len());
            }
            Err(PredictorError::InvalidPrediction { .. } | PredictorError::NonFinitePrediction { .. }) => {}
            Err(e) => prop_assert!(false, "unexpected error {e}"),
        }
    }

    #[test]
    fn box_contains_any_step(i in 0usize..20, x in wild_f64(), y in wild_f64()) {
        let h = 8;
        let p = Prediction::new(
            (1..=h).map(|i| i as f64).collect(),
            vec![Vector2::zeros(); h],
            vec![Vector2::repeat(1.0); h],
            &ConfidenceSchedule::default(),
        )
        .unwrap();
        let inside = p.box_contains(i, &Vector2::new(x, y));
        prop_assert_eq!(inside.is_some(), (1..=h).contains(&i));
    }

    #[test]
    fn propagate_axis_any_shape(h in wild_len(), rows in wild_len(), cols in wild_len(),
                                noise in wild_f64()) {
        let (h, rows, cols) = (h.min(30), rows.min(30), cols.min(30));
        let mean = DVector::from_element(h, 1.0);
        let cov = DMatrix::from_element(rows, cols, 0.1);
        for propagation in [Propagation::Independent, Propagation::Joint] {
            match propagation.propagate_axis(&mean, &cov, noise, 0.1) {
                Ok((m, v)) => {
                    prop_assert_eq!((rows, cols), (h, h));
                    prop_assert_eq!((m.len(), v.len()), (h, h));
                }
                Err(e) => {
                    let shape_error = matches!(e, PredictorError::CovarianceShape { .. });
                    prop_assert!(shape_error, "unexpected error {}", e);
                }
            }
        }
    }
}

#[test]
fn huge_position_is_refused_naming_the_bound() {
    let mut p = ObstaclePredictor::new(PredictorSettings::default()).unwrap();
    for k in 0..12 {
        p.observe(k as f64 * 0.1, Vector2::new(k as f64 * 0.5, 0.0))
            .unwrap();
    }
    let before = p.predict().unwrap();
    let err = p.observe(1.2, Vector2::new(1e300, 0.0)).unwrap_err();
    assert!(matches!(err, PredictorError::PositionOutOfRange { .. }));
    assert!(err.to_string().contains("1000000000"), "{err}");
    // Refused: the model is unchanged.
    assert_eq!(p.predict().unwrap(), before);
}
