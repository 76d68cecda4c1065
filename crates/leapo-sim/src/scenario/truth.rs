//! Seeded ground-truth obstacle trajectories.

use nalgebra::Vector2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use super::Scenario;

/// Centres of every obstacle at steps 0..=`steps`: p_{k+1} = p_k + τ(v(t_k) + w_k),
/// w_k ~ N(0, σ²I). Obstacle j draws from stream j of a ChaCha8 generator seeded with `seed`,
/// so an obstacle's noise does not change when others are added after it.
pub fn obstacle_trajectories(
    scenario: &Scenario,
    seed: u64,
    steps: usize,
) -> Vec<Vec<Vector2<f64>>> {
    let dt = scenario.dt;
    scenario
        .obstacles
        .iter()
        .enumerate()
        .map(|(j, o)| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(j as u64);
            let mut p = Vector2::new(o.start[0], o.start[1]);
            let mut track = Vec::with_capacity(steps + 1);
            track.push(p);
            for k in 0..steps {
                let w: Vector2<f64> = Vector2::from_fn(|_, _| StandardNormal.sample(&mut rng));
                p += (o.motion.velocity(k as f64 * dt) + w * o.noise_std) * dt;
                track.push(p);
            }
            track
        })
        .collect()
}
