//! Latency of the planner and of a whole control period, on states from scenario 1.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use leapo_benches::{circle_observations, planning_period};
use leapo_core::{
    planner::{Planner, PlannerConfig},
    predictor::{ObstaclePredictor, Predictor, PredictorSettings},
};

/// A step of scenario 1 at which the obstacle closes in on the reference and a plan around it
/// exists with the robot still on its reference (at step 25 the boxes already cover it).
const STEP: usize = 20;

/// One plan, cold (no warm start) and warm (the previous period's plan shifted), for
/// H = 8 and 16 and 1 to 3 obstacles.
fn plan(c: &mut Criterion) {
    let mut group = c.benchmark_group("plan");
    for horizon in [8, 16] {
        for n in 1..=3 {
            let (state, reference, obstacles) = planning_period(STEP, horizon, n);
            let (previous_state, previous_reference, previous_obstacles) =
                planning_period(STEP - 1, horizon, n);
            let config = PlannerConfig {
                horizon,
                ..PlannerConfig::default()
            };
            group.bench_function(format!("cold_h{horizon}_{n}_obstacles"), |b| {
                b.iter_batched(
                    || Planner::new(config).expect("valid config"),
                    |mut planner| {
                        planner
                            .plan(&state, &reference, &obstacles)
                            .expect("valid input")
                    },
                    BatchSize::SmallInput,
                );
            });
            group.bench_function(format!("warm_h{horizon}_{n}_obstacles"), |b| {
                b.iter_batched(
                    || {
                        let mut planner = Planner::new(config).expect("valid config");
                        planner
                            .plan(&previous_state, &previous_reference, &previous_obstacles)
                            .expect("valid input");
                        planner
                    },
                    |mut planner| {
                        planner
                            .plan(&state, &reference, &obstacles)
                            .expect("valid input")
                    },
                    BatchSize::SmallInput,
                );
            });
        }
    }
    group.finish();
}

/// One whole period with one obstacle: observe + predict (LEAP-O predictor, 20 displacements
/// in the window) and a warm-started plan.
fn control_period(c: &mut Criterion) {
    let obs = circle_observations(0, 22);
    let (state, reference, _) = planning_period(STEP, 8, 1);
    c.bench_function("control_period_1_obstacle", |b| {
        b.iter_batched(
            || {
                let mut predictor =
                    ObstaclePredictor::new(PredictorSettings::default()).expect("valid settings");
                for &(t, x) in &obs[..21] {
                    predictor.observe(t, x).expect("finite data");
                }
                let mut planner = Planner::new(PlannerConfig::default()).expect("valid config");
                let previous = predictor.predict().expect("tracked").inflate(2.0);
                planner
                    .plan(&state, &reference, &[previous])
                    .expect("valid input");
                (predictor, planner)
            },
            |(mut predictor, mut planner)| {
                let (t, x) = obs[21];
                predictor.observe(t, x).expect("finite data");
                let obstacle = predictor.predict().expect("tracked").inflate(2.0);
                planner
                    .plan(&state, &reference, &[obstacle])
                    .expect("valid input")
            },
            BatchSize::SmallInput,
        );
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = plan, control_period
}
criterion_main!(benches);
