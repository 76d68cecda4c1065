//! Tests of the batch: reproducible whatever the threads, its JSON, zero seeds refused.

use std::{process::Command, sync::atomic::AtomicUsize};

use leapo_sim::{
    PredictorKind,
    batch::{RunOutcome, ScenarioSummary, run_batch},
    closed_loop::{LoopConfig, PlannerPreset, run_closed_loop},
    scenario::Scenario,
};
use serde_json::Value;

fn small_batch(threads: usize) -> Value {
    let scenarios = vec![
        Scenario::builtin("circle").unwrap(),
        Scenario::builtin("head_on").unwrap(),
    ];
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        PlannerPreset::Default,
        8,
        0,
    );
    let done = AtomicUsize::new(0);
    let report = run_batch(&scenarios, &config, 2, threads, &|| {
        done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(done.into_inner(), 4);
    serde_json::to_value(report).unwrap()
}

fn without_timings(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("threads");
    for s in v["scenarios"].as_object_mut().unwrap().values_mut() {
        s.as_object_mut().unwrap().remove("plan_ms");
    }
    v
}

#[test]
fn batch_is_reproducible_whatever_the_threads() {
    let a = small_batch(2);
    let b = small_batch(1);
    assert_eq!(without_timings(a), without_timings(b));
}

#[test]
fn batch_json_from_the_command_line_has_the_fields() {
    let out = crate::run_cli([
        "batch",
        "--scenario",
        "circle,sine",
        "--seeds",
        "2",
        "--predictor",
        "cv",
        "--calibration",
        "miss_floor",
        "--json",
    ]);
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["calibration"], "miss_floor");
    let scenarios = v["scenarios"].as_object().unwrap();
    assert_eq!(scenarios.len(), 2);
    for (name, s) in scenarios {
        assert_eq!(s["runs"], 2, "{name}");
        assert!(s["collision_runs"].as_u64().unwrap() <= 2);
        assert!(s["min_clearance"].as_f64().unwrap().is_finite());
        assert!(s["tracking_error_mean"].as_f64().unwrap().is_finite());
        let ms = &s["plan_ms"];
        let (med, p99, max) = (
            ms["median"].as_f64().unwrap(),
            ms["p99"].as_f64().unwrap(),
            ms["max"].as_f64().unwrap(),
        );
        assert!(0.0 < med && med <= p99 && p99 <= max, "{ms}");
        assert!(s["scp_iterations_mean"].as_f64().unwrap() >= 1.0);
        let statuses = s["statuses"].as_object().unwrap();
        let periods: u64 = statuses.values().map(|c| c.as_u64().unwrap()).sum();
        assert_eq!(periods, 2 * 70);
        assert!(s["fallbacks"].is_u64());
    }
}

#[test]
fn zero_seeds_is_an_error_not_an_empty_report() {
    let out = Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["batch", "--seeds", "0", "--json"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--seeds"));
}

fn without_plan_ms(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("plan_ms");
    v
}

#[test]
fn outcomes_sent_as_json_summarise_as_the_batch_does() {
    // What `leapo.batch` does: each run elsewhere, its outcome as JSON, the summary here.
    let scenario = Scenario::builtin("head_on").unwrap();
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        PlannerPreset::Default,
        8,
        0,
    );
    let outcomes: Vec<RunOutcome> = (0..3)
        .map(|seed| {
            let record = run_closed_loop(&scenario, &config.with_seed(seed)).unwrap();
            let json = serde_json::to_string(&RunOutcome::of(&record)).unwrap();
            serde_json::from_str(&json).unwrap()
        })
        .collect();
    assert_eq!(
        outcomes.iter().map(|o| o.seed).collect::<Vec<_>>(),
        [0, 1, 2]
    );
    let report = run_batch(std::slice::from_ref(&scenario), &config, 3, 2, &|| {}).unwrap();
    let summary = ScenarioSummary::of(&outcomes);
    assert_eq!(summary.runs, 3);
    assert_eq!(
        without_plan_ms(serde_json::to_value(&summary).unwrap()),
        without_plan_ms(serde_json::to_value(&report.scenarios["head_on"]).unwrap())
    );
}

#[test]
fn an_infinite_clearance_survives_json() {
    // Without obstacles the clearance is ∞, which JSON writes as null.
    let mut scenario = Scenario::builtin("circle").unwrap();
    scenario.obstacles.clear();
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        PlannerPreset::Default,
        8,
        0,
    );
    let outcome = RunOutcome::of(&run_closed_loop(&scenario, &config).unwrap());
    assert_eq!(outcome.min_clearance, f64::INFINITY);
    let json = serde_json::to_value(&outcome).unwrap();
    assert!(json["min_clearance"].is_null());
    let back: RunOutcome = serde_json::from_value(json).unwrap();
    assert_eq!(back, outcome);
    assert_eq!(ScenarioSummary::of(&[back]).min_clearance, f64::INFINITY);
}
