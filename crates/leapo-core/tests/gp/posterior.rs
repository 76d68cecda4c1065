//! Tests of the GP posterior: the NLL and its gradient against finite differences and the dense
//! formula.

use leapo_core::gp::{
    GpHyperparameters, GpPosterior, PriorMean, SquaredExponential, negative_log_marginal_likelihood,
};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

fn sample_data(n: usize) -> (Vec<f64>, Vec<f64>) {
    let times: Vec<f64> = (0..n)
        .map(|i| 0.1 * i as f64 + 0.013 * (i % 3) as f64)
        .collect();
    let y = times
        .iter()
        .enumerate()
        .map(|(i, t)| 3.0 * (1.3 * t).sin() + 0.4 * ((7 * i) % 5) as f64 - 0.8)
        .collect();
    (times, y)
}

fn hyper(sf2: f64, l: f64, sn2: f64) -> GpHyperparameters {
    GpHyperparameters {
        signal_variance: sf2,
        length_scale: l,
        noise_variance: sn2,
    }
}

fn check_gradient(prior: PriorMean<'_>, times: &[f64], y: &[f64], h: GpHyperparameters) {
    let e = negative_log_marginal_likelihood(times, y, prior, &h).unwrap();
    let x = h.to_log();
    for k in 0..3 {
        let step = 1e-5;
        let mut xp = x;
        let mut xm = x;
        xp[k] += step;
        xm[k] -= step;
        let fp =
            negative_log_marginal_likelihood(times, y, prior, &GpHyperparameters::from_log(&xp))
                .unwrap()
                .nll;
        let fm =
            negative_log_marginal_likelihood(times, y, prior, &GpHyperparameters::from_log(&xm))
                .unwrap()
                .nll;
        let fd = (fp - fm) / (2.0 * step);
        let err = (fd - e.gradient[k]).abs() / fd.abs().max(1.0);
        assert!(
            err < 1e-6,
            "component {k}: analytic {} vs finite difference {fd}",
            e.gradient[k]
        );
    }
}

#[test]
fn nll_gradient_matches_finite_differences() {
    let (t, y) = sample_data(25);
    check_gradients(&t, &y, false);
}

/// The gradient check at three hyperparameter points, for a fitted constant and a given prior
/// mean, and also a fitted line when `linear`.
fn check_gradients(t: &[f64], y: &[f64], linear: bool) {
    let given: Vec<f64> = t.iter().map(|t| 0.5 * t).collect();
    for h in [
        hyper(2.0, 0.7, 0.3),
        hyper(0.1, 3.0, 0.01),
        hyper(10.0, 0.2, 1.5),
    ] {
        check_gradient(PriorMean::FittedConstant, t, y, h);
        if linear {
            check_gradient(PriorMean::FittedLinear, t, y, h);
        }
        check_gradient(PriorMean::Given(&given), t, y, h);
    }
}

/// On a uniform grid the gradient takes the Toeplitz path (no explicit inverse).
#[test]
fn nll_gradient_matches_finite_differences_on_a_uniform_grid() {
    let t: Vec<f64> = (0..40).map(|i| 2.0 + 0.1 * i as f64).collect();
    let y: Vec<f64> = t
        .iter()
        .enumerate()
        .map(|(i, t)| 3.0 * (1.3 * t).sin() + 0.4 * ((7 * i) % 5) as f64)
        .collect();
    check_gradients(&t, &y, true);
}

#[test]
fn nll_matches_the_dense_formula() {
    let (t, y) = sample_data(12);
    let h = hyper(1.7, 0.5, 0.2);
    let k = dense_covariance(&t, &h) + DMatrix::identity(t.len(), t.len()) * h.noise_variance;
    let given: Vec<f64> = t.iter().map(|t| t.cos()).collect();
    let r = DVector::from_column_slice(&y) - DVector::from_column_slice(&given);
    let n = t.len() as f64;
    let expected = 0.5 * (r.transpose() * k.clone().try_inverse().unwrap() * &r)[0]
        + 0.5 * k.determinant().ln()
        + 0.5 * n * (2.0 * std::f64::consts::PI).ln();
    let got = negative_log_marginal_likelihood(&t, &y, PriorMean::Given(&given), &h).unwrap();
    assert!((got.nll - expected).abs() < 1e-9 * expected.abs().max(1.0));
}

fn dense_covariance(t: &[f64], h: &GpHyperparameters) -> DMatrix<f64> {
    let k = SquaredExponential {
        signal_variance: h.signal_variance,
        length_scale: h.length_scale,
    };
    DMatrix::from_fn(t.len(), t.len(), |i, j| k.eval(t[i], t[j]))
}

#[test]
fn posterior_matches_the_dense_formula() {
    let (t, y) = sample_data(15);
    let h = hyper(2.5, 0.4, 0.05);
    let test: Vec<f64> = (0..8).map(|i| 1.5 + 0.1 * i as f64).collect();
    let given: Vec<f64> = t.iter().map(|t| 0.3 * t).collect();
    let posterior = GpPosterior::new(&t, &y, PriorMean::Given(&given), h).unwrap();

    let kern = SquaredExponential {
        signal_variance: h.signal_variance,
        length_scale: h.length_scale,
    };
    let k_inv = (dense_covariance(&t, &h) + DMatrix::identity(t.len(), t.len()) * h.noise_variance)
        .try_inverse()
        .unwrap();
    let k_th = DMatrix::from_fn(t.len(), test.len(), |i, j| kern.eval(t[i], test[j]));
    let k_hh = DMatrix::from_fn(test.len(), test.len(), |i, j| kern.eval(test[i], test[j]));
    let r = DVector::from_column_slice(&y) - DVector::from_column_slice(&given);
    let mean = k_th.transpose() * &k_inv * r;
    let cov = &k_hh - k_th.transpose() * &k_inv * &k_th;

    let got_mean = posterior.mean(&test);
    let got_cov = posterior.covariance(&test);
    let got_var = posterior.variance(&test);
    for i in 0..test.len() {
        assert!((got_mean[i] - mean[i]).abs() < 1e-8, "mean {i}");
        assert!((got_var[i] - cov[(i, i)]).abs() < 1e-8, "variance {i}");
        for j in 0..test.len() {
            assert!(
                (got_cov[(i, j)] - cov[(i, j)]).abs() < 1e-8,
                "covariance ({i}, {j})"
            );
        }
    }
}

#[test]
fn fitted_constant_is_the_generalised_least_squares_mean() {
    let (t, y) = sample_data(10);
    let h = hyper(1.0, 0.8, 0.1);
    let k_inv = (dense_covariance(&t, &h) + DMatrix::identity(t.len(), t.len()) * h.noise_variance)
        .try_inverse()
        .unwrap();
    let ones = DVector::from_element(t.len(), 1.0);
    let yv = DVector::from_column_slice(&y);
    let expected = (ones.transpose() * &k_inv * &yv)[0] / (ones.transpose() * &k_inv * &ones)[0];
    let posterior = GpPosterior::new(&t, &y, PriorMean::FittedConstant, h).unwrap();
    assert!((posterior.fitted_mean(0.3) - expected).abs() < 1e-10);
    // Far from the data the posterior mean returns to the constant.
    assert!((posterior.mean(&[1e3])[0] - expected).abs() < 1e-10);
}

#[test]
fn fitted_line_is_the_generalised_least_squares_line() {
    let (t, y) = sample_data(14);
    let h = hyper(1.5, 0.6, 0.2);
    let k_inv = (dense_covariance(&t, &h) + DMatrix::identity(t.len(), t.len()) * h.noise_variance)
        .try_inverse()
        .unwrap();
    let last = t[t.len() - 1];
    let basis = DMatrix::from_fn(t.len(), 2, |i, j| if j == 0 { 1.0 } else { t[i] - last });
    let yv = DVector::from_column_slice(&y);
    let beta = (basis.transpose() * &k_inv * &basis).try_inverse().unwrap()
        * basis.transpose()
        * &k_inv
        * yv;
    let posterior = GpPosterior::new(&t, &y, PriorMean::FittedLinear, h).unwrap();
    for s in [-1.0, 0.0, 2.0] {
        let expected = beta[0] + beta[1] * s;
        assert!((posterior.fitted_mean(last + s) - expected).abs() < 1e-9);
    }
    // A straight line is fitted exactly, so the posterior extrapolates it.
    let line: Vec<f64> = t.iter().map(|t| 2.0 - 3.0 * t).collect();
    let p = GpPosterior::new(&t, &line, PriorMean::FittedLinear, h).unwrap();
    assert!((p.mean(&[last + 1.0])[0] - (2.0 - 3.0 * (last + 1.0))).abs() < 1e-9);
    // The profile-likelihood gradient is exact for the line too.
    check_gradient(PriorMean::FittedLinear, &t, &y, h);
}

#[test]
fn empty_data_gives_the_prior() {
    let h = hyper(2.0, 1.0, 0.5);
    let p = GpPosterior::new(&[], &[], PriorMean::FittedConstant, h).unwrap();
    assert!(p.is_empty());
    assert_eq!(p.mean(&[0.0, 1.0]).as_slice(), &[0.0, 0.0]);
    assert_eq!(p.variance(&[0.0, 1.0]).as_slice(), &[2.0, 2.0]);
}

#[test]
fn bad_data_is_rejected_with_its_index() {
    let h = hyper(1.0, 1.0, 0.1);
    let err = GpPosterior::new(
        &[0.0, 0.1, f64::NAN],
        &[1.0, 2.0, 3.0],
        PriorMean::FittedConstant,
        h,
    )
    .unwrap_err();
    assert!(err.to_string().contains("time 2"), "{err}");
    let err = GpPosterior::new(&[0.0, 0.1], &[1.0], PriorMean::FittedConstant, h).unwrap_err();
    assert!(err.to_string().contains("2 times but 1 targets"), "{err}");
    let err = GpPosterior::new(
        &[0.0],
        &[1.0],
        PriorMean::FittedConstant,
        hyper(1.0, 0.0, 0.1),
    )
    .unwrap_err();
    assert!(err.to_string().contains("length_scale"), "{err}");
}

#[test]
fn duplicate_times_with_tiny_noise_are_factored_with_jitter() {
    // σ² is below the rounding of σ_f² here, so K_tt + σ²I is singular in floating point.
    let h = hyper(1e10, 1.0, 1e-7);
    let t = [0.0, 0.0, 0.1, 0.1];
    let y = [1.0, 1.0, 2.0, 2.0];
    let p = GpPosterior::new(&t, &y, PriorMean::FittedConstant, h).unwrap();
    assert!(p.jitter() > 0.0);
    assert!(p.mean(&[0.2])[0].is_finite());
    assert!(p.variance(&[0.2])[0].is_finite());
}

proptest! {
    #[test]
    fn posterior_variance_is_nonnegative_and_covariance_psd(
        n in 0usize..40,
        sf2 in 1e-3f64..1e2,
        l in 0.05f64..20.0,
        sn2 in 1e-6f64..10.0,
        seed in 0u64..1000,
        horizon in 1usize..12,
    ) {
        let times: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
        let y: Vec<f64> = (0..n).map(|i| (((i as u64 * 2654435761 + seed) % 1000) as f64) / 100.0 - 5.0).collect();
        let h = hyper(sf2, l, sn2);
        let p = GpPosterior::new(&times, &y, PriorMean::FittedConstant, h).unwrap();
        let test: Vec<f64> = (0..horizon).map(|i| 0.1 * (n + i) as f64).collect();
        let var = p.variance(&test);
        prop_assert!(var.iter().all(|v| *v >= 0.0 && v.is_finite()));
        let cov = p.covariance(&test);
        prop_assert!(cov.iter().all(|v| v.is_finite()));
        prop_assert_eq!(&cov, &cov.transpose());
        let eig = cov.clone().symmetric_eigen();
        let scale = sf2.max(1e-12);
        prop_assert!(eig.eigenvalues.iter().all(|e| *e >= -1e-9 * scale), "eigenvalues {:?}", eig.eigenvalues);
        for i in 0..horizon {
            prop_assert!((cov[(i, i)] - var[i]).abs() <= 1e-9 * scale);
        }
    }
}
