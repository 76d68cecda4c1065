//! Tests of the variance propagation: the joint variance is the variance of the sum.

use leapo_core::predictor::Propagation;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

fn random_covariance(h: usize, seed: u64) -> DMatrix<f64> {
    let a = DMatrix::from_fn(h, h, |i, j| {
        (((i * 31 + j * 17) as u64 * 2654435761 + seed) % 1000) as f64 / 500.0 - 1.0
    });
    &a * a.transpose()
}

proptest! {
    #[test]
    fn joint_is_the_variance_of_the_sum(h in 1usize..12, seed in 0u64..500, noise in 0.0f64..2.0, dt in 0.01f64..1.0) {
        let c = random_covariance(h, seed);
        let m = DVector::from_fn(h, |i, _| i as f64 - 2.0);
        let (mean, var) = Propagation::Joint.propagate_axis(&m, &c, noise, dt).unwrap();
        let (mean_ind, var_ind) = Propagation::Independent.propagate_axis(&m, &c, noise, dt).unwrap();
        prop_assert_eq!(&mean, &mean_ind);
        for i in 0..h {
            let block = c.view((0, 0), (i + 1, i + 1));
            let expected = (block.sum() + noise * (i + 1) as f64) * dt * dt;
            prop_assert!((var[i] - expected).abs() <= 1e-9 * expected.max(1.0));
            let independent = ((0..=i).map(|k| c[(k, k)]).sum::<f64>() + noise * (i + 1) as f64) * dt * dt;
            prop_assert!((var_ind[i] - independent).abs() <= 1e-9 * independent.max(1.0));
            let sum_of_means: f64 = (0..=i).map(|k| m[k] * dt).sum();
            prop_assert!((mean[i] - sum_of_means).abs() < 1e-9);
            prop_assert!(var[i] >= 0.0);
        }
    }
}

#[test]
fn positively_correlated_steps_widen_the_joint_variance() {
    let c = DMatrix::from_element(4, 4, 1.0);
    let m = DVector::zeros(4);
    let (_, joint) = Propagation::Joint.propagate_axis(&m, &c, 0.0, 1.0).unwrap();
    let (_, independent) = Propagation::Independent
        .propagate_axis(&m, &c, 0.0, 1.0)
        .unwrap();
    assert_eq!(joint, vec![1.0, 4.0, 9.0, 16.0]);
    assert_eq!(independent, vec![1.0, 2.0, 3.0, 4.0]);
}
