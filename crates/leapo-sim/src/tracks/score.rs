//! Scores of a set of predictions: accuracy (ADE, FDE), calibration (coverage), and a proper
//! score of the whole predicted distribution (NLL).

use serde::{Deserialize, Serialize};

use super::WindowRecord;

/// Variances below this (m²) count as this in the NLL, so that a zero-variance prediction scores
/// a finite (very good if right, very bad if wrong) value.
pub const NLL_MIN_VARIANCE: f64 = 1e-12;

/// Scores over a set of windows; `null` (`None`) when there is no window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackScores {
    /// Windows scored.
    pub windows: usize,
    /// Average displacement error: mean over windows of the mean over the predicted steps of
    /// ‖p − p̄‖, metres.
    pub ade: Option<f64>,
    /// Final displacement error: mean over windows of ‖p − p̄‖ at the last step, metres.
    pub fde: Option<f64>,
    /// Fraction of true future positions inside the predicted γ-boxes, all steps.
    pub coverage: Option<f64>,
    /// The same per predicted step 1..pred.
    pub coverage_by_step: Vec<f64>,
    /// Mean negative log-likelihood per predicted point of the true position under the
    /// predicted 2-d Gaussian with per-axis variances: ½ Σ_a (ln 2π v_a + e_a² / v_a), in nats.
    pub nll: Option<f64>,
    /// Median wall time per prediction, µs (see [`WindowRecord::predict_us`]).
    pub predict_us: Option<f64>,
}

impl TrackScores {
    /// Scores `records`, each of `pred` steps.
    pub fn of<'a>(records: impl IntoIterator<Item = &'a WindowRecord>, pred: usize) -> Self {
        let (mut windows, mut ade, mut fde, mut nll) = (0usize, 0.0, 0.0, 0.0);
        let mut inside = vec![0usize; pred];
        let mut times = Vec::new();
        for r in records {
            windows += 1;
            let norms: Vec<f64> = r.errors.iter().map(|e| e.norm()).collect();
            ade += norms.iter().sum::<f64>() / pred as f64;
            fde += norms[pred - 1];
            for (i, &hit) in r.inside.iter().enumerate() {
                inside[i] += usize::from(hit);
            }
            for (e, v) in r.errors.iter().zip(&r.variance) {
                nll += (0..2)
                    .map(|a| {
                        let v = v[a].max(NLL_MIN_VARIANCE);
                        0.5 * ((2.0 * std::f64::consts::PI * v).ln() + e[a] * e[a] / v)
                    })
                    .sum::<f64>();
            }
            times.push(r.predict_us);
        }
        if windows == 0 {
            return Self {
                windows,
                ade: None,
                fde: None,
                coverage: None,
                coverage_by_step: vec![],
                nll: None,
                predict_us: None,
            };
        }
        let n = windows as f64;
        let coverage_by_step: Vec<f64> = inside.iter().map(|&c| c as f64 / n).collect();
        times.sort_by(f64::total_cmp);
        Self {
            windows,
            ade: Some(ade / n),
            fde: Some(fde / n),
            coverage: Some(coverage_by_step.iter().sum::<f64>() / pred as f64),
            coverage_by_step,
            nll: Some(nll / (n * pred as f64)),
            predict_us: Some(times[(windows - 1) / 2]),
        }
    }
}
