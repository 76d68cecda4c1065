//! Scene-level online conformal calibration of the boxes.
//!
//! A predictor that sees only a few points of a pedestrian (the strict protocol, or any obstacle
//! soon after detection) has no realised misses of its own for the far steps, so the per-obstacle
//! [`leapo_core::predictor::Calibration::MissFloor`] cannot correct them. A robot does see many
//! pedestrians: this calibration learns, per horizon step i, the scale of the boxes from the
//! predictions already realised for every pedestrian of the scene, causally (a prediction made at
//! frame f uses only the misses realised at frames ≤ f).
//!
//! Score of a realised step-i prediction: s = max over axes of |e_a| / √v_a (the box of
//! half-width c √v_a holds the truth iff s ≤ c). The calibrated half-width factor of a new
//! step-i prediction is the ⌈γ (n + 1)⌉-th smallest of the latest n ≤ `window` scores of step
//! i (split conformal over a rolling window); until step i has `min_scores` scores the model's
//! own box is kept. The variance is rescaled by (c / z)², z = Φ⁻¹((1 + √γ)/2), so the NLL scores
//! the calibrated distribution. Boxes may shrink as well as grow.

use std::collections::VecDeque;

use leapo_core::chance::box_quantile;
use serde::{Deserialize, Serialize};

use super::{
    NLL_MIN_VARIANCE, TracksError, WindowRecord,
    order::{SceneEvent, SceneOrder},
};

/// How the boxes of a scene's predictions are calibrated after the fact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SceneCalibration {
    /// The predictor's own boxes.
    #[default]
    None,
    /// Rolling split-conformal factor per horizon step over the scene's realised predictions.
    Conformal {
        /// Latest scores kept per step (500 when not given).
        #[serde(default = "default_window")]
        window: usize,
        /// Scores needed before a step is calibrated (50 when not given).
        #[serde(default = "default_min_scores")]
        min_scores: usize,
    },
}

const fn default_window() -> usize {
    500
}

const fn default_min_scores() -> usize {
    50
}

impl SceneCalibration {
    /// `Conformal { window: 500, min_scores: 50 }`. With 20, the first scores of a scene (from
    /// its first few pedestrians only) set factors that shrank the next ones' boxes to a few
    /// centimetres (hotel: NLL 5.2 against −0.1 with 50). What the bare name `conformal`
    /// means.
    pub const CONFORMAL: Self = Self::Conformal {
        window: default_window(),
        min_scores: default_min_scores(),
    };

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }
}

fn score(r: &WindowRecord, i: usize) -> f64 {
    let (e, v) = (r.errors[i], r.variance[i]);
    (0..2)
        .map(|a| e[a].abs() / v[a].max(NLL_MIN_VARIANCE).sqrt())
        .fold(0.0, f64::max)
}

/// Calibrates the windows of one scene in place. `tracks` holds the windows of each track;
/// `frame_step` is the scene's frame step, so that step i of a prediction made at frame f is
/// realised at frame f + i · `frame_step`.
///
/// # Errors
/// [`TracksError::MismatchedWindows`] for windows of different step counts; `tracks` is
/// unchanged then.
pub fn calibrate_scene(
    tracks: &mut [Vec<WindowRecord>],
    frame_step: f64,
    confidence: f64,
    calibration: SceneCalibration,
) -> Result<(), TracksError> {
    let SceneCalibration::Conformal { window, min_scores } = calibration else {
        return Ok(());
    };
    let z = box_quantile(confidence);
    // Scores use the model's variance, which calibration leaves untouched until the window
    // itself is calibrated below (a window is calibrated when it is made, before any of its
    // steps is realised).
    let order = SceneOrder::new(tracks, frame_step)?;
    let h = order.horizon();
    let model_scores: Vec<Vec<Vec<f64>>> = tracks
        .iter()
        .map(|w| {
            w.iter()
                .map(|r| (0..h).map(|i| score(r, i)).collect())
                .collect()
        })
        .collect();
    let mut buffers: Vec<VecDeque<f64>> = vec![VecDeque::with_capacity(window + 1); h];
    let mut sorted = Vec::with_capacity(window);
    for event in order.events() {
        match event {
            SceneEvent::Realised {
                step: i,
                track: t,
                window: k,
            } => {
                buffers[i].push_back(model_scores[t][k][i]);
                if buffers[i].len() > window {
                    buffers[i].pop_front();
                }
            }
            SceneEvent::Predicted {
                track: t,
                window: k,
            } => {
                let r = &mut tracks[t][k];
                for i in 0..h {
                    let n = buffers[i].len();
                    if n < min_scores {
                        continue;
                    }
                    sorted.clear();
                    sorted.extend(buffers[i].iter().copied());
                    sorted.sort_by(f64::total_cmp);
                    let rank = ((confidence * (n + 1) as f64).ceil() as usize).clamp(1, n);
                    let c = sorted[rank - 1];
                    r.inside[i] = model_scores[t][k][i] <= c;
                    let ratio = (c / z).powi(2);
                    r.variance[i] = r.variance[i].map(|v| v.max(NLL_MIN_VARIANCE) * ratio);
                }
            }
        }
    }
    Ok(())
}
