use std::{process::Command, sync::atomic::AtomicUsize};

use leapo_sim::{
    PredictorKind,
    batch::run_batch,
    closed_loop::{LoopConfig, PlannerPreset},
    scenario::Scenario,
};
use serde_json::Value;

fn small_batch(threads: usize) -> Value {
    let scenarios = vec![
        Scenario::builtin("circle").unwrap(),
        Scenario::builtin("head_on").unwrap(),
    ];
    let config = LoopConfig::new(PredictorKind::Cv, PlannerPreset::Default, 8, 0);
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
    let out = Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args([
            "batch",
            "--scenario",
            "circle,sine",
            "--seeds",
            "2",
            "--predictor",
            "cv",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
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
