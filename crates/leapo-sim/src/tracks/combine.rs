//! Scene-level online combination of a predictor's mean with constant velocity's.
//!
//! Which of two predictors is better depends on the scene: on noisy tracks (hotel) the GP's
//! smoothing of the velocity wins, on smooth, interpolated tracks (zara, univ) the last
//! displacement does, and a few points of one pedestrian cannot tell the two apart. The scene can:
//! per horizon step i, the weight w_i of the combined mean w m_p + (1 − w) m_cv is the one that
//! minimises the squared error of the scene's predictions realised so far (online least squares,
//! causal: a prediction made at frame f uses only the steps realised at frames ≤ f),
//! w_i = clamp(Σ e_cv·(e_cv − e_p) / Σ ‖e_cv − e_p‖², 0, 1), with e = truth − mean. Until step i
//! has `min_realised` realisations, w_i = ½.
//!
//! The combined variance is the two-component mixture's, per axis:
//! w v_p + (1 − w) v_cv + w (1 − w) (m_p − m_cv)².

use leapo_core::chance::box_quantile;
use serde::{Deserialize, Serialize};

use super::{WindowRecord, calibrate::prediction_order};

/// How a scene's predictions are combined with constant velocity's before scoring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SceneCombination {
    /// The predictor's own mean.
    #[default]
    None,
    /// The online least-squares weighting with constant velocity's mean, per horizon step.
    WithCv {
        /// Realisations of a step before its weight is fitted (½ until then).
        min_realised: usize,
    },
}

impl SceneCombination {
    /// `WithCv { min_realised: 20 }`.
    pub const WITH_CV: Self = Self::WithCv { min_realised: 20 };

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::WithCv { .. } => "with_cv",
        }
    }
}

/// The running sums of one horizon step's weight.
#[derive(Debug, Clone, Copy, Default)]
struct WeightSums {
    cross: f64,
    spread: f64,
    count: usize,
}

impl WeightSums {
    fn add(&mut self, e_p: nalgebra::Vector2<f64>, e_cv: nalgebra::Vector2<f64>) {
        let d = e_cv - e_p;
        self.cross += e_cv.dot(&d);
        self.spread += d.norm_squared();
        self.count += 1;
    }

    fn weight(&self, min_realised: usize) -> f64 {
        if self.count < min_realised || self.spread <= 0.0 {
            0.5
        } else {
            (self.cross / self.spread).clamp(0.0, 1.0)
        }
    }
}

/// Replaces `records` (the predictor's windows of one scene, per track) by their combination with
/// `cv` (constant velocity's windows of the same tracks, in the same order), in place:
/// errors, variances and box membership at `confidence`. Returns the weights w_1..w_H in force
/// at the scene's last prediction (empty without windows).
///
/// # Panics
/// If `cv` does not hold the same windows as `records` (same tracks, same ends): both come from
/// [`super::evaluate_track`] over the same tracks, so this is a bug, not bad input.
pub fn combine_scene(
    records: &mut [Vec<WindowRecord>],
    cv: &[Vec<WindowRecord>],
    frame_step: f64,
    confidence: f64,
    combination: SceneCombination,
) -> Vec<f64> {
    let SceneCombination::WithCv { min_realised } = combination else {
        return Vec::new();
    };
    assert_eq!(
        records.len(),
        cv.len(),
        "records and cv hold different tracks"
    );
    for (r, c) in records.iter().zip(cv) {
        assert!(
            r.len() == c.len() && r.iter().zip(c).all(|(a, b)| a.end == b.end),
            "records and cv hold different windows"
        );
    }
    let (order, realised) = prediction_order(records, frame_step);
    let Some(h) = order.first().map(|&(t, k)| records[t][k].errors.len()) else {
        return Vec::new();
    };
    // The original errors: a window's realisations feed the sums with the two predictors' own
    // errors, whatever weight it was itself combined with.
    let own: Vec<Vec<Vec<nalgebra::Vector2<f64>>>> = records
        .iter()
        .map(|w| w.iter().map(|r| r.errors.clone()).collect())
        .collect();
    let z = box_quantile(confidence);
    let mut sums = vec![WeightSums::default(); h];
    let mut next = 0;
    for &(t, k) in &order {
        let f = records[t][k].frame;
        while next < realised.len() && realised[next].0 <= f {
            let (_, i, rt, rk) = realised[next];
            sums[i].add(own[rt][rk][i], cv[rt][rk].errors[i]);
            next += 1;
        }
        let (r, c) = (&mut records[t][k], &cv[t][k]);
        for (i, s) in sums.iter().enumerate() {
            let w = s.weight(min_realised);
            let (e_p, e_cv) = (r.errors[i], c.errors[i]);
            let gap = e_cv - e_p;
            let e = e_p * w + e_cv * (1.0 - w);
            let v = (r.variance[i] * w + c.variance[i] * (1.0 - w))
                + gap.component_mul(&gap) * (w * (1.0 - w));
            r.errors[i] = e;
            r.variance[i] = v;
            r.inside[i] = (0..2).all(|a| e[a].abs() <= z * v[a].max(0.0).sqrt());
        }
    }
    sums.iter().map(|s| s.weight(min_realised)).collect()
}
