//! Tests of `predictor` (mirrors `src/predictor/`).

mod calibration;
mod constant_velocity;
mod coordinated_turn;
mod linear_dynamics;
mod no_panic;
mod obstacle_predictor;
mod predictor_bank;
mod predictor_choice;
mod propagation;

use nalgebra::Vector2;

/// Positions every 0.1 s from (18, −10) whose displacements are `velocity` at each step's start.
fn track(velocity: impl Fn(f64) -> Vector2<f64>, steps: usize) -> Vec<Vector2<f64>> {
    let mut p = Vector2::new(18.0, -10.0);
    let mut out = vec![p];
    for k in 0..steps {
        p += velocity(0.1 * k as f64) * 0.1;
        out.push(p);
    }
    out
}
