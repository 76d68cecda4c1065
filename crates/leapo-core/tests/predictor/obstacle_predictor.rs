//! Tests of LEAP-O's obstacle predictor: its first predictions, the GRU at n0, the window, reset.

use leapo_core::{
    chance::{ChanceError, ConfidenceSchedule},
    predictor::{
        ConstantMean, MeanFunction, MeanSource, ObstaclePredictor, Predictor, PredictorError,
        PredictorSettings,
    },
};
use nalgebra::Vector2;

/// The paper's circle, noise-free: position at step k.
fn circle(k: usize) -> Vector2<f64> {
    let t = 0.1 * k as f64;
    let w = std::f64::consts::FRAC_PI_4;
    Vector2::new(
        18.0 + 5.0 / w * (w * t).sin(),
        -10.0 + 5.0 / w * (1.0 - (w * t).cos()),
    )
}

fn fed(settings: PredictorSettings, observations: usize) -> ObstaclePredictor {
    let mut p = ObstaclePredictor::new(settings).unwrap();
    for k in 0..observations {
        p.observe(0.1 * k as f64, circle(k)).unwrap();
    }
    p
}

#[test]
fn no_observation_means_no_prediction() {
    let p = ObstaclePredictor::new(PredictorSettings::default()).unwrap();
    assert_eq!(p.n_observations(), 0);
    assert_eq!(p.predict().unwrap_err(), PredictorError::NoObservations);
    assert!(p.stats().is_none());
}

#[test]
fn one_observation_predicts_standing_still_with_growing_boxes() {
    let p = fed(PredictorSettings::default(), 1);
    let pred = p.predict().unwrap();
    assert_eq!(pred.len(), 8);
    assert_eq!(p.stats().unwrap().mean_source, MeanSource::Prior);
    for i in 0..8 {
        assert_eq!(pred.mean()[i], circle(0));
        assert!((pred.times()[i] - 0.1 * (i + 1) as f64).abs() < 1e-12);
    }
    for i in 1..8 {
        assert!(pred.variance()[i].x > pred.variance()[i - 1].x);
        assert!(pred.half_widths()[i].y > pred.half_widths()[i - 1].y);
    }
}

#[test]
fn the_gru_takes_over_at_n0_displacements() {
    let settings = PredictorSettings {
        mean: MeanFunction::Gru,
        ..PredictorSettings::default()
    };
    let n0 = settings.gru_min_points;
    // n displacements need n + 1 observations.
    let before = fed(settings.clone(), n0);
    assert_eq!(before.window().displacements().len(), n0 - 1);
    assert_eq!(before.stats().unwrap().mean_source, MeanSource::Constant);
    assert!(before.stats().unwrap().gru_loss.is_none());
    let at = fed(settings.clone(), n0 + 1);
    assert_eq!(at.window().displacements().len(), n0);
    let stats = at.stats().unwrap();
    assert_eq!(stats.mean_source, MeanSource::Gru);
    assert!(stats.gru_loss.is_some_and(f64::is_finite));
    // The first displacement has no history for the GRU to predict it from.
    assert_eq!(stats.data_points, n0 - 1);

    let constant = fed(
        PredictorSettings {
            mean: MeanFunction::Constant,
            ..settings
        },
        n0 + 1,
    );
    assert_eq!(constant.stats().unwrap().mean_source, MeanSource::Constant);
}

#[test]
fn a_fitted_constant_mean_extrapolates_a_straight_line() {
    let mut p = ObstaclePredictor::new(PredictorSettings {
        mean: MeanFunction::Constant,
        constant_mean: ConstantMean::Fitted,
        ..PredictorSettings::default()
    })
    .unwrap();
    let v = Vector2::new(1.5, -0.5);
    for k in 0..20 {
        p.observe(0.1 * k as f64, Vector2::new(3.0, 4.0) + v * 0.1 * k as f64)
            .unwrap();
    }
    let pred = p.predict().unwrap();
    for i in 0..8 {
        let expected = Vector2::new(3.0, 4.0) + v * 0.1 * (19 + i + 1) as f64;
        assert!(
            (pred.mean()[i] - expected).norm() < 1e-6,
            "step {i}: {} vs {expected}",
            pred.mean()[i]
        );
    }
}

#[test]
fn window_keeps_the_latest_displacements() {
    let settings = PredictorSettings {
        window: 20,
        ..PredictorSettings::default()
    };
    let p = fed(settings, 50);
    assert_eq!(p.n_observations(), 50);
    let w = p.window();
    assert_eq!(w.displacements().len(), 20);
    // The oldest kept displacement starts at step 29 (49 − 20).
    assert!((w.times()[0] - 2.9).abs() < 1e-12);
    assert!((w.displacements()[19] - (circle(49) - circle(48))).norm() < 1e-12);
    // The linear dynamics' filter reads every displacement of the window.
    assert_eq!(p.stats().unwrap().data_points, 20);
}

#[test]
fn reset_forgets_everything() {
    let mut p = fed(PredictorSettings::default(), 15);
    p.reset();
    assert_eq!(p.n_observations(), 0);
    assert!(p.window().displacements().is_empty());
    assert!(p.predict().is_err());
    // A reset predictor behaves like a new one, to the bit.
    p.observe(5.0, circle(3)).unwrap();
    p.observe(5.1, circle(4)).unwrap();
    let mut fresh = ObstaclePredictor::new(PredictorSettings::default()).unwrap();
    fresh.observe(5.0, circle(3)).unwrap();
    fresh.observe(5.1, circle(4)).unwrap();
    assert_eq!(p.predict().unwrap(), fresh.predict().unwrap());
}

#[test]
fn the_same_data_gives_the_same_prediction() {
    let a = fed(PredictorSettings::default(), 30).predict().unwrap();
    let b = fed(PredictorSettings::default(), 30).predict().unwrap();
    assert_eq!(a, b);
    assert!(
        a.mean()
            .iter()
            .chain(a.variance())
            .chain(a.half_widths())
            .all(|v| v.iter().all(|c| c.is_finite()))
    );
}

#[test]
fn bad_observations_are_rejected_and_change_nothing() {
    let mut p = fed(PredictorSettings::default(), 12);
    let before = p.predict().unwrap();
    let cases = [
        (1.2, Vector2::new(f64::NAN, 0.0), "not finite"),
        (1.2, Vector2::new(0.0, f64::INFINITY), "not finite"),
        (f64::NAN, Vector2::new(0.0, 0.0), "time is not finite"),
        (1.1, Vector2::new(0.0, 0.0), "must increase"),
        (0.5, Vector2::new(0.0, 0.0), "must increase"),
    ];
    for (t, x, message) in cases {
        let err = p.observe(t, x).unwrap_err();
        assert!(err.to_string().contains(message), "{err}");
        assert_eq!(p.n_observations(), 12);
        assert_eq!(p.predict().unwrap(), before);
    }
    assert!(matches!(
        p.observe(1.1, Vector2::zeros()).unwrap_err(),
        PredictorError::NonIncreasingTime { .. }
    ));
}

#[test]
fn invalid_settings_name_the_field() {
    let check = |s: PredictorSettings, field: &str| {
        let err = ObstaclePredictor::new(s).unwrap_err();
        assert!(err.to_string().contains(field), "{field}: {err}");
    };
    check(
        PredictorSettings {
            window: 0,
            ..Default::default()
        },
        "window",
    );
    check(
        PredictorSettings {
            horizon: 0,
            ..Default::default()
        },
        "horizon",
    );
    check(
        PredictorSettings {
            dt: -0.1,
            ..Default::default()
        },
        "dt",
    );
    check(
        PredictorSettings {
            gru_min_points: 100,
            ..Default::default()
        },
        "gru_min_points",
    );
    check(
        PredictorSettings {
            model_window: 4,
            ..Default::default()
        },
        "model_window",
    );
    for g in [0.0, 1.0, 1.2, -0.1] {
        let err = ObstaclePredictor::new(PredictorSettings {
            confidence: ConfidenceSchedule::Constant(g),
            ..Default::default()
        })
        .unwrap_err();
        assert!(
            matches!(
                err,
                PredictorError::Chance(ChanceError::ConfidenceOutOfRange { .. })
            ),
            "{err}"
        );
    }
}
