//! Latency of the prediction stages, on data from scenario 1.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use leapo_benches::circle_observations;
use leapo_core::{
    gp::{GpFitter, GpSettings, PriorMean},
    gru::{GruSettings, OnlineGru},
    predictor::{MeanFunction, ObstaclePredictor, Predictor, PredictorSettings},
};

/// One GP update as it happens every period: both axes refitted, warm-started from the fit one
/// measurement earlier, then the posterior over the horizon.
fn gp_update(c: &mut Criterion) {
    let mut group = c.benchmark_group("gp_update_both_axes");
    for n in [10, 30, 60] {
        let obs = circle_observations(0, n + 1);
        let dt = 0.1;
        let velocities: Vec<[f64; 2]> = obs
            .windows(2)
            .map(|w| {
                let v = (w[1].1 - w[0].1) / dt;
                [v.x, v.y]
            })
            .collect();
        let times: Vec<f64> = obs.iter().map(|o| o.0).take(n + 1).collect();
        let future: Vec<f64> = (0..8).map(|i| times[n] + i as f64 * dt).collect();
        group.bench_function(format!("{n}_points"), |b| {
            b.iter_batched(
                || {
                    // Warm start: the fitters as they were after the previous measurement.
                    let fitter = GpFitter::new(GpSettings::default()).expect("valid settings");
                    let mut fitters = [fitter.clone(), fitter];
                    for (a, f) in fitters.iter_mut().enumerate() {
                        let y: Vec<f64> = velocities[..n - 1].iter().map(|v| v[a]).collect();
                        f.fit(&times[..n - 1], &y, PriorMean::FittedConstant)
                            .expect("fit");
                    }
                    fitters
                },
                |mut fitters| {
                    for (a, f) in fitters.iter_mut().enumerate() {
                        let y: Vec<f64> = velocities[..n].iter().map(|v| v[a]).collect();
                        let (posterior, _) = f
                            .fit(&times[..n], &y, PriorMean::FittedConstant)
                            .expect("fit");
                        std::hint::black_box((
                            posterior.mean(&future),
                            posterior.covariance(&future),
                        ));
                    }
                },
                BatchSize::SmallInput,
            );
        });
    }
    group.finish();
}

/// A whole predictor update (GP refit on both axes, GRU training step, rollout) plus prediction,
/// with `n` displacements already in the window.
fn predictor_update(c: &mut Criterion) {
    let mut group = c.benchmark_group("predictor_update");
    for (name, mean) in [
        ("lds", MeanFunction::LinearDynamics),
        ("gru", MeanFunction::Gru),
        ("gp_constant_mean", MeanFunction::Constant),
    ] {
        for n in [30, 60] {
            let obs = circle_observations(0, n + 1);
            group.bench_function(format!("{name}_{n}_points"), |b| {
                b.iter_batched(
                    || {
                        let settings = PredictorSettings {
                            mean,
                            ..PredictorSettings::default()
                        };
                        let mut p = ObstaclePredictor::new(settings).expect("valid settings");
                        for &(t, x) in &obs[..=n] {
                            p.observe(t, x).expect("finite data");
                        }
                        p
                    },
                    |mut p| {
                        let (t, x) = obs[n + 1];
                        p.observe(t, x).expect("finite data");
                        std::hint::black_box(p.predict().expect("prediction"));
                    },
                    BatchSize::SmallInput,
                );
            });
        }
    }
    group.finish();
}

/// One online GRU training step (5 epochs of BPTT + Adam on a 60-displacement window) and an
/// 8-step rollout, on scenario 1's displacements.
fn gru(c: &mut Criterion) {
    let obs = circle_observations(0, 61);
    let window: Vec<_> = obs.windows(2).map(|w| w[1].1 - w[0].1).collect();
    let trained = {
        let mut g = OnlineGru::new(GruSettings::default()).expect("valid settings");
        for n in 9..window.len() {
            g.update(&window[..n]).expect("finite data");
        }
        g
    };
    c.bench_function("gru_training_step_60", |b| {
        b.iter_batched(
            || trained.clone(),
            |mut g| g.update(&window).expect("finite data"),
            BatchSize::SmallInput,
        );
    });
    c.bench_function("gru_rollout_8", |b| {
        b.iter(|| trained.rollout(&window, 8).expect("finite data"));
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = gp_update, gru, predictor_update
}
criterion_main!(benches);
