//! Inputs for the criterion benchmarks, taken from states that occur in the paper's scenarios.

use leapo_sim::scenario::{Scenario, obstacle_trajectories};
use nalgebra::Vector2;

/// The first `n + 1` observed centres (time, position) of scenario 1's obstacle, seed `seed`,
/// from the step at which it is first detected: the data a predictor holds `n` steps in.
pub fn circle_observations(seed: u64, n: usize) -> Vec<(f64, Vector2<f64>)> {
    let scenario = Scenario::builtin("circle").expect("built-in scenario");
    let track = &obstacle_trajectories(&scenario, seed, scenario.steps + n)[0];
    let first = (0..track.len())
        .find(|&k| {
            let robot = scenario.reference.at(k as f64 * scenario.dt);
            (track[k] - robot).norm() <= scenario.detection_range
        })
        .unwrap_or(0);
    (first..=first + n)
        .map(|k| (k as f64 * scenario.dt, track[k]))
        .collect()
}
