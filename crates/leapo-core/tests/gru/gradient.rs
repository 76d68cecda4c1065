//! BPTT gradients against finite differences.

use leapo_core::gru::{GruError, GruNetwork};
use nalgebra::Vector2;
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A network with every parameter redrawn at random, so no block is left
/// at zero (W_o starts at zero with a residual output) and all paths of the
/// gradient are exercised.
fn random_network(hidden: usize, dense: usize, residual: bool, seed: u64) -> GruNetwork {
    let mut net = GruNetwork::new(hidden, dense, residual, seed).expect("valid sizes");
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9);
    for p in net.params_mut() {
        *p = rng.random_range(-0.8..0.8);
    }
    net
}

fn random_sequence(len: usize, seed: u64) -> Vec<Vector2<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..len)
        .map(|_| Vector2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5)))
        .collect()
}

fn loss(net: &GruNetwork, inputs: &[Vector2<f64>], targets: &[Vector2<f64>]) -> f64 {
    let mut grad = vec![0.0; net.num_params()];
    net.loss_and_gradient(inputs, targets, &mut grad)
        .expect("lengths agree")
}

/// Fourth-order central difference (error O(h⁴)), so the comparison is
/// limited by rounding, not truncation.
fn numerical_gradient(
    net: &GruNetwork,
    inputs: &[Vector2<f64>],
    targets: &[Vector2<f64>],
    h: f64,
) -> Vec<f64> {
    let mut probe = net.clone();
    (0..net.num_params())
        .map(|i| {
            let at = |delta: f64, probe: &mut GruNetwork| {
                probe.params_mut()[i] = net.params()[i] + delta;
                loss(probe, inputs, targets)
            };
            let g = (-at(2.0 * h, &mut probe) + 8.0 * at(h, &mut probe) - 8.0 * at(-h, &mut probe)
                + at(-2.0 * h, &mut probe))
                / (12.0 * h);
            probe.params_mut()[i] = net.params()[i];
            g
        })
        .collect()
}

/// Largest |a − n| / max(|a|, |n|, floor) over all parameters.
fn max_relative_error(analytic: &[f64], numeric: &[f64], floor: f64) -> (f64, usize) {
    analytic
        .iter()
        .zip(numeric)
        .enumerate()
        .map(|(i, (a, n))| ((a - n).abs() / a.abs().max(n.abs()).max(floor), i))
        .fold((0.0, 0), |best, e| if e.0 > best.0 { e } else { best })
}

fn check(hidden: usize, dense: usize, residual: bool, len: usize, seed: u64, tol: f64) {
    let net = random_network(hidden, dense, residual, seed);
    let inputs = random_sequence(len, seed + 1);
    let targets = random_sequence(len, seed + 2);
    let mut grad = vec![0.0; net.num_params()];
    let l = net
        .loss_and_gradient(&inputs, &targets, &mut grad)
        .expect("lengths agree");
    assert!(l.is_finite() && l > 0.0);
    let numeric = numerical_gradient(&net, &inputs, &targets, 1e-3);
    // The floor only matters for gradients below 1e-6, where relative
    // error is dominated by rounding in the finite difference.
    let (err, at) = max_relative_error(&grad, &numeric, 1e-6);
    assert!(
        err < tol,
        "relative error {err:e} at parameter {at}: analytic {} numeric {}",
        grad[at],
        numeric[at]
    );
}

#[test]
fn bptt_matches_finite_differences_plain() {
    check(5, 4, false, 7, 11, 1e-6);
}

#[test]
fn bptt_matches_finite_differences_residual() {
    check(5, 4, true, 7, 12, 1e-6);
}

#[test]
fn bptt_matches_finite_differences_default_sizes() {
    check(16, 16, true, 7, 13, 1e-6);
}

#[test]
fn loss_is_mean_squared_euclidean_error() {
    let net = random_network(3, 3, false, 5);
    let inputs = random_sequence(4, 6);
    let targets = random_sequence(4, 7);
    let outputs = net.forward(&inputs);
    let expected = outputs
        .iter()
        .zip(&targets)
        .map(|(y, t)| (y - t).norm_squared())
        .sum::<f64>()
        / 4.0;
    assert!((loss(&net, &inputs, &targets) - expected).abs() < 1e-12);
}

#[test]
fn length_mismatches_are_errors() {
    let net = random_network(3, 3, false, 5);
    let inputs = random_sequence(4, 6);
    let mut grad = vec![0.0; net.num_params()];
    assert!(matches!(
        net.loss_and_gradient(&inputs, &inputs[..3], &mut grad),
        Err(GruError::LengthMismatch {
            what: "targets",
            expected: 4,
            actual: 3
        })
    ));
    let mut short = vec![0.0; 3];
    assert!(matches!(
        net.loss_and_gradient(&inputs, &inputs, &mut short),
        Err(GruError::LengthMismatch { what: "grad", .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn bptt_matches_finite_differences_random(
        seed in 0u64..1_000_000,
        len in 1usize..12,
        hidden in 1usize..6,
        dense in 1usize..6,
        residual: bool,
    ) {
        check(hidden, dense, residual, len, seed, 1e-4);
    }
}

/// The forward pass written out from the equations with std's σ and tanh,
/// for H = D = 1: checks the layout, the equations and the fast exp.
#[test]
fn forward_matches_the_equations() {
    let net = random_network(1, 1, true, 21);
    let l = net.layout().clone();
    let p = |r: &std::ops::Range<usize>| net.params()[r.clone()].to_vec();
    let sigma = |a: f64| 1.0 / (1.0 + (-a).exp());
    let inputs = random_sequence(6, 22);
    let mut h = 0.0;
    let outputs = net.forward(&inputs);
    for (x, y) in inputs.iter().zip(&outputs) {
        let lin = |w: &[f64], u: f64, b: f64, hh: f64| w[0] * x.x + w[1] * x.y + u * hh + b;
        let r = sigma(lin(&p(&l.w_r), p(&l.u_r)[0], p(&l.b_r)[0], h));
        let u = sigma(lin(&p(&l.w_u), p(&l.u_u)[0], p(&l.b_u)[0], h));
        let c = lin(&p(&l.w_c), p(&l.u_c)[0], p(&l.b_c)[0], r * h).tanh();
        h = (1.0 - u) * h + u * c;
        let d = (p(&l.w_d)[0] * h + p(&l.b_d)[0]).tanh();
        let (w_o, b_o) = (p(&l.w_o), p(&l.b_o));
        let expected = Vector2::new(x.x + w_o[0] * d + b_o[0], x.y + w_o[1] * d + b_o[1]);
        assert!((y - expected).norm() < 1e-14, "{y} vs {expected}");
    }
    assert_eq!(l.num_params(), net.num_params());
}
