//! Plan latency at pedestrian scale with 1, 10, 20 and 50 people (`crowd_period`): each plan is
//! the next period's, warm from a plan of the period before on the same seeded scene (the
//! `iter_batched` setup draws the scenes in turn from 32). The default K exact obstacles
//! ([`PlannerConfig::exact_obstacles`]), and for 50 people also other K and every obstacle
//! exact (the planner before the half-planes).
//!
//! Criterion reports its estimates per case; this bench also times every plan on its own and
//! prints, per case, the median and 99th percentile and their ratios to one person's, from the
//! same run (issue 23's target: the 50-person median at most 2x one person's).
//!
//! [`PlannerConfig::exact_obstacles`]: leapo_core::planner::PlannerConfig::exact_obstacles

use std::{cell::Cell, time::Instant};

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use leapo_benches::crowd_period;
use leapo_core::planner::Planner;

const SCENES: u64 = 32;
/// (people, K): `None` is the default K, `usize::MAX` every obstacle exact.
const CASES: [(usize, Option<usize>); 8] = [
    (1, None),
    (10, None),
    (20, None),
    (50, None),
    (50, Some(2)),
    (50, Some(5)),
    (50, Some(10)),
    (50, Some(usize::MAX)),
];

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
}

fn crowd(c: &mut Criterion) {
    let mut group = c.benchmark_group("crowd_plan");
    let mut times: Vec<(String, Vec<f64>)> = Vec::new();
    for (n, k) in CASES {
        let name = match k {
            None => format!("{n}_people"),
            Some(usize::MAX) => format!("{n}_people_all_exact"),
            Some(k) => format!("{n}_people_k{k}"),
        };
        let seed = Cell::new(0u64);
        let mut samples = Vec::new();
        group.bench_function(&name, |b| {
            b.iter_batched(
                || {
                    let scene = seed.get() % SCENES;
                    seed.set(scene + 1);
                    let (mut cfg, state, reference, people) = crowd_period(scene, n, 0);
                    cfg.exact_obstacles = k.unwrap_or(cfg.exact_obstacles);
                    let mut planner = Planner::new(cfg).expect("valid config");
                    planner
                        .plan(&state, &reference, &people)
                        .expect("valid input");
                    (planner, crowd_period(scene, n, 1))
                },
                |(mut planner, (_, state, reference, people))| {
                    let t0 = Instant::now();
                    let plan = planner
                        .plan(&state, &reference, &people)
                        .expect("valid input");
                    samples.push(t0.elapsed().as_secs_f64() * 1e3);
                    plan
                },
                BatchSize::SmallInput,
            );
        });
        times.push((name, samples));
    }
    group.finish();
    for (_, s) in &mut times {
        s.sort_by(f64::total_cmp);
    }
    let (base_median, base_p99) = (quantile(&times[0].1, 0.5), quantile(&times[0].1, 0.99));
    eprintln!(
        "case | plans timed | median ms | p99 ms | median / 1 person | p99 / 1 person's median"
    );
    for (name, s) in &times {
        let (median, p99) = (quantile(s, 0.5), quantile(s, 0.99));
        eprintln!(
            "{name} | {} | {median:.3} | {p99:.3} | {:.2} | {:.2} (p99 / 1 person's p99: {:.2})",
            s.len(),
            median / base_median,
            p99 / base_median,
            p99 / base_p99
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(4));
    targets = crowd
}
criterion_main!(benches);
