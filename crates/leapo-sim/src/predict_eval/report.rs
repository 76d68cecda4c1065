//! The JSON report of a prediction evaluation.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::TABLE_STEPS;
use crate::{
    percentiles::Percentiles, predictor_config::PredictorConfig, settings_loader::variant_name,
};

/// What `leapo-sim predict-eval --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictEvalReport {
    /// Scenario name (of a pooled evaluation, the name it was given).
    pub scenario: String,
    /// Predictor name.
    pub predictor: String,
    /// `independent` or `joint`.
    pub propagation: String,
    /// `model`, `miss_floor` or `miss_ratio`.
    pub calibration: String,
    /// γ.
    pub confidence: f64,
    /// Seeds run (0..seeds).
    pub seeds: u64,
    /// Horizon H.
    pub horizon: usize,
    /// RMSE sqrt(1/H Σ_i ||p_{t+i} − p̄_{i|t}||²) at steps 10..50, mean over the seeds (and
    /// obstacles) that have a prediction then; `null` where none has.
    pub rmse_at: BTreeMap<String, Option<f64>>,
    /// Mean of the `rmse_at` values (comparable with the paper's Table I row mean).
    pub rmse_at_mean: Option<f64>,
    /// Mean RMSE over every step that has a prediction.
    pub rmse_mean: Option<f64>,
    /// Mean RMSE over every prediction made at steps 20..=50 (past the first few displacements
    /// after detection, where every predictor is at the noise's mercy).
    pub rmse_mean_steps_20_50: Option<f64>,
    /// Fraction of true future centres inside the predicted γ-boxes, all steps.
    pub coverage: f64,
    /// Coverage per horizon step i = 1..H.
    pub coverage_by_step: Vec<f64>,
    /// Mean box half-width d_i (Prop. 5.1, before the obstacle radius) per horizon step
    /// i = 1..H, m: over every prediction and both axes. The sharpness beside the coverage.
    pub half_width_by_step: Vec<f64>,
    /// Mean of `half_width_by_step`, m.
    pub half_width_mean: f64,
    /// Predictions scored.
    pub predictions: usize,
    /// One predictor update plus prediction, µs.
    pub update_us: Percentiles,
    /// The same by the observations the predictor holds after the update, in bands of
    /// [`OBSERVATION_BAND`] (1-10, 11-20, …, in order; bands without updates are left out): an
    /// update's cost grows with its data, and the p99 of `update_us` is that of the largest.
    pub update_us_by_observations: Vec<UpdateBand>,
}

/// Width of the bands of `update_us_by_observations`, observations.
pub const OBSERVATION_BAND: usize = 10;

/// The updates made with `first..=last` observations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UpdateBand {
    /// Fewest observations of the band.
    pub first: usize,
    /// Most observations of the band.
    pub last: usize,
    /// Updates in the band.
    pub updates: usize,
    /// Their update plus prediction, µs.
    pub update_us: Percentiles,
}

/// `update_us` grouped by the band of its observation count, bands in order.
fn by_observations(update_us: &[f64], observations: &[usize]) -> Vec<UpdateBand> {
    let mut bands: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for (&us, &n) in update_us.iter().zip(observations) {
        bands
            .entry(n.saturating_sub(1) / OBSERVATION_BAND)
            .or_default()
            .push(us);
    }
    bands
        .into_iter()
        .map(|(band, us)| {
            let first = band * OBSERVATION_BAND + 1;
            UpdateBand {
                first,
                last: first + OBSERVATION_BAND - 1,
                updates: us.len(),
                update_us: Percentiles::of(us),
            }
        })
        .collect()
}

fn mean(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
}

impl PredictEvalReport {
    pub(super) fn new(
        scenario: &str,
        config: &PredictorConfig,
        seeds: u64,
        rmse_by_time: &[Vec<f64>],
        inside_by_step: &[usize],
        half_width_sum_by_step: &[f64],
        predictions: usize,
        update_us: Vec<f64>,
        update_observations: &[usize],
    ) -> Self {
        let rmse_at: BTreeMap<String, Option<f64>> = TABLE_STEPS
            .iter()
            .map(|&k| (k.to_string(), rmse_by_time.get(k).and_then(|v| mean(v))))
            .collect();
        let present: Vec<f64> = rmse_at.values().flatten().copied().collect();
        let all: Vec<f64> = rmse_by_time.iter().flatten().copied().collect();
        let per_step = |inside: usize| {
            if predictions == 0 {
                0.0
            } else {
                inside as f64 / predictions as f64
            }
        };
        let coverage_by_step: Vec<f64> = inside_by_step.iter().map(|&c| per_step(c)).collect();
        let half_width_by_step: Vec<f64> = half_width_sum_by_step
            .iter()
            .map(|&w| {
                if predictions == 0 {
                    0.0
                } else {
                    w / (2 * predictions) as f64
                }
            })
            .collect();
        let late: Vec<f64> = rmse_by_time
            .iter()
            .take(51)
            .skip(20)
            .flatten()
            .copied()
            .collect();
        Self {
            scenario: scenario.to_string(),
            predictor: config.kind.name().to_string(),
            propagation: variant_name(&config.propagation).to_string(),
            calibration: variant_name(&config.calibration).to_string(),
            confidence: config.confidence.at(1, config.horizon),
            seeds,
            horizon: config.horizon,
            rmse_at_mean: mean(&present),
            rmse_at,
            rmse_mean: mean(&all),
            rmse_mean_steps_20_50: mean(&late),
            coverage: mean(&coverage_by_step).unwrap_or(0.0),
            coverage_by_step,
            half_width_mean: mean(&half_width_by_step).unwrap_or(0.0),
            half_width_by_step,
            predictions,
            update_us_by_observations: by_observations(&update_us, update_observations),
            update_us: Percentiles::of(update_us),
        }
    }
}
