//! Tests of the oracle predictor: exact without noise, calibrated with it.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{Predictor, Propagation},
};
use leapo_sim::{
    OraclePredictor, PredictorConfig, PredictorKind,
    predict_eval::predict_eval,
    scenario::{Motion, ObstacleSpec, Scenario},
};
use nalgebra::Vector2;

#[test]
fn noise_free_oracle_predicts_the_motion_exactly() {
    let spec = ObstacleSpec {
        start: [0.0, 0.0],
        motion: Motion::Constant {
            velocity: [1.0, -2.0],
        },
        noise_std: 0.0,
        radius: 2.0,
    };
    let mut o = OraclePredictor::new(spec, 4, 0.5, ConfidenceSchedule::Constant(0.9));
    o.observe(1.0, Vector2::new(3.0, 3.0)).unwrap();
    let p = o.predict().unwrap();
    assert_eq!(p.mean()[3], Vector2::new(5.0, -1.0));
    assert!(p.variance().iter().all(|v| *v == Vector2::zeros()));
}

#[test]
fn the_oracle_is_calibrated_so_the_coverage_measure_is_right() {
    let scenario = Scenario::builtin("circle").unwrap();
    let config = PredictorConfig {
        kind: PredictorKind::Oracle,
        horizon: 8,
        dt: scenario.dt,
        propagation: Propagation::Joint,
        confidence: ConfidenceSchedule::Constant(0.9),
        calibration: Default::default(),
        seed: 0,
    };
    let r = predict_eval(&scenario, &config, 20).unwrap();
    // 20 seeds × ~60 predictions × 8 steps: the binomial standard error is about 0.004.
    assert!((r.coverage - 0.9).abs() < 0.02, "coverage {}", r.coverage);
    assert!(r.rmse_mean.unwrap() < 0.35);
}
