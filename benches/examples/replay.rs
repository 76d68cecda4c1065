//! Replays the planning periods of closed-loop runs with several planner settings, interleaved in
//! one process, so that they are compared under the same machine load (or, run under
//! `valgrind --tool=callgrind --toggle-collect='*replay::replay*'`, by instruction counts, which
//! do not depend on the load). Every setting plans the same periods: the states, references and
//! predicted obstacles of runs with the default planner and recovery, replayed in order with one
//! planner per run (reset where the run's recovery reset it), warm-starting from its own plans.
//!
//! ```text
//! cargo run --release -j1 -p leapo-benches --example replay -- circle,sine 0..4 default cap10.toml
//! ```
//!
//! Arguments: comma-separated built-in scenarios, a seed range `a..b`, then the settings to
//! compare: `default`, `reference`, or planner TOML files (fields of `PlannerConfig`; missing ones
//! default). Simulations have no wall budget, and neither does the replay.

use std::time::Instant;

use leapo_benches::planner_setting;
use leapo_core::{
    chance::InflatedObstacle,
    planner::{Planner, PlannerConfig},
    robot::RobotState,
};
use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopConfig, PlannerPreset, run_closed_loop},
    scenario::Scenario,
};
use nalgebra::Vector2;

/// One recorded planning period.
struct Period {
    state: RobotState,
    reference: Vec<Vector2<f64>>,
    obstacles: Vec<InflatedObstacle>,
    /// Whether the run's recovery chose the input (and so reset the planner) after this period.
    reset_after: bool,
}

fn record(name: &str, seed: u64) -> Result<Vec<Period>, String> {
    let scenario = Scenario::builtin(name).map_err(|e| e.to_string())?;
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
        PlannerPreset::Default,
        8,
        seed,
    );
    let run = run_closed_loop(&scenario, &config).map_err(|e| e.to_string())?;
    Ok(run
        .steps
        .iter()
        .filter(|s| s.plan.is_some())
        .map(|s| Period {
            state: s.state,
            reference: (1..=run.horizon)
                .map(|i| scenario.reference.at(s.time + i as f64 * run.dt))
                .collect(),
            obstacles: s
                .planned_obstacles
                .iter()
                .filter_map(|&j| {
                    let o = &s.obstacles[j];
                    o.prediction.as_ref().map(|p| p.inflate(o.radius))
                })
                .collect(),
            reset_after: s.recovery,
        })
        .collect())
}

/// What one setting did over all periods.
#[derive(Default)]
struct Outcome {
    ms: Vec<f64>,
    subproblems: Vec<f64>,
    not_ok: usize,
    violation: f64,
    cost: Vec<f64>,
}

#[inline(never)]
fn replay(config: PlannerConfig, run: &[Period], out: &mut Outcome) -> Result<(), String> {
    let mut planner = Planner::new(config).map_err(|e| e.to_string())?;
    for p in run {
        let t = Instant::now();
        let plan = planner
            .plan(&p.state, &p.reference, &p.obstacles)
            .map_err(|e| e.to_string())?;
        out.ms.push(t.elapsed().as_secs_f64() * 1e3);
        out.subproblems.push(plan.iterations as f64);
        out.not_ok += usize::from(!plan.ok());
        out.violation += plan.max_violation;
        out.cost.push(plan.cost);
        if p.reset_after {
            planner.reset();
        }
    }
    Ok(())
}

/// The `q` quantile (nearest rank) of `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scenarios, seeds, settings @ ..] = args.as_slice() else {
        return Err("usage: replay SCENARIOS A..B SETTING...".into());
    };
    let (a, b) = seeds.split_once("..").ok_or("seeds: a..b")?;
    let seeds = a.parse::<u64>().map_err(|e| e.to_string())?
        ..b.parse::<u64>().map_err(|e| e.to_string())?;
    let configs = settings
        .iter()
        .map(|s| planner_setting(s))
        .collect::<Result<Vec<_>, _>>()?;
    if configs.is_empty() {
        return Err("no setting to replay".into());
    }
    let mut runs = Vec::new();
    for name in scenarios.split(',') {
        for seed in seeds.clone() {
            runs.push(record(name, seed)?);
        }
    }
    let mut outcomes: Vec<Outcome> = configs.iter().map(|_| Outcome::default()).collect();
    // Rotate the order per run so that no setting always runs first (caches, frequency steps).
    for (r, run) in runs.iter().enumerate() {
        for k in 0..configs.len() {
            let v = (k + r) % configs.len();
            replay(configs[v], run, &mut outcomes[v])?;
        }
    }
    // REPLAY_DUMP=PREFIX writes each setting's per-period costs to PREFIX.<k>
    // (one line per period), for comparing builds period by period.
    if let Ok(prefix) = std::env::var("REPLAY_DUMP") {
        for (k, o) in outcomes.iter().enumerate() {
            let lines: String = o.cost.iter().map(|c| format!("{c}\n")).collect();
            std::fs::write(format!("{prefix}.{k}"), lines).map_err(|e| e.to_string())?;
        }
    }
    let first_cost = outcomes[0].cost.clone();
    println!(
        "{:>20} {:>6} {:>8} {:>8} {:>8} {:>6} {:>6} {:>6} {:>7} {:>9} {:>10} {:>9}",
        "setting",
        "plans",
        "ms med",
        "ms p99",
        "ms max",
        "sp/pl",
        "sp p99",
        "sp max",
        "not ok",
        "viol sum",
        "cost mean",
        "dcost"
    );
    for (name, o) in settings.iter().zip(&outcomes) {
        let n = o.ms.len() as f64;
        // Cost change against the first setting, relative, mean over periods.
        let dcost = o
            .cost
            .iter()
            .zip(&first_cost)
            .map(|(c, c0)| (c - c0) / c0.abs().max(1.0))
            .sum::<f64>()
            / n;
        println!(
            "{name:>20} {:>6} {:>8.3} {:>8.2} {:>8.2} {:>6.2} {:>6} {:>6} {:>7} {:>9.3} {:>10.4} {:>+9.4}",
            o.ms.len(),
            quantile(&o.ms, 0.5),
            quantile(&o.ms, 0.99),
            quantile(&o.ms, 1.0),
            o.subproblems.iter().sum::<f64>() / n,
            quantile(&o.subproblems, 0.99),
            quantile(&o.subproblems, 1.0),
            o.not_ok,
            o.violation,
            o.cost.iter().sum::<f64>() / n,
            dcost
        );
    }
    Ok(())
}
