//! Tests of the closed loop: collision-free runs, reproducibility, recovery, a start in collision.

use leapo_core::{planner::ScpStatus, predictor::Calibration, runtime::RuntimeError};
use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopConfig, PlannerPreset, RunError, RunMetrics, RunRecord, run_closed_loop},
    scenario::Scenario,
};

#[test]
fn circle_seed_0_runs_without_collision() {
    let scenario = Scenario::builtin("circle").unwrap();
    let run = run_closed_loop(&scenario, &untimed(0)).unwrap();
    let m = &run.metrics;
    assert_eq!(run.steps.len(), scenario.steps + 1);
    assert_eq!(m.periods, scenario.steps);
    assert_eq!(m.collision_steps, 0);
    assert!(
        m.min_clearance > 0.0 && m.min_clearance.is_finite(),
        "{m:?}"
    );
    assert!(
        m.tracking_error_mean.is_finite() && m.tracking_error_mean < 6.0,
        "{m:?}"
    );
    // Every period has a plan with a status, the statuses add up, and the obstacle was tracked.
    let plans: Vec<_> = run.steps.iter().filter_map(|s| s.plan.as_ref()).collect();
    assert_eq!(plans.len(), scenario.steps);
    assert_eq!(m.statuses.values().sum::<usize>(), scenario.steps);
    assert!(plans.iter().all(|p| !p.status.name().is_empty()));
    assert!(run.steps.iter().any(|s| s.obstacles[0].tracked));
    // Records keep what the next issue needs: truths, predictions, stats and plan data.
    let tracked = run.steps.iter().find(|s| s.obstacles[0].tracked).unwrap();
    assert_eq!(tracked.planned_obstacles, vec![0]);
    assert_eq!(tracked.obstacles[0].prediction.as_ref().unwrap().len(), 8);
    assert!(tracked.obstacles[0].stats.is_some());
    assert_eq!(tracked.plan.as_ref().unwrap().clearance.len(), 1);
    // The world moved the robot: it starts at the paper's (0, 2, 0, 6) and gets ahead.
    let s0 = run.steps[0].state;
    assert_eq!((s0.x, s0.y, s0.theta, s0.v), (0.0, 2.0, 0.0, 6.0));
    assert!(run.steps.last().unwrap().state.x > 30.0);
}

#[test]
fn a_run_is_reproducible_apart_from_timings() {
    let scenario = Scenario::builtin("sine").unwrap();
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv),
        PlannerPreset::Default,
        8,
        3,
    );
    let a = run_closed_loop(&scenario, &config).unwrap();
    let b = run_closed_loop(&scenario, &config).unwrap();
    let states = |r: &RunRecord| -> Vec<_> { r.steps.iter().map(|s| (s.state, s.input)).collect() };
    assert_eq!(states(&a), states(&b));
    assert_eq!(a.metrics.statuses, b.metrics.statuses);
}

/// The default loop (no wall-time budget, so outcomes do not depend on the machine's load).
fn untimed(seed: u64) -> LoopConfig {
    LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
        PlannerPreset::Default,
        8,
        seed,
    )
}

/// Issue 3: two obstacles converging on the robot at H = 8 are known to be hard (the planner
/// alone cannot keep the margin in some periods); the loop (swerve restarts, recovery mode)
/// gets through without a collision.
#[test]
fn issue_3_converging_obstacles_do_not_collide() {
    let scenario = Scenario::builtin("converging").unwrap();
    let mut flagged = 0;
    for seed in 0..3 {
        let config = untimed(seed);
        assert!(config.settings.recovery);
        let run = run_closed_loop(&scenario, &config).unwrap();
        assert_eq!(
            run.metrics.collision_steps, 0,
            "seed {seed}: {:?}",
            run.metrics
        );
        flagged += run
            .steps
            .iter()
            .filter_map(|s| s.plan.as_ref())
            .filter(|p| !p.ok())
            .count();
    }
    // It is hard: the planner alone cannot keep the margin everywhere (on seed 2 it now can,
    // since the trust-radius fix).
    assert!(flagged > 0, "no period of seeds 0-2 was infeasible");
}

/// Runs `name` with `seed` with and without the recovery mode: without it the run collides,
/// with it the run does not, and the recovery mode acted.
fn recovery_avoids_a_collision(name: &str, seed: u64) -> (RunMetrics, RunMetrics) {
    let scenario = Scenario::builtin(name).unwrap();
    let mut off = untimed(seed);
    off.settings.recovery = false;
    let without = run_closed_loop(&scenario, &off).unwrap().metrics;
    assert!(without.collision_steps > 0, "{name} {seed}: {without:?}");
    assert_eq!(without.recoveries, 0);
    let with = run_closed_loop(&scenario, &untimed(seed)).unwrap().metrics;
    assert_eq!(with.collision_steps, 0, "{name} {seed}: {with:?}");
    assert!(with.recoveries > 0);
    (without, with)
}

/// Issue 3: the recovery mode is what gets sine seed 2 through: without it the planner alone
/// collides. (Seed 19 was the case until the SCP's model measured an overlap; with the one-step
/// manoeuvre test alone, before the sliding-window one, seed 10.)
#[test]
fn issue_3_recovery_avoids_the_sine_collision() {
    let (without, with) = recovery_avoids_a_collision("sine", 2);
    assert!(with.tracking_error_mean < without.tracking_error_mean);
}

/// Issue 3: two obstacles closing in at H = 8, where the planner alone collides and the recovery
/// mode keeps a clearance: scenario 3 (`two`) seed 333, the first of 1000 seeds whose planner
/// alone collides since the SCP's model measured an overlap (before, seed 108; with the one-step
/// manoeuvre test alone seed 17, with the miss floor's boxes `converging` seed 6).
#[test]
fn issue_3_recovery_avoids_the_two_obstacle_collision() {
    let (_, with) = recovery_avoids_a_collision("two", 333);
    assert!(with.min_clearance > 0.5, "{with:?}");
}

#[test]
fn an_obstacle_overlapping_the_start_is_a_typed_error() {
    let mut scenario = Scenario::builtin("circle").unwrap();
    scenario.obstacles[0].start = [1.0, 2.5];
    let err = run_closed_loop(&scenario, &LoopConfig::default()).unwrap_err();
    assert!(
        matches!(err, RunError::StartsInCollision { obstacle: 0, clearance } if clearance < 0.0),
        "{err}"
    );
    assert!(err.to_string().contains("obstacle 0"), "{err}");
}

#[test]
fn bad_loop_settings_are_typed_errors() {
    let scenario = Scenario::builtin("circle").unwrap();
    let mut config = LoopConfig::default();
    config.settings.planner.horizon = 0;
    assert!(matches!(
        run_closed_loop(&scenario, &config),
        Err(RunError::InvalidOption { .. })
    ));
    let mut config = LoopConfig::default();
    config.settings.planner.tracking_weight = [f64::NAN, 1.0];
    // The loop's navigator names the field from its settings' root.
    let err = run_closed_loop(&scenario, &config).unwrap_err();
    assert!(
        matches!(&err, RunError::Core(leapo_core::Error::Runtime(RuntimeError::InvalidSetting(s)))
            if s.field == "planner.tracking_weight"),
        "{err}"
    );
    // A NaN robot start never reaches the planner.
    let mut scenario = scenario;
    scenario.robot_start = Some([0.0, f64::NAN, 0.0, 6.0]);
    let err = run_closed_loop(&scenario, &LoopConfig::default()).unwrap_err();
    assert!(err.to_string().contains("robot_start"), "{err}");
}

#[test]
fn without_an_obstacle_in_range_the_plan_tracks() {
    let mut scenario = Scenario::builtin("circle").unwrap();
    scenario.obstacles[0].start = [500.0, 500.0];
    scenario.steps = 20;
    let run = run_closed_loop(&scenario, &LoopConfig::default()).unwrap();
    assert!(run.metrics.tracking_error_max < 1e-3, "{:?}", run.metrics);
    assert!(
        run.steps
            .iter()
            .filter_map(|s| s.plan.as_ref())
            .all(|p| p.status == ScpStatus::Converged)
    );
}

#[test]
fn simulations_have_no_real_time_budget_so_runs_repeat() {
    let config = LoopConfig::new(
        PredictorKind::Model(leapo_core::predictor::PredictorKind::Gru),
        PlannerPreset::Default,
        8,
        4,
    );
    assert!(config.settings.planner.scp.time_budget_ms.is_infinite());
    let scenario = Scenario::builtin("two").unwrap();
    let a = run_closed_loop(&scenario, &config).unwrap();
    let b = run_closed_loop(&scenario, &config).unwrap();
    let states = |r: &RunRecord| -> Vec<_> { r.steps.iter().map(|s| s.state).collect() };
    assert_eq!(states(&a), states(&b));
    assert_eq!(a.metrics.statuses, b.metrics.statuses);
}

/// The step-H half widths of obstacle 0's boxes, summed over the run's periods.
fn summed_last_half_widths(run: &RunRecord) -> f64 {
    run.steps
        .iter()
        .filter_map(|s| s.obstacles[0].prediction.as_ref())
        .filter_map(|p| p.half_widths().last())
        .map(|d| d.x + d.y)
        .sum()
}

#[test]
fn the_calibration_option_reaches_the_predictors() {
    let dir = std::env::temp_dir().join(format!("leapo-calibration-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let record = dir.join("record.json");
    crate::run_cli([
        "run".as_ref(),
        "circle".as_ref(),
        "--calibration".as_ref(),
        "miss_floor".as_ref(),
        "--no-mcap".as_ref(),
        "--no-plot".as_ref(),
        "--json".as_ref(),
        "--record".as_ref(),
        record.as_os_str(),
    ]);
    let from_cli: RunRecord = serde_json::from_slice(&std::fs::read(&record).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let scenario = Scenario::builtin("circle").unwrap();
    let mut floor = LoopConfig::default();
    floor.settings.predictor = floor
        .settings
        .predictor
        .with_calibration(Calibration::MISS_FLOOR);
    let by_floor = run_closed_loop(&scenario, &floor).unwrap();
    let by_default = run_closed_loop(&scenario, &LoopConfig::default()).unwrap();
    let (cli, floor, default) = (
        summed_last_half_widths(&from_cli),
        summed_last_half_widths(&by_floor),
        summed_last_half_widths(&by_default),
    );
    // The record went through JSON, so equal up to rounding; the default ratio's boxes, widened
    // after every failed manoeuvre test, are wider than the floor's.
    assert!((cli - floor).abs() <= 1e-9 * floor, "{cli} vs {floor}");
    assert!(default > 1.05 * floor, "{floor} vs {default}");
}

#[test]
fn an_unknown_calibration_is_an_error_naming_the_accepted_ones() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(["batch", "--calibration", "miss_rate", "--seeds", "1"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--calibration")
            && stderr.contains("miss_rate")
            && stderr.contains("miss_ratio"),
        "{stderr}"
    );
}

/// A run along a circular reference, the robot on the circle but a fixed arc behind, or a fixed
/// distance outside it: only the second is a lateral deviation.
#[test]
fn max_deviation_is_across_the_reference_not_along_it() {
    use leapo_sim::closed_loop::StepRecord;
    use nalgebra::Vector2;
    let on_circle =
        |angle: f64, radius: f64| Vector2::new(radius * angle.cos(), radius * angle.sin());
    let run = |lag: f64, outside: f64| {
        let steps: Vec<StepRecord> = (0..60)
            .map(|k| {
                let angle = 0.05 * k as f64;
                let p = on_circle(angle - lag, 20.0 + outside);
                StepRecord {
                    step: k,
                    time: 0.1 * k as f64,
                    state: leapo_core::robot::RobotState::new(p.x, p.y, angle, 10.0),
                    reference: on_circle(angle, 20.0),
                    obstacles: Vec::new(),
                    planned_obstacles: Vec::new(),
                    plan: None,
                    input: None,
                    recovery: false,
                }
            })
            .collect();
        RunMetrics::of(&steps)
    };
    let behind = run(0.1, 0.0);
    assert!(behind.tracking_error_max > 1.9, "{behind:?}");
    // The arc's sagitta, 20 (1 − cos 0.1) ≈ 0.1 m, plus at the ends, where the direction of
    // travel is a one-sided difference half a step (0.025 rad) off, 2 m x 0.025.
    assert!(behind.max_deviation < 0.16, "{behind:?}");
    let outside = run(0.0, 0.7);
    assert!((outside.max_deviation - 0.7).abs() < 1e-3, "{outside:?}");
}
