//! The Adam optimiser.

use leapo_core::gru::{Adam, GruError};

/// f(θ) = Σ_i c_i (θ_i − a_i)², an ill-conditioned quadratic.
fn quadratic_gradient(theta: &[f64], grad: &mut [f64]) {
    let centre = [3.0, -2.0, 0.5];
    let curvature = [1.0, 10.0, 100.0];
    for i in 0..3 {
        grad[i] = 2.0 * curvature[i] * (theta[i] - centre[i]);
    }
}

#[test]
fn converges_on_a_quadratic() {
    let mut adam = Adam::new(3, 0.05, 1.0).expect("valid settings");
    let mut theta = [0.0; 3];
    let mut grad = [0.0; 3];
    for _ in 0..3000 {
        quadratic_gradient(&theta, &mut grad);
        adam.step(&mut theta, &mut grad).expect("lengths agree");
    }
    for (t, c) in theta.iter().zip([3.0, -2.0, 0.5]) {
        assert!((t - c).abs() < 1e-3, "θ = {theta:?}");
    }
    assert_eq!(adam.steps(), 3000);
}

#[test]
fn first_step_has_the_learning_rate_as_length_per_coordinate() {
    // With bias correction the first step is lr · g / (|g| + ε) per coordinate.
    let mut adam = Adam::new(2, 0.1, f64::INFINITY).expect("valid settings");
    let mut theta = [0.0, 0.0];
    let mut grad = [4.0, -0.5];
    adam.step(&mut theta, &mut grad).expect("lengths agree");
    assert!(
        (theta[0] + 0.1).abs() < 1e-7 && (theta[1] - 0.1).abs() < 1e-7,
        "{theta:?}"
    );
}

#[test]
fn clips_the_gradient_norm() {
    let mut adam = Adam::new(2, 0.1, 1.0).expect("valid settings");
    let mut theta = [0.0, 0.0];
    let mut grad = [30.0, 40.0];
    let norm = adam.step(&mut theta, &mut grad).expect("lengths agree");
    assert!((norm - 50.0).abs() < 1e-12);
    assert!(
        (grad[0] - 0.6).abs() < 1e-12 && (grad[1] - 0.8).abs() < 1e-12,
        "{grad:?}"
    );
}

#[test]
fn reset_forgets_the_moments() {
    let mut fresh = Adam::new(1, 0.1, 1.0).expect("valid settings");
    let mut used = fresh.clone();
    let (mut a, mut b) = ([1.0], [1.0]);
    used.step(&mut a, &mut [5.0]).expect("lengths agree");
    used.reset();
    a = [1.0];
    used.step(&mut a, &mut [-2.0]).expect("lengths agree");
    fresh.step(&mut b, &mut [-2.0]).expect("lengths agree");
    assert_eq!(a, b);
    assert_eq!(used, fresh);
}

#[test]
fn rejects_bad_settings_and_lengths() {
    assert!(matches!(
        Adam::new(1, 0.0, 1.0),
        Err(GruError::InvalidSetting(s)) if s.field == "learning_rate" && s.value == "0"
    ));
    assert!(matches!(
        Adam::new(1, 0.1, f64::NAN),
        Err(GruError::InvalidSetting(s)) if s.field == "gradient_clip" && s.value == "NaN"
    ));
    let mut adam = Adam::new(2, 0.1, 1.0).expect("valid settings");
    assert!(matches!(
        adam.step(&mut [0.0], &mut [0.0, 0.0]),
        Err(GruError::LengthMismatch {
            what: "params",
            expected: 2,
            actual: 1
        })
    ));
}
