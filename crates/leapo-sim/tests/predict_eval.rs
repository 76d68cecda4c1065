use leapo_core::{chance::ConfidenceSchedule, predictor::Propagation};
use leapo_sim::{
    PredictorConfig, PredictorKind, SimError,
    predict_eval::{TABLE_STEPS, predict_eval},
    scenario::Scenario,
};

fn config(kind: PredictorKind) -> PredictorConfig {
    PredictorConfig {
        kind,
        horizon: 8,
        dt: 0.1,
        propagation: Propagation::Joint,
        confidence: ConfidenceSchedule::Constant(0.95),
        calibration: Default::default(),
        seed: 0,
    }
}

#[test]
fn report_has_the_table_steps_and_is_reproducible() {
    let scenario = Scenario::builtin("circle").unwrap();
    let a = predict_eval(&scenario, &config(PredictorKind::Gru), 2).unwrap();
    let b = predict_eval(&scenario, &config(PredictorKind::Gru), 2).unwrap();
    let keys: Vec<String> = TABLE_STEPS.iter().map(|k| k.to_string()).collect();
    assert_eq!(a.rmse_at.keys().cloned().collect::<Vec<_>>(), {
        let mut k = keys.clone();
        k.sort();
        k
    });
    assert_eq!(a.coverage_by_step.len(), 8);
    assert!(a.predictions > 60, "{} predictions", a.predictions);
    // Same seeds, same numbers (timings aside).
    assert_eq!(a.rmse_at, b.rmse_at);
    assert_eq!(a.coverage_by_step, b.coverage_by_step);
    let json = serde_json::to_value(&a).unwrap();
    for field in [
        "scenario",
        "predictor",
        "propagation",
        "confidence",
        "seeds",
        "rmse_at",
        "rmse_mean",
        "coverage",
        "coverage_by_step",
        "update_us",
    ] {
        assert!(json.get(field).is_some(), "missing {field}");
    }
    assert!(json["update_us"]["median"].as_f64().unwrap() > 0.0);
}

#[test]
fn invalid_confidence_is_a_typed_error() {
    let scenario = Scenario::builtin("sine").unwrap();
    let mut c = config(PredictorKind::Cv);
    c.confidence = ConfidenceSchedule::Constant(1.0);
    let err = predict_eval(&scenario, &c, 1).unwrap_err();
    assert!(matches!(err, SimError::Predictor(_)), "{err}");
}
