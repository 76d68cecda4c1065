//! Issue 14: no panic from the GP's public functions on any input; results finite or a typed
//! error.

use leapo_core::gp::{
    GpBounds, GpFitter, GpHyperparameters, GpPosterior, GpSettings, MAX_ABS_DATA, PriorMean,
    negative_log_marginal_likelihood,
};
use proptest::prelude::*;

use crate::wild::{wild_f64, wild_len};

/// Usually an ordinary positive value (e^-6..e^6), sometimes anything.
fn hyperparameter() -> impl Strategy<Value = f64> {
    prop_oneof![3 => (-6.0..6.0f64).prop_map(f64::exp), 1 => wild_f64()]
}

fn hyperparameters() -> impl Strategy<Value = GpHyperparameters> {
    (hyperparameter(), hyperparameter(), hyperparameter()).prop_map(|(s, l, n)| GpHyperparameters {
        signal_variance: s,
        length_scale: l,
        noise_variance: n,
    })
}

/// Times 0.1 s apart (or arbitrary ones), values usually ordinary.
fn data() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    (
        wild_len(),
        prop::bool::weighted(0.2),
        prop::collection::vec(wild_f64(), 0..80),
    )
        .prop_map(|(n, wild_times, values)| {
            let n = n.min(values.len());
            let times = if wild_times {
                values.iter().rev().take(n).copied().collect()
            } else {
                (0..n).map(|i| 0.1 * i as f64).collect()
            };
            (times, values[..n].to_vec())
        })
}

fn prior(kind: u8, given: &[f64]) -> PriorMean<'_> {
    match kind % 3 {
        0 => PriorMean::FittedConstant,
        1 => PriorMean::FittedLinear,
        _ => PriorMean::Given(given),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn nll_is_finite_or_an_error((times, values) in data(), h in hyperparameters(), kind in 0u8..3,
                                 given_len in wild_len()) {
        let given = vec![0.5; given_len.min(100)];
        if let Ok(e) = negative_log_marginal_likelihood(&times, &values, prior(kind, &given), &h) {
            prop_assert!(e.nll.is_finite() && e.gradient.iter().all(|g| g.is_finite()));
        }
    }

    #[test]
    fn posterior_is_finite_or_an_error((times, values) in data(), h in hyperparameters(),
                                       kind in 0u8..3, test in prop::collection::vec(wild_f64(), 0..6)) {
        let given = vec![0.5; times.len()];
        if let Ok(post) = GpPosterior::new(&times, &values, prior(kind, &given), h) {
            let finite_test: Vec<f64> =
                test.iter().copied().filter(|t| t.abs() <= MAX_ABS_DATA).collect();
            // At test times within the data bound the posterior is finite, its variance not
            // negative.
            prop_assert!(post.mean(&finite_test).iter().all(|m| m.is_finite()));
            prop_assert!(post.variance(&finite_test).iter().all(|v| v.is_finite() && *v >= 0.0));
            prop_assert!(post.covariance(&finite_test).iter().all(|c| c.is_finite()));
            // At any test time: no panic.
            let _ = (post.mean(&test), post.variance(&test), post.covariance(&test));
        }
    }

    #[test]
    fn fit_is_finite_or_an_error((times, values) in data(), initial in hyperparameters(),
                                 lower in hyperparameters(), upper in hyperparameters(),
                                 iterations in wild_len()) {
        let settings = GpSettings {
            initial,
            bounds: GpBounds { lower, upper },
            max_iterations: iterations,
            ..GpSettings::default()
        };
        // Settings that validate make a fitter; the default ones always do.
        for settings in [settings, GpSettings::default()] {
            if let Ok(mut fitter) = GpFitter::new(settings) {
                if let Ok(report) = fitter.fit_in_place(&times, &values, PriorMean::FittedConstant) {
                    prop_assert!(report.nll.is_finite());
                    let h = report.hyperparameters;
                    prop_assert!(h.signal_variance > 0.0 && h.length_scale > 0.0 && h.noise_variance > 0.0);
                }
            }
        }
    }

    /// `clamp` never panics, even on bounds that fail validation (inverted, NaN).
    #[test]
    fn clamp_any_bounds(h in hyperparameters(), lower in hyperparameters(), upper in hyperparameters()) {
        let bounds = GpBounds { lower, upper };
        let c = bounds.clamp(h);
        if bounds.validate().is_ok() && h.validate("h").is_ok() {
            prop_assert!(c.length_scale >= lower.length_scale && c.length_scale <= upper.length_scale);
            prop_assert!(c.noise_variance >= lower.noise_variance && c.noise_variance <= upper.noise_variance);
        }
    }
}

#[test]
fn inverted_and_nan_bounds_are_refused_naming_the_field() {
    let mut s = GpSettings::default();
    s.bounds.lower.length_scale = 50.0;
    s.bounds.upper.length_scale = 5.0;
    let err = GpFitter::new(s).unwrap_err().to_string();
    assert!(err.contains("bounds.lower.length_scale"), "{err}");
    let mut s = GpSettings::default();
    s.bounds.upper.noise_variance = f64::NAN;
    let err = GpFitter::new(s).unwrap_err().to_string();
    assert!(err.contains("bounds.upper"), "{err}");
}
