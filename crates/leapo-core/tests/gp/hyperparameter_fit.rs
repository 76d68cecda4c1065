//! Tests of the GP hyperparameter fit: NLL lowered within bounds, warm starts, bad settings named.

use leapo_core::gp::{
    GpFitter, GpHyperparameters, GpPosterior, GpSettings, PriorMean,
    negative_log_marginal_likelihood,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Samples from a GP-like smooth signal plus noise of known size.
pub(super) fn noisy_signal(n: usize, noise_std: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let times: Vec<f64> = (0..n).map(|i| 0.1 * i as f64).collect();
    let y = times
        .iter()
        .map(|t| {
            let w: f64 = StandardNormal.sample(&mut rng);
            5.0 * (std::f64::consts::FRAC_PI_4 * t).cos() + noise_std * w
        })
        .collect();
    (times, y)
}

#[test]
fn fit_lowers_the_nll_and_stays_in_bounds() {
    let (t, y) = noisy_signal(60, 1.0, 3);
    // Maximum likelihood: the gradient test below is of the NLL alone.
    let settings = GpSettings {
        prior: None,
        ..GpSettings::default()
    };
    let mut fitter = GpFitter::new(settings).unwrap();
    let start =
        negative_log_marginal_likelihood(&t, &y, PriorMean::FittedConstant, &settings.initial)
            .unwrap()
            .nll;
    let (posterior, report) = fitter.fit(&t, &y, PriorMean::FittedConstant).unwrap();
    assert!(
        report.nll < start - 1.0,
        "fit {} vs start {start}",
        report.nll
    );
    assert!(report.converged);
    let h = report.hyperparameters;
    let (lo, hi) = (settings.bounds.lower, settings.bounds.upper);
    assert!((lo.signal_variance..=hi.signal_variance).contains(&h.signal_variance));
    assert!((lo.length_scale..=hi.length_scale).contains(&h.length_scale));
    assert!((lo.noise_variance..=hi.noise_variance).contains(&h.noise_variance));
    // The noise is N(0, 1): the fitted noise variance finds it within a factor of two.
    assert!(
        (0.5..2.0).contains(&h.noise_variance),
        "noise variance {}",
        h.noise_variance
    );
    assert_eq!(posterior.hyperparameters(), &h);
    // The projected gradient is small at the optimum.
    let g = negative_log_marginal_likelihood(&t, &y, PriorMean::FittedConstant, &h).unwrap();
    for (k, v) in h.to_log().iter().enumerate() {
        let at_bound = *v <= lo.to_log()[k] + 1e-12 || *v >= hi.to_log()[k] - 1e-12;
        assert!(
            at_bound || g.gradient[k].abs() < 1e-2,
            "gradient {:?}",
            g.gradient
        );
    }
}

#[test]
fn warm_start_converges_in_fewer_iterations() {
    let (t, y) = noisy_signal(40, 1.0, 5);
    let mut fitter = GpFitter::new(GpSettings::default()).unwrap();
    let (_, cold) = fitter
        .fit(&t[..39], &y[..39], PriorMean::FittedConstant)
        .unwrap();
    let (_, warm) = fitter.fit(&t, &y, PriorMean::FittedConstant).unwrap();
    assert!(
        warm.iterations < cold.iterations,
        "warm {} cold {}",
        warm.iterations,
        cold.iterations
    );
}

#[test]
fn poor_warm_start_falls_back_to_the_initial_start() {
    let (t, y) = noisy_signal(30, 0.3, 9);
    let settings = GpSettings {
        max_iterations: 3,
        ..GpSettings::default()
    };
    let mut fitter = GpFitter::new(settings).unwrap();
    // Fit something very different first, so that the warm start is poor for the new data.
    let flat: Vec<f64> = t.iter().map(|_| 0.0).collect();
    fitter.fit(&t, &flat, PriorMean::FittedConstant).unwrap();
    let (_, report) = fitter.fit(&t, &y, PriorMean::FittedConstant).unwrap();
    assert!(report.used_fallback);
    let initial =
        negative_log_marginal_likelihood(&t, &y, PriorMean::FittedConstant, &settings.initial)
            .unwrap()
            .nll;
    assert!(report.nll <= initial);
}

#[test]
fn too_few_points_keep_the_start() {
    let mut fitter = GpFitter::new(GpSettings::default()).unwrap();
    let (_, report) = fitter
        .fit(&[0.0, 0.1], &[1.0, 1.2], PriorMean::FittedConstant)
        .unwrap();
    assert_eq!(report.hyperparameters, GpHyperparameters::default());
    assert_eq!(report.iterations, 0);
}

#[test]
fn invalid_settings_name_the_field() {
    let mut s = GpSettings::default();
    s.bounds.lower.length_scale = 200.0;
    let err = GpFitter::new(s).unwrap_err().to_string();
    assert!(err.contains("bounds.lower.length_scale"), "{err}");
    let mut s = GpSettings::default();
    s.initial.noise_variance = -1.0;
    let err = GpFitter::new(s).unwrap_err().to_string();
    assert!(err.contains("initial.noise_variance"), "{err}");
}

/// The fitter keeps its buffers and the factors of the points it revisits between fits (on a
/// uniform grid also while the window slides); the posterior it keeps is the one a fresh
/// computation at the fitted hyperparameters gives.
#[test]
fn reused_buffers_and_factors_give_the_fresh_posterior() {
    let (t, y) = noisy_signal(70, 1.0, 11);
    let given: Vec<f64> = t.iter().map(|t| 0.2 * t).collect();
    for prior in [
        PriorMean::FittedConstant,
        PriorMean::FittedLinear,
        PriorMean::Given(&given),
    ] {
        let mut fitter = GpFitter::new(GpSettings::default()).unwrap();
        // A growing window, then a sliding one.
        for end in 5..=70_usize {
            let start = end.saturating_sub(40);
            let (tt, yy) = (&t[start..end], &y[start..end]);
            let prior_here = match prior {
                PriorMean::Given(m) => PriorMean::Given(&m[start..end]),
                other => other,
            };
            let report = fitter.fit_in_place(tt, yy, prior_here).unwrap();
            let fresh = GpPosterior::new(tt, yy, prior_here, report.hyperparameters).unwrap();
            let kept = fitter.posterior();
            let scale = fresh.nll().abs().max(1.0);
            assert!(
                (report.nll - fresh.nll()).abs() <= 1e-9 * scale,
                "end {end}: {} vs {}",
                report.nll,
                fresh.nll()
            );
            assert_eq!(kept.len(), tt.len());
            let test: Vec<f64> = (0..8).map(|i| tt[tt.len() - 1] + 0.1 * i as f64).collect();
            let (m0, m1) = (kept.mean(&test), fresh.mean(&test));
            let (c0, c1) = (kept.covariance(&test), fresh.covariance(&test));
            let sf2 = report.hyperparameters.signal_variance;
            for i in 0..test.len() {
                assert!(
                    (m0[i] - m1[i]).abs() <= 1e-8 * (1.0 + m1[i].abs()),
                    "end {end}"
                );
                for j in 0..test.len() {
                    assert!((c0[(i, j)] - c1[(i, j)]).abs() <= 1e-8 * sf2, "end {end}");
                }
            }
        }
    }
}
