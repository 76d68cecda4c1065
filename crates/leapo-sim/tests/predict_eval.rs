//! Tests of the prediction evaluation: the table steps, update-time bands, typed errors.

use leapo_core::{chance::ConfidenceSchedule, predictor::Propagation};
use leapo_sim::{
    PredictorConfig, PredictorKind,
    predict_eval::{OBSERVATION_BAND, PredictEvalError, TABLE_STEPS, predict_eval},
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
    let a = predict_eval(
        &scenario,
        &config(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru,
        )),
        2,
    )
    .unwrap();
    let b = predict_eval(
        &scenario,
        &config(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Gru,
        )),
        2,
    )
    .unwrap();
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
fn update_times_are_banded_by_the_observations_held() {
    let scenario = Scenario::builtin("circle").unwrap();
    let r = predict_eval(
        &scenario,
        &config(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Cv,
        )),
        2,
    )
    .unwrap();
    let bands = &r.update_us_by_observations;
    // Every update is in exactly one band, and the bands are consecutive tens in order.
    assert_eq!(
        bands.iter().map(|b| b.updates).sum::<usize>(),
        r.predictions
    );
    assert_eq!((bands[0].first, bands[0].last), (1, OBSERVATION_BAND));
    for pair in bands.windows(2) {
        assert_eq!(pair[1].first, pair[0].last + 1);
    }
    // Circle's obstacle is observed for about 45 steps after its detection.
    assert!((4..=7).contains(&bands.len()), "{} bands", bands.len());
    let slowest = bands.iter().map(|b| b.update_us.max).fold(0.0, f64::max);
    assert_eq!(slowest, r.update_us.max);
}

#[test]
fn invalid_confidence_is_a_typed_error() {
    let scenario = Scenario::builtin("sine").unwrap();
    let mut c = config(PredictorKind::Model(
        leapo_core::predictor::PredictorKind::Cv,
    ));
    c.confidence = ConfidenceSchedule::Constant(1.0);
    let err = predict_eval(&scenario, &c, 1).unwrap_err();
    assert!(matches!(err, PredictEvalError::Predictor(_)), "{err}");
}

/// Every predictor's boxes over a few generated manoeuvring scenarios, with the default
/// calibration: each covers near γ = 0.95 (0.93-0.97 over 200 scenarios,
/// docs/results/prediction.md), the GP + GRU and the turn filter too now that the manoeuvre
/// test widens their boxes after a switch.
#[test]
fn every_predictor_covers_a_small_generated_family() {
    let family = leapo_sim::scenario::manoeuvre_family(8, 0);
    for kind in PredictorKind::ALL {
        if kind == PredictorKind::Oracle {
            continue;
        }
        let report =
            leapo_sim::predict_eval::predict_eval_pooled(&family, "manoeuvre", &config(kind), 1)
                .unwrap();
        let floor = 0.91;
        assert!(
            report.predictions > 500,
            "{kind:?}: {} predictions",
            report.predictions
        );
        assert!(
            (floor..=0.99).contains(&report.coverage),
            "{kind:?} covers {}",
            report.coverage
        );
    }
}
