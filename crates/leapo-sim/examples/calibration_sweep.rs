//! Prediction coverage of one calibration given in full, for choosing its settings on the
//! generated manoeuvre family (`predict-eval --calibration` takes a calibration's name only).
//!
//! Usage: `cargo run --release -p leapo-sim --example calibration_sweep -- PREDICTOR WHERE SEEDS
//! HORIZON CALIBRATION_TOML`, WHERE a built-in scenario (`circle`) or `family:FAMILY_SEED:COUNT`
//! (one noise seed per scenario, SEEDS ignored), CALIBRATION_TOML a TOML inline table of
//! [`Calibration`] such as `{ miss_ratio = { manoeuvre_hold = 3 } }`. Prints one JSON object:
//! the coverage over every box, per horizon step, the step-H and step-8 half-widths and the RMSE.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{Calibration, Propagation},
};
use leapo_sim::{
    PredictorConfig, PredictorKind,
    predict_eval::predict_eval_pooled,
    scenario::{Scenario, manoeuvre_family},
};

#[derive(serde::Deserialize)]
struct Wrapped {
    calibration: Calibration,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, kind, place, seeds, horizon, calibration] = args.as_slice() else {
        panic!("usage: PREDICTOR WHERE SEEDS HORIZON CALIBRATION_TOML");
    };
    let kind: PredictorKind =
        serde_json::from_value(serde_json::Value::String(kind.clone())).expect("a predictor");
    let (scenarios, seeds) = match place.strip_prefix("family:") {
        Some(rest) => {
            let (seed, count) = rest.split_once(':').expect("family:FAMILY_SEED:COUNT");
            let family =
                manoeuvre_family(count.parse().expect("count"), seed.parse().expect("seed"));
            (family, 1)
        }
        None => (
            vec![Scenario::builtin(place).expect("a built-in scenario")],
            seeds.parse().expect("seeds"),
        ),
    };
    let calibration = toml::from_str::<Wrapped>(&format!("calibration = {calibration}"))
        .expect("a calibration")
        .calibration;
    calibration.validate().expect("a valid calibration");
    let config = PredictorConfig {
        kind,
        horizon: horizon.parse().expect("horizon"),
        dt: scenarios[0].dt,
        propagation: Propagation::Joint,
        confidence: ConfidenceSchedule::Constant(0.95),
        calibration,
        seed: 0,
    };
    let report = predict_eval_pooled(&scenarios, place, &config, seeds).expect("an evaluation");
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    println!(
        "{}",
        serde_json::json!({
            "coverage": report.coverage,
            "coverage_by_step": report.coverage_by_step.iter().map(|&c| round(c)).collect::<Vec<_>>(),
            "half_width_last": report.half_width_by_step.last(),
            "half_width_step_8": report.half_width_by_step.get(7),
            "rmse": report.rmse_mean,
        })
    );
}
