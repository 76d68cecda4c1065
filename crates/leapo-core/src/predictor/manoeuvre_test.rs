//! The sliding-window manoeuvre test on the one-step misses (Bar-Shalom, Li and Kirubarajan,
//! *Estimation with Applications to Tracking and Navigation*, sec. 11.2): a model that is right
//! misses by normalised squares whose sum over the last s periods and the two axes is χ² with
//! 2s degrees of freedom; a sum beyond its (1 − α) quantile says the obstacle manoeuvred.

use std::collections::VecDeque;

use nalgebra::Vector2;

/// The test over every window of 1..=`window` latest one-step misses, each at `significance`,
/// whose failures are held for `hold` periods.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ManoeuvreTest {
    /// The (1 − α) quantile of χ²(2s) for s = 1..=window, at index s − 1.
    thresholds: Vec<f64>,
    /// Periods a failure is held after the latest miss of its window.
    hold: usize,
}

impl ManoeuvreTest {
    /// The test, or `None` for a significance of 0 (no test) or a window of 0.
    pub(crate) fn new(window: usize, significance: f64, hold: usize) -> Option<Self> {
        (significance > 0.0 && window > 0).then(|| Self {
            thresholds: (1..=window)
                .map(|s| chi_squared_even_quantile(s, significance))
                .collect(),
            hold,
        })
    }

    /// Per axis, the mean normalised squared one-step miss of the longest window that fails the
    /// test among those ending at the latest miss or up to `hold` misses before it (the largest
    /// over the failing ones), or `None` when none fails. `one_step` holds the normalised squares
    /// (miss² / claimed variance, per axis), most recent last.
    pub(crate) fn excess(&self, one_step: &VecDeque<Vector2<f64>>) -> Option<Vector2<f64>> {
        let n = one_step.len();
        let mut worst: Option<Vector2<f64>> = None;
        for end in (n.saturating_sub(self.hold + 1)..n).rev() {
            let mut sum = Vector2::zeros();
            for (s, threshold) in self.thresholds.iter().enumerate() {
                let Some(k) = end.checked_sub(s) else { break };
                sum += one_step[k];
                if sum.x + sum.y > *threshold {
                    let mean = sum / (s + 1) as f64;
                    worst = Some(worst.map_or(mean, |w| w.sup(&mean)));
                }
            }
        }
        worst
    }
}

/// The (1 − α) quantile of χ² with 2s degrees of freedom, whose survival function is
/// e^(−x/2) Σ_{k<s} (x/2)^k / k!, by bisection.
fn chi_squared_even_quantile(s: usize, alpha: f64) -> f64 {
    let survival = |x: f64| {
        let half = x / 2.0;
        let (mut term, mut sum) = (1.0, 1.0);
        for k in 1..s {
            term *= half / k as f64;
            sum += term;
        }
        (-half).exp() * sum
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    while survival(hi) > alpha {
        hi *= 2.0;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if survival(mid) > alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_match_the_tables() {
        // χ²(2) at 0.999: −2 ln 0.001; χ²(6) at 0.99: 16.812; χ²(8) at 0.95: 15.507.
        assert!((chi_squared_even_quantile(1, 1e-3) + 2.0 * 1e-3f64.ln()).abs() < 1e-9);
        assert!((chi_squared_even_quantile(3, 0.01) - 16.812).abs() < 1e-3);
        assert!((chi_squared_even_quantile(4, 0.05) - 15.507).abs() < 1e-3);
    }

    #[test]
    fn a_run_of_moderate_misses_fails_where_each_alone_passes() {
        let test = |hold| ManoeuvreTest::new(3, 0.01, hold).unwrap();
        // Each 5 + 1 = 6 is under χ²(2)'s 9.21; three sum to 18 > χ²(6)'s 16.81.
        let mut misses: VecDeque<_> = std::iter::repeat_n(Vector2::new(0.5, 0.5), 10).collect();
        misses.push_back(Vector2::new(5.0, 1.0));
        assert_eq!(test(0).excess(&misses), None);
        misses.push_back(Vector2::new(5.0, 1.0));
        misses.push_back(Vector2::new(5.0, 1.0));
        assert_eq!(test(0).excess(&misses), Some(Vector2::new(5.0, 1.0)));
        // Calm misses after it: the failure is held for `hold` misses, then forgotten.
        for _ in 0..3 {
            misses.push_back(Vector2::new(0.5, 0.5));
        }
        assert_eq!(test(3).excess(&misses), Some(Vector2::new(5.0, 1.0)));
        assert_eq!(test(2).excess(&misses), None);
    }
}
