//! Cost of the recovery mode's check per period: a plan that keeps the margin scored over the
//! look-ahead with every continuation and manoeuvre (`check_ok_plans`), against skipping it.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use leapo_benches::planning_period;
use leapo_core::{
    planner::{Planner, PlannerConfig},
    runtime::{Recovery, RecoverySettings},
};

/// Scenario 1's step at which the obstacle closes in and a plan that keeps the margin exists.
const STEP: usize = 20;

fn recovery(c: &mut Criterion) {
    let mut group = c.benchmark_group("recovery");
    for n in [1, 3] {
        let (state, reference, obstacles) = planning_period(STEP, 8, n);
        let config = PlannerConfig::default();
        let mut planner = Planner::new(config).expect("valid config");
        let plan = planner
            .plan(&state, &reference, &obstacles)
            .expect("valid input");
        assert!(plan.ok(), "the bench needs a plan that keeps the margin");
        // The reference continued at its last step's velocity beyond H.
        let (last, before) = (
            reference[reference.len() - 1],
            reference[reference.len() - 2],
        );
        let reference_at = |i: usize| {
            reference
                .get(i - 1)
                .copied()
                .unwrap_or_else(|| last + (last - before) * (i - reference.len()) as f64)
        };
        for check_ok_plans in [false, true] {
            let settings = RecoverySettings {
                check_ok_plans,
                ..RecoverySettings::default()
            };
            let name = format!(
                "{}_{n}_obstacles",
                if check_ok_plans { "check" } else { "skip" }
            );
            group.bench_function(name, |b| {
                b.iter_batched(
                    || Recovery::new(settings),
                    |mut recovery| {
                        recovery.choose(&config, &state, &plan, &obstacles, reference_at)
                    },
                    BatchSize::SmallInput,
                );
            });
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = recovery
}
criterion_main!(benches);
