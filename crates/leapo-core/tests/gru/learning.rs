//! Online learning of a turning obstacle: the circle obstacle of the paper.

use std::time::Instant;

use leapo_core::gru::{GruSettings, OnlineGru};
use nalgebra::Vector2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

const DT: f64 = 0.1;
const WINDOW: usize = 60;
const FIRST_WINDOW: usize = 9;
const WARM_UP_UPDATES: usize = 40;
const EVALUATIONS: usize = 40;
const HORIZON: usize = 8;

/// v(t) = (5 cos(π t / 4), 5 sin(π t / 4)) m/s.
fn velocity(t: f64) -> Vector2<f64> {
    let w = std::f64::consts::FRAC_PI_4;
    5.0 * Vector2::new((w * t).cos(), (w * t).sin())
}

/// z_k = dt (v(t_k) + w_k) with w_k ~ N(0, I).
fn noisy_displacements(len: usize, seed: u64) -> Vec<Vector2<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..len)
        .map(|k| {
            let w = Vector2::new(
                StandardNormal.sample(&mut rng),
                StandardNormal.sample(&mut rng),
            );
            DT * (velocity(k as f64 * DT) + w)
        })
        .collect()
}

/// Sum over horizons 1..=8 of squared position errors of `predicted`
/// displacements against the noise-free ones from step `n` on.
fn squared_position_errors(predicted: &[Vector2<f64>], n: usize) -> f64 {
    let (mut pos, mut truth, mut sum) = (Vector2::zeros(), Vector2::zeros(), 0.0);
    for (m, p) in predicted.iter().enumerate() {
        pos += p;
        truth += DT * velocity((n + m) as f64 * DT);
        sum += (pos - truth).norm_squared();
    }
    sum
}

struct Outcome {
    gru_rmse: f64,
    constant_velocity_rmse: f64,
    seconds_per_update: f64,
}

/// Updates once per new displacement on the last ≤ 60, starting from 9;
/// after 40 updates, scores the 8-step rollout at each of 40 further steps.
fn run(settings: &GruSettings, seeds: u64) -> Outcome {
    let (mut gru_se, mut cv_se, mut count) = (0.0, 0.0, 0);
    let (mut seconds, mut updates) = (0.0, 0);
    for seed in 0..seeds {
        let z = noisy_displacements(FIRST_WINDOW + WARM_UP_UPDATES + EVALUATIONS, 100 + seed);
        let mut gru = OnlineGru::new(GruSettings {
            seed,
            ..settings.clone()
        })
        .expect("valid settings");
        for (done, n) in (FIRST_WINDOW..z.len()).enumerate() {
            let window = &z[n.saturating_sub(WINDOW)..n];
            let start = Instant::now();
            gru.update(window).expect("finite data");
            seconds += start.elapsed().as_secs_f64();
            updates += 1;
            if done + 1 < WARM_UP_UPDATES {
                continue;
            }
            let rollout = gru.rollout(window, HORIZON).expect("finite data");
            assert_eq!(rollout.len(), HORIZON);
            let cv = window[window.len() - 3..].iter().sum::<Vector2<f64>>() / 3.0;
            gru_se += squared_position_errors(&rollout, n);
            cv_se += squared_position_errors(&[cv; HORIZON], n);
            count += HORIZON;
        }
        assert!(gru.last_loss().is_some_and(f64::is_finite));
    }
    Outcome {
        gru_rmse: (gru_se / count as f64).sqrt(),
        constant_velocity_rmse: (cv_se / count as f64).sqrt(),
        seconds_per_update: seconds / updates as f64,
    }
}

#[test]
fn learns_the_turning_motion_online() {
    let settings = GruSettings::default();
    let outcome = run(&settings, 6);
    println!(
        "8-step rollout position RMSE: GRU {:.3} m, constant velocity {:.3} m; {:.0} µs per update",
        outcome.gru_rmse,
        outcome.constant_velocity_rmse,
        outcome.seconds_per_update * 1e6
    );
    assert!(
        outcome.gru_rmse < 0.85 * outcome.constant_velocity_rmse,
        "GRU {:.3} m vs constant velocity {:.3} m",
        outcome.gru_rmse,
        outcome.constant_velocity_rmse
    );
}

#[test]
fn an_untrained_network_does_not_pass_the_bar() {
    // Guards the learning test: the bar is not met without learning.
    let settings = GruSettings {
        learning_rate: 1e-7,
        ..GruSettings::default()
    };
    let outcome = run(&settings, 2);
    assert!(outcome.gru_rmse >= 0.85 * outcome.constant_velocity_rmse);
}
