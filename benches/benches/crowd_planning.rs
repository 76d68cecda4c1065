//! Plan latency at pedestrian scale with 1, 5, 10, 20 and 30 people (`crowd_period`): 32
//! seeded scenes per count, each planner warm on its own scene, cycled through.
//!
//! Criterion reports the mean per plan; this bench also times every plan on its own and prints,
//! per count, the median and 99th percentile and their ratios to one person's, from the same run.

use std::{cell::RefCell, time::Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use leapo_benches::crowd_period;
use leapo_core::planner::Planner;

const SCENES: u64 = 32;
const COUNTS: [usize; 5] = [1, 5, 10, 20, 30];

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
}

fn crowd(c: &mut Criterion) {
    let mut group = c.benchmark_group("crowd_plan");
    let times: RefCell<Vec<(usize, Vec<f64>)>> = RefCell::new(Vec::new());
    for n in COUNTS {
        let mut scenes: Vec<_> = (0..SCENES)
            .map(|seed| {
                let (cfg, state, reference, people) = crowd_period(seed, n);
                let mut planner = Planner::new(cfg).expect("valid config");
                planner
                    .plan(&state, &reference, &people)
                    .expect("valid input");
                (planner, state, reference, people)
            })
            .collect();
        let mut samples = Vec::new();
        group.bench_function(format!("{n}_people"), |b| {
            b.iter_custom(|iters| {
                let mut total = std::time::Duration::ZERO;
                for k in 0..iters {
                    let (planner, state, reference, people) = &mut scenes[(k % SCENES) as usize];
                    let t0 = Instant::now();
                    let plan = planner
                        .plan_after(0, state, reference, people)
                        .expect("valid input");
                    let dt = t0.elapsed();
                    std::hint::black_box(plan);
                    total += dt;
                    samples.push(dt.as_secs_f64() * 1e3);
                }
                total
            });
        });
        times.borrow_mut().push((n, samples));
    }
    group.finish();
    let mut times = times.into_inner();
    for (_, s) in &mut times {
        s.sort_by(f64::total_cmp);
    }
    let (base_median, base_p99) = (quantile(&times[0].1, 0.5), quantile(&times[0].1, 0.99));
    eprintln!(
        "people | plans timed | median ms | p99 ms | median / 1 person | p99 / 1 person's median"
    );
    for (n, s) in &times {
        let (median, p99) = (quantile(s, 0.5), quantile(s, 0.99));
        eprintln!(
            "{n} | {} | {median:.3} | {p99:.3} | {:.2} | {:.2} (p99 / 1 person's p99: {:.2})",
            s.len(),
            median / base_median,
            p99 / base_median,
            p99 / base_p99
        );
    }
}

criterion_group!(benches, crowd);
criterion_main!(benches);
