//! The human-readable summaries the subcommands print without `--json`.

use std::{path::Path, time::Duration};

use leapo_sim::{
    batch::BatchReport,
    closed_loop::RunRecord,
    mcap_log::LogSummary,
    predict_eval::{PredictEvalReport, TABLE_STEPS},
};

/// `value` as one line of JSON: what `--json` prints.
pub fn print_json(value: &impl serde::Serialize) {
    println!(
        "{}",
        serde_json::to_string(value).expect("reports and metrics serialise")
    );
}

fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.3}"))
}

/// A duration in milliseconds.
pub fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

pub fn print_predict_eval(r: &PredictEvalReport) {
    println!(
        "predict-eval: scenario {}, predictor {}, propagation {}, calibration {}, confidence {}, {} seeds, H = {}",
        r.scenario, r.predictor, r.propagation, r.calibration, r.confidence, r.seeds, r.horizon
    );
    println!();
    let header: Vec<String> = TABLE_STEPS.iter().map(|k| format!("{k:>7}")).collect();
    println!("  RMSE [m] at step {}   mean", header.join(""));
    let row: Vec<String> = TABLE_STEPS
        .iter()
        .map(|k| format!("{:>7}", fmt(r.rmse_at[&k.to_string()])))
        .collect();
    println!(
        "                   {} {:>6}",
        row.join(""),
        fmt(r.rmse_at_mean)
    );
    println!();
    println!(
        "  mean RMSE over all {} predictions: {} m",
        r.predictions,
        fmt(r.rmse_mean)
    );
    println!(
        "  coverage of the {:.0}% boxes: {:.3}",
        100.0 * r.confidence,
        r.coverage
    );
    let by_step: Vec<String> = r
        .coverage_by_step
        .iter()
        .map(|c| format!("{c:.3}"))
        .collect();
    println!("  coverage by horizon step: {}", by_step.join(" "));
    println!(
        "  update + predict: median {:.1} us, p99 {:.1} us",
        r.update_us.median, r.update_us.p99
    );
}

pub fn print_run(run: &RunRecord) {
    let m = &run.metrics;
    println!(
        "run: scenario {}, seed {}, predictor {}, planner {}, H = {}, {} periods",
        run.scenario, run.seed, run.predictor, run.planner, run.horizon, m.periods
    );
    println!("  collisions: {} steps", m.collision_steps);
    println!("  min clearance: {:.3} m", m.min_clearance);
    println!(
        "  tracking error: mean {:.3} m, max {:.3} m; detour {:.3} m, max lateral deviation {:.3} m",
        m.tracking_error_mean, m.tracking_error_max, m.detour, m.max_deviation
    );
    println!(
        "  planner time: median {:.2} ms, p99 {:.2} ms, max {:.2} ms",
        m.plan_ms.median, m.plan_ms.p99, m.plan_ms.max
    );
    println!("  SCP iterations: mean {:.2}", m.scp_iterations_mean);
    let statuses: Vec<String> = m.statuses.iter().map(|(k, v)| format!("{k} {v}")).collect();
    println!("  statuses: {}", statuses.join(", "));
    println!(
        "  fallbacks: {}, recovery periods: {}",
        m.fallbacks, m.recoveries
    );
}

pub fn print_log(path: &Path, s: &LogSummary, run_time: Duration) {
    println!(
        "  log: {} ({} messages on {} channels, {:.1} KB), written in {:.1} ms = {:.2}% of the run's time",
        path.display(),
        s.messages,
        s.channels,
        s.bytes as f64 / 1e3,
        ms(s.write_time),
        100.0 * s.write_time.as_secs_f64() / run_time.as_secs_f64().max(1e-12)
    );
}

pub fn print_batch(r: &BatchReport) {
    println!(
        "batch: predictor {}, planner {}, H = {}, {} seeds, {} threads",
        r.predictor, r.planner, r.horizon, r.seeds, r.threads
    );
    println!(
        "  {:<12} {:>5} {:>9} {:>9} {:>9} {:>23} {:>6} {:>9} {:>9}",
        "scenario",
        "runs",
        "coll.runs",
        "min clr",
        "track err",
        "plan ms med/p99/max",
        "iters",
        "fallbacks",
        "recovery"
    );
    for (name, s) in &r.scenarios {
        println!(
            "  {:<12} {:>5} {:>9} {:>9.3} {:>9.3} {:>7.2}/{:>7.2}/{:>7.2} {:>6.2} {:>9} {:>9}",
            name,
            s.runs,
            s.collision_runs,
            s.min_clearance,
            s.tracking_error_mean,
            s.plan_ms.median,
            s.plan_ms.p99,
            s.plan_ms.max,
            s.scp_iterations_mean,
            s.fallbacks,
            s.recoveries
        );
    }
}
