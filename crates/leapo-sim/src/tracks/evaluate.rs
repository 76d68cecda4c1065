//! Running a predictor over a track's windows under a protocol.

use std::time::Instant;

use leapo_core::predictor::{Prediction, PredictorError};
use nalgebra::Vector2;

use super::{Protocol, TracksConfig};
use crate::{sim_predictor_choice::SimPredictorChoice, track_file::Track};

/// One scored prediction: made after observing point `end` of a track, for the next `pred`.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowRecord {
    /// Index of the last observed point in its track.
    pub end: usize,
    /// Frame number of the last observed point.
    pub frame: f64,
    /// True minus predicted position at steps 1..pred.
    pub errors: Vec<Vector2<f64>>,
    /// Predicted position minus the last observed one at steps 1..pred.
    pub displacement: Vec<Vector2<f64>>,
    /// Predicted per-axis variance at steps 1..pred.
    pub variance: Vec<Vector2<f64>>,
    /// Whether the true position lies in the predicted box, steps 1..pred.
    pub inside: Vec<bool>,
    /// Wall time to produce the prediction, µs: strict, the `obs` observations and the
    /// prediction of a fresh predictor; online, the latest observation and the prediction.
    pub predict_us: f64,
}

/// Whether the box of per-axis half-widths z √v around the mean holds the truth, given the error
/// e = truth − mean: what the scene learners recompute after moving a mean or a variance.
pub(super) fn box_holds(e: Vector2<f64>, v: Vector2<f64>, z: f64) -> bool {
    (0..2).all(|a| e[a].abs() <= z * v[a].max(0.0).sqrt())
}

fn record(track: &Track, end: usize, prediction: &Prediction, predict_us: f64) -> WindowRecord {
    let h = prediction.len();
    let future = &track.positions[end + 1..=end + h];
    WindowRecord {
        end,
        frame: track.frames[end],
        errors: future
            .iter()
            .zip(prediction.mean())
            .map(|(p, m)| p - m)
            .collect(),
        displacement: prediction
            .mean()
            .iter()
            .map(|m| m - track.positions[end])
            .collect(),
        variance: prediction.variance().to_vec(),
        inside: future
            .iter()
            .enumerate()
            .map(|(i, p)| prediction.box_contains(i + 1, p) == Some(true))
            .collect(),
        predict_us,
    }
}

/// Every window of `track` predicted by a fresh predictor built from `settings` (one per
/// window, or one per track) under `config.protocol`.
///
/// # Errors
/// The predictor's first error.
pub fn evaluate_track(
    track: &Track,
    config: &TracksConfig,
    settings: &SimPredictorChoice,
) -> Result<Vec<WindowRecord>, PredictorError> {
    let ends = window_ends(track.len(), config.obs, config.pred);
    let mut records = Vec::with_capacity(ends.len());
    match config.protocol {
        Protocol::Strict => {
            for end in ends {
                let mut predictor = settings.build(None)?;
                let start = Instant::now();
                for j in end + 1 - config.obs..=end {
                    predictor.observe(track.times[j], track.positions[j])?;
                }
                let prediction = predictor.predict()?;
                let us = start.elapsed().as_secs_f64() * 1e6;
                records.push(record(track, end, &prediction, us));
            }
        }
        Protocol::Online => {
            if ends.is_empty() {
                return Ok(records);
            }
            let mut predictor = settings.build(None)?;
            for j in 0..ends.end {
                let start = Instant::now();
                predictor.observe(track.times[j], track.positions[j])?;
                if ends.contains(&j) {
                    let prediction = predictor.predict()?;
                    let us = start.elapsed().as_secs_f64() * 1e6;
                    records.push(record(track, j, &prediction, us));
                }
            }
        }
    }
    Ok(records)
}

/// The indices k of the last observed point of every window of a track of `len` points with
/// `obs` observed points (k − obs + 1 ..= k) and `pred` future points (k + 1 ..= k + pred).
pub fn window_ends(len: usize, obs: usize, pred: usize) -> std::ops::Range<usize> {
    if obs == 0 || len < obs + pred {
        return 0..0;
    }
    obs - 1..len - pred
}
