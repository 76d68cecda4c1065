//! Tests of the hyperprior: bad priors named, its gradient, a MAP fit on a short window.

use leapo_core::gp::{
    GpError, GpFitter, GpHyperparameters, GpHyperprior, GpSettings, PriorMean,
    negative_log_marginal_likelihood,
};

use super::hyperparameter_fit::noisy_signal;

fn field_of(err: GpError) -> String {
    match err {
        GpError::InvalidSetting(s) => s.field,
        other => panic!("expected InvalidSetting, got {other:?}"),
    }
}

#[test]
fn a_bad_prior_is_a_typed_error_naming_the_field() {
    let with = |f: &dyn Fn(&mut GpHyperprior)| {
        let mut prior = GpHyperprior::default();
        f(&mut prior);
        GpFitter::new(GpSettings {
            prior: Some(prior),
            ..GpSettings::default()
        })
        .map(|_| ())
    };
    assert_eq!(
        field_of(with(&|p| p.median.length_scale = -2.0).unwrap_err()),
        "prior.median.length_scale"
    );
    assert_eq!(
        field_of(with(&|p| p.log_std.signal_variance = 0.0).unwrap_err()),
        "prior.log_std.signal_variance"
    );
    assert_eq!(
        field_of(with(&|p| p.log_std.noise_variance = f64::NAN).unwrap_err()),
        "prior.log_std.noise_variance"
    );
    // An infinite spread is no prior on that hyperparameter: valid.
    assert!(with(&|p| p.log_std.length_scale = f64::INFINITY).is_ok());
}

#[test]
fn penalty_gradient_matches_finite_differences() {
    let prior = GpHyperprior::default();
    let x = [2.0, 0.1, -0.5];
    let (_, g) = prior.penalty(&x);
    for i in 0..3 {
        let h = 1e-6;
        let (mut up, mut down) = (x, x);
        up[i] += h;
        down[i] -= h;
        let fd = (prior.penalty(&up).0 - prior.penalty(&down).0) / (2.0 * h);
        assert!((fd - g[i]).abs() < 1e-6, "{i}: {fd} vs {}", g[i]);
    }
    assert_eq!(prior.penalty(&prior.median.to_log()).0, 0.0);
}

/// On 15 points (1.5 s) maximum likelihood puts ℓ far below the turn's time scale; the prior
/// keeps the fit nearer its median, and the MAP point is a stationary point of NLL + penalty.
#[test]
fn map_fit_on_a_short_window_stays_near_the_median() {
    let mut closer = 0;
    let seeds = 10;
    for seed in 0..seeds {
        // A velocity along a turn (5 cos(π t/4) m/s) with N(0, 1) noise, every 0.1 s.
        let (t, y) = noisy_signal(15, 1.0, seed);
        let ml = GpSettings {
            prior: None,
            min_points_to_fit: 3,
            ..GpSettings::default()
        };
        let map = GpSettings {
            prior: Some(GpHyperprior::default()),
            ..ml
        };
        let (_, ml_fit) = GpFitter::new(ml)
            .unwrap()
            .fit(&t, &y, PriorMean::FittedConstant)
            .unwrap();
        let (_, map_fit) = GpFitter::new(map)
            .unwrap()
            .fit(&t, &y, PriorMean::FittedConstant)
            .unwrap();
        let median = GpHyperprior::default().median.length_scale.ln();
        let distance = |h: GpHyperparameters| (h.length_scale.ln() - median).abs();
        if distance(map_fit.hyperparameters) < distance(ml_fit.hyperparameters) {
            closer += 1;
        }
        if map_fit.converged {
            let x = map_fit.hyperparameters.to_log();
            let nll = negative_log_marginal_likelihood(
                &t,
                &y,
                PriorMean::FittedConstant,
                &map_fit.hyperparameters,
            )
            .unwrap();
            let (_, dp) = GpHyperprior::default().penalty(&x);
            for i in 0..3 {
                let g = nll.gradient[i] + dp[i];
                assert!(g.abs() < 2e-2, "seed {seed}: gradient {i} = {g}");
            }
        }
    }
    assert!(
        closer >= 8,
        "MAP nearer the median in only {closer} of {seeds} seeds"
    );
}
