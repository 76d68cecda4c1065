//! Scene-level online combination of a predictor's mean with constant velocity's.
//!
//! Which of two predictors is better depends on the scene: on noisy tracks (hotel) the GP's
//! smoothing of the velocity wins, on smooth, interpolated tracks (zara, univ) the last
//! displacement does, and a few points of one pedestrian cannot tell the two apart. The scene can:
//! per horizon step i, the combined mean is w_i m_p + (1 − w_i) m_cv, with w_i the value of the
//! grid 0, 0.05, …, 1 whose combined predictions of the scene's realised step-i windows have the
//! least summed distance error ([`super::leader::StepLeader`]; causal: a prediction made at frame
//! f uses only the steps realised at frames ≤ f). Until step i has `min_realised`
//! realisations, w_i = ½.
//!
//! The combined variance is the two-component mixture's, per axis:
//! w v_p + (1 − w) v_cv + w (1 − w) (m_p − m_cv)².

use leapo_core::chance::box_quantile;
use serde::{Deserialize, Serialize};

use super::{
    TracksError, WindowRecord,
    evaluate::box_holds,
    leader::{StepLeader, grid},
    order::{SceneOrder, check_steps},
};

/// How a scene's predictions are combined with constant velocity's before scoring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SceneCombination {
    /// The predictor's own mean.
    #[default]
    None,
    /// Per horizon step, the weight with constant velocity's mean that the scene's realised
    /// predictions favour.
    WithCv {
        /// Realisations of a step before its weight is chosen (½ until then; 50 when not
        /// given).
        #[serde(default = "default_min_realised")]
        min_realised: usize,
    },
}

const fn default_min_realised() -> usize {
    50
}

impl SceneCombination {
    /// `WithCv { min_realised: 50 }`, what the bare name `with_cv` means.
    pub const WITH_CV: Self = Self::WithCv {
        min_realised: default_min_realised(),
    };

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }
}

/// Replaces `records` (the predictor's windows of one scene, per track) by their combination with
/// `cv` (constant velocity's windows of the same tracks, in the same order), in place:
/// errors, displacements, variances and box membership at `confidence`. Returns the weights
/// w_1..w_H in force at the scene's last prediction (empty without windows).
///
/// # Errors
/// [`TracksError::MismatchedWindows`] if `cv` does not hold the same windows as `records`
/// (same tracks, same ends, same horizon); `records` is unchanged then.
pub fn combine_scene(
    records: &mut [Vec<WindowRecord>],
    cv: &[Vec<WindowRecord>],
    frame_step: f64,
    confidence: f64,
    combination: SceneCombination,
) -> Result<Vec<f64>, TracksError> {
    let SceneCombination::WithCv { min_realised } = combination else {
        return Ok(Vec::new());
    };
    check_same_windows(records, cv)?;
    let order = SceneOrder::new(records, frame_step)?;
    let h = order.horizon();
    if h == 0 {
        return Ok(Vec::new());
    }
    // The original errors: a window's realisations feed the leader with the two predictors' own
    // errors, whatever weight it was itself combined with.
    let own = records.to_vec();
    let z = box_quantile(confidence);
    let mut leader = StepLeader::new(grid(0.0, 1.0, 21), h, min_realised);
    leader.walk(
        &order,
        |t, k, i, w| (own[t][k].errors[i] * w + cv[t][k].errors[i] * (1.0 - w)).norm(),
        |t, k, i, w| {
            let w = w.unwrap_or(0.5);
            let (r, c) = (&mut records[t][k], &cv[t][k]);
            let gap = c.errors[i] - r.errors[i];
            let e = r.errors[i] * w + c.errors[i] * (1.0 - w);
            let v = (r.variance[i] * w + c.variance[i] * (1.0 - w))
                + gap.component_mul(&gap) * (w * (1.0 - w));
            r.errors[i] = e;
            r.displacement[i] = r.displacement[i] * w + c.displacement[i] * (1.0 - w);
            r.variance[i] = v;
            r.inside[i] = box_holds(e, v, z);
        },
    );
    Ok((0..h).map(|i| leader.choice(i).unwrap_or(0.5)).collect())
}

/// Whether `records` and `cv` hold the same windows (same tracks, same ends) with as many steps;
/// each set's own consistency is [`check_steps`]'.
fn check_same_windows(
    records: &[Vec<WindowRecord>],
    cv: &[Vec<WindowRecord>],
) -> Result<(), TracksError> {
    let mismatch = |reason: String| Err(TracksError::MismatchedWindows { reason });
    if records.len() != cv.len() {
        return mismatch(format!(
            "{} tracks against constant velocity's {}",
            records.len(),
            cv.len()
        ));
    }
    for (t, (r, c)) in records.iter().zip(cv).enumerate() {
        if r.len() != c.len() {
            return mismatch(format!(
                "track {t}: {} windows against constant velocity's {}",
                r.len(),
                c.len()
            ));
        }
        for (k, (a, b)) in r.iter().zip(c).enumerate() {
            if a.end != b.end || a.errors.len() != b.errors.len() {
                return mismatch(format!(
                    "track {t}, window {k}: ends at {} with {} steps against {} with {}",
                    a.end,
                    a.errors.len(),
                    b.end,
                    b.errors.len()
                ));
            }
        }
    }
    check_steps(cv).map(|_| ())
}
