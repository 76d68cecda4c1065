//! Many seeds of many scenarios in closed loop, in parallel, summarised per scenario.

use std::{
    collections::BTreeMap,
    sync::{
        Mutex,
        atomic::{AtomicUsize, Ordering},
    },
};

use serde::{Deserialize, Serialize};

use crate::{
    closed_loop::{LoopConfig, RunError, RunRecord, run_closed_loop},
    percentiles::Percentiles,
    scenario::Scenario,
};

/// One scenario's summary over its seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioSummary {
    /// Runs (seeds).
    pub runs: usize,
    /// Runs with at least one step in collision.
    pub collision_runs: usize,
    /// The seeds of those runs.
    pub collision_seeds: Vec<u64>,
    /// Smallest exact clearance over all runs \[m\].
    pub min_clearance: f64,
    /// Mean over runs of the run's mean tracking error \[m\].
    pub tracking_error_mean: f64,
    /// Largest run's mean tracking error \[m\].
    pub tracking_error_max: f64,
    /// Mean detour (path length minus straight distance) \[m\].
    pub detour_mean: f64,
    /// Mean over runs of the run's largest lateral deviation from the reference \[m\].
    pub max_deviation_mean: f64,
    /// Largest lateral deviation from the reference over all runs \[m\].
    pub max_deviation_max: f64,
    /// Planner wall time over all periods of all runs \[ms\].
    pub plan_ms: Percentiles,
    /// Mean SCP iterations per period over all periods.
    pub scp_iterations_mean: f64,
    /// Periods per plan status name, over all runs.
    pub statuses: BTreeMap<String, usize>,
    /// Periods whose plan was a fallback.
    pub fallbacks: usize,
    /// Periods in which the loop's recovery mode chose the input.
    pub recoveries: usize,
}

/// What `leapo-sim batch --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchReport {
    /// Predictor name.
    pub predictor: String,
    /// Planner preset name.
    pub planner: String,
    /// Horizon H.
    pub horizon: usize,
    /// The predictors' box calibration (`miss_ratio`, `miss_floor` or `model`).
    pub calibration: String,
    /// Seeds per scenario (0..seeds).
    pub seeds: u64,
    /// Worker threads used (timings depend on it).
    pub threads: usize,
    /// Per scenario name.
    pub scenarios: BTreeMap<String, ScenarioSummary>,
}

/// What one run contributes to its scenario's summary: plain data, so that runs made anywhere
/// (threads, processes, other machines) can be summarised together with [`ScenarioSummary::of`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    /// The run's seed.
    pub seed: u64,
    /// Whether the robot collided at any step.
    pub collided: bool,
    /// Smallest exact clearance over the run \[m\]; ∞ without obstacles (JSON `null`).
    #[serde(deserialize_with = "infinite_if_null")]
    pub min_clearance: f64,
    /// The run's mean tracking error \[m\].
    pub tracking_error_mean: f64,
    /// Path length minus straight distance \[m\].
    pub detour: f64,
    /// The run's largest lateral deviation from the reference \[m\].
    pub max_deviation: f64,
    /// Planner wall time of each period \[ms\].
    pub plan_ms: Vec<f64>,
    /// SCP iterations summed over the periods.
    pub iterations: usize,
    /// Periods per plan status name.
    pub statuses: BTreeMap<String, usize>,
    /// Periods whose plan was a fallback.
    pub fallbacks: usize,
    /// Periods in which the loop's recovery mode chose the input.
    pub recoveries: usize,
}

/// JSON has no ∞: serde_json writes it as `null`, so `null` reads back as ∞.
fn infinite_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

impl RunOutcome {
    /// What `record` contributes.
    pub fn of(record: &RunRecord) -> Self {
        let plans = record.steps.iter().filter_map(|s| s.plan.as_ref());
        let m = &record.metrics;
        Self {
            seed: record.seed,
            collided: m.collided(),
            min_clearance: m.min_clearance,
            tracking_error_mean: m.tracking_error_mean,
            detour: m.detour,
            max_deviation: m.max_deviation,
            plan_ms: plans
                .clone()
                .map(|p| p.solve_time.as_secs_f64() * 1e3)
                .collect(),
            iterations: plans.map(|p| p.iterations).sum(),
            statuses: m.statuses.clone(),
            fallbacks: m.fallbacks,
            recoveries: m.recoveries,
        }
    }
}

fn run_one(
    scenario: &Scenario,
    config: &LoopConfig,
    seed: u64,
    on_record: &(dyn Fn(&RunRecord) + Sync),
) -> Result<RunOutcome, RunError> {
    let record = run_closed_loop(scenario, &config.with_seed(seed))?;
    on_record(&record);
    Ok(RunOutcome::of(&record))
}

impl ScenarioSummary {
    /// The summary of `outcomes` (one scenario's runs, in seed order for `collision_seeds`):
    /// what `leapo-sim batch --json` prints for the scenario.
    pub fn of(outcomes: &[RunOutcome]) -> Self {
        let n = outcomes.len().max(1) as f64;
        let mut statuses = BTreeMap::new();
        for o in outcomes {
            for (k, v) in &o.statuses {
                *statuses.entry(k.clone()).or_insert(0) += v;
            }
        }
        let periods: usize = outcomes.iter().map(|o| o.plan_ms.len()).sum();
        let iterations: usize = outcomes.iter().map(|o| o.iterations).sum();
        Self {
            runs: outcomes.len(),
            collision_runs: outcomes.iter().filter(|o| o.collided).count(),
            collision_seeds: outcomes
                .iter()
                .filter(|o| o.collided)
                .map(|o| o.seed)
                .collect(),
            min_clearance: outcomes
                .iter()
                .map(|o| o.min_clearance)
                .fold(f64::INFINITY, f64::min),
            tracking_error_mean: outcomes.iter().map(|o| o.tracking_error_mean).sum::<f64>() / n,
            tracking_error_max: outcomes
                .iter()
                .map(|o| o.tracking_error_mean)
                .fold(0.0, f64::max),
            detour_mean: outcomes.iter().map(|o| o.detour).sum::<f64>() / n,
            max_deviation_mean: outcomes.iter().map(|o| o.max_deviation).sum::<f64>() / n,
            max_deviation_max: outcomes.iter().map(|o| o.max_deviation).fold(0.0, f64::max),
            plan_ms: Percentiles::of(outcomes.iter().flat_map(|o| o.plan_ms.clone()).collect()),
            scp_iterations_mean: iterations as f64 / periods.max(1) as f64,
            statuses,
            fallbacks: outcomes.iter().map(|o| o.fallbacks).sum(),
            recoveries: outcomes.iter().map(|o| o.recoveries).sum(),
        }
    }
}

/// Runs seeds 0..`seeds` of every scenario with `config` on `threads` worker threads, calling
/// `on_run_done` after each run (for a progress bar).
///
/// The outcome does not depend on `threads` (each run is seeded and independent), apart from
/// the timings, and, should a plan hit the planner's wall-time budget, its status.
///
/// # Errors
/// [`RunError::InvalidOption`] for zero seeds or threads; otherwise the first run's error.
pub fn run_batch(
    scenarios: &[Scenario],
    config: &LoopConfig,
    seeds: u64,
    threads: usize,
    on_run_done: &(dyn Fn() + Sync),
) -> Result<BatchReport, RunError> {
    run_batch_observed(scenarios, config, seeds, threads, on_run_done, &|_| {})
}

/// [`run_batch`], also handing every run's record to `on_record` as it finishes (from the
/// worker thread that ran it, in no particular order), e.g. to collect plot data.
///
/// # Errors
/// As [`run_batch`].
pub fn run_batch_observed(
    scenarios: &[Scenario],
    config: &LoopConfig,
    seeds: u64,
    threads: usize,
    on_run_done: &(dyn Fn() + Sync),
    on_record: &(dyn Fn(&RunRecord) + Sync),
) -> Result<BatchReport, RunError> {
    if seeds == 0 {
        return Err(RunError::InvalidOption {
            option: "--seeds",
            reason: "must be at least 1".into(),
        });
    }
    if threads == 0 {
        return Err(RunError::InvalidOption {
            option: "--threads",
            reason: "must be at least 1".into(),
        });
    }
    for s in scenarios {
        s.validate()?;
    }
    let jobs: Vec<(usize, u64)> = (0..scenarios.len())
        .flat_map(|i| (0..seeds).map(move |seed| (i, seed)))
        .collect();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<RunOutcome, RunError>>>> =
        Mutex::new((0..jobs.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.min(jobs.len()) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(s, seed)) = jobs.get(i) else { break };
                    let outcome = run_one(&scenarios[s], config, seed, on_record);
                    let failed = outcome.is_err();
                    results.lock().expect("no worker panics holding the lock")[i] = Some(outcome);
                    on_run_done();
                    if failed {
                        // Stop handing out work: the batch fails anyway.
                        next.store(jobs.len(), Ordering::Relaxed);
                    }
                }
            });
        }
    });
    let results = results.into_inner().expect("workers finished");
    let mut per_scenario: Vec<Vec<RunOutcome>> = scenarios.iter().map(|_| Vec::new()).collect();
    for ((s, _), r) in jobs.iter().zip(results) {
        match r {
            Some(Ok(o)) => per_scenario[*s].push(o),
            Some(Err(e)) => return Err(e),
            None => {}
        }
    }
    Ok(BatchReport {
        predictor: config.predictor().name().to_string(),
        planner: config.planner_name.clone(),
        horizon: config.horizon(),
        calibration: crate::settings_loader::variant_name(&config.calibration()).to_string(),
        seeds,
        threads,
        scenarios: scenarios
            .iter()
            .zip(&per_scenario)
            .map(|(s, o)| (s.name.clone(), ScenarioSummary::of(o)))
            .collect(),
    })
}
