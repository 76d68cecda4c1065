//! Tests of the scene calibration: conformal coverage near γ, settings overrides.

use leapo_sim::{
    PredictorKind, SimPredictorChoice,
    tracks::{SceneCalibration, SettingsOverrides, TracksConfig, eval_tracks},
};

use super::{lines, temp_file};

/// Many pedestrians walking straight with a random-looking (deterministic) wobble.
fn wobbly_scene() -> String {
    let mut text = String::new();
    for id in 0..30u32 {
        let phase = id as f64 * 0.7;
        let p: Vec<(f64, f64)> = (0..26)
            .map(|k| {
                let t = k as f64;
                (
                    0.5 * t,
                    0.3 * (0.9 * t + phase).sin() + 0.05 * (2.3 * t * phase).cos(),
                )
            })
            .collect();
        text += &lines(id, id * 40, 10, &p);
    }
    text
}

#[test]
fn conformal_scene_calibration_brings_coverage_near_the_confidence() {
    let path = temp_file("wobbly.txt", &wobbly_scene());
    let base = TracksConfig::new(PredictorKind::Model(
        leapo_core::predictor::PredictorKind::Gp,
    ));
    let plain = eval_tracks(std::slice::from_ref(&path), &base).unwrap();
    let calibrated = eval_tracks(
        std::slice::from_ref(&path),
        &TracksConfig {
            scene_calibration: SceneCalibration::CONFORMAL,
            ..base
        },
    )
    .unwrap();
    // Means are untouched; only boxes and variances change.
    assert_eq!(plain.overall.ade, calibrated.overall.ade);
    let (before, after) = (
        plain.cv.overall.coverage.unwrap(),
        calibrated.cv.overall.coverage.unwrap(),
    );
    assert!(
        (after - 0.95).abs() <= (before - 0.95).abs() + 1e-9,
        "{before} -> {after}"
    );
    assert!((after - 0.95).abs() < 0.05, "{after}");
    assert_eq!(calibrated.scene_calibration, "conformal");
}

#[test]
fn settings_overrides_merge_over_the_preset() {
    let o = SettingsOverrides::parse(
        "s.toml",
        "[predictor]\ngru_min_points = 4\n[predictor.gp.initial]\nlength_scale = 3.0\nsignal_variance = 1.0\nnoise_variance = 0.1\n[cv]\nvelocity_window = 2\n",
    )
    .unwrap();
    let cfg = TracksConfig {
        overrides: o,
        ..TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru,
        ))
    };
    let gru = |cfg: &TracksConfig| match cfg
        .settings(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru,
        ))
        .unwrap()
    {
        SimPredictorChoice::Model(c) => c.gp_settings().expect("gru is GP-based"),
        other => panic!("gru builds an ObstaclePredictor, got {other:?}"),
    };
    let s = gru(&cfg);
    assert_eq!(s.gru_min_points, 4);
    assert_eq!(s.gp.initial.length_scale, 3.0);
    // Untouched fields keep the preset's values; the command line wins on horizon and step.
    assert_eq!(
        s.gp.bounds,
        gru(&TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru
        )))
        .gp
        .bounds
    );
    assert_eq!((s.horizon, s.dt), (12, 0.4));
    let SimPredictorChoice::Model(choice) = cfg
        .settings(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Cv,
        ))
        .unwrap()
    else {
        panic!("cv builds a ConstantVelocityPredictor");
    };
    let cv = choice.cv;
    assert_eq!(cv.velocity_window, 2);
    assert!(SettingsOverrides::parse("s.toml", "[planner]\nx = 1\n").is_err());
    let typo = TracksConfig {
        overrides: SettingsOverrides::parse("s.toml", "[predictor]\nwindoww = 3\n").unwrap(),
        ..TracksConfig::new(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru,
        ))
    };
    assert!(typo.validate().is_err());
}
