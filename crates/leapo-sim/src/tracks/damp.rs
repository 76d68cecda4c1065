//! Scene-level online damping of the predicted displacements.
//!
//! When a pedestrian may turn, slow down or stop, the point forecast with the least expected
//! distance error lies short of the straight extrapolation, the more so the further ahead and the
//! more often people of the scene change course: a property of the scene, which its realised
//! predictions show. Per horizon step i, the predicted displacement from the last observed
//! position, d_i, is scaled by the factor α_i of the grid 0.60, 0.61, …, 1.10 whose damped
//! predictions of the scene's realised step-i windows have the least summed distance error
//! ([`super::leader::StepLeader`]; causal: a prediction made at frame f uses only the steps
//! realised at frames ≤ f). Until step i has `min_realised` realisations, α_i = 1. The
//! variance is kept: the box moves with its centre, and the scene calibration, applied after,
//! rescales it.

use leapo_core::chance::box_quantile;
use serde::{Deserialize, Serialize};

use super::{
    TracksError, WindowRecord,
    evaluate::box_holds,
    leader::{StepLeader, grid},
    order::SceneOrder,
};

/// How a scene's predicted displacements are damped before scoring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SceneDamping {
    /// The displacements as predicted.
    #[default]
    None,
    /// Per horizon step, the factor that the scene's realised predictions favour.
    Fitted {
        /// Realisations of a step before its factor is chosen (1 until then; 50 when not
        /// given).
        #[serde(default = "default_min_realised")]
        min_realised: usize,
    },
}

const fn default_min_realised() -> usize {
    50
}

impl SceneDamping {
    /// `Fitted { min_realised: 50 }`, what the bare name `fitted` means.
    pub const FITTED: Self = Self::Fitted {
        min_realised: default_min_realised(),
    };

    /// Its name in reports.
    pub fn name(&self) -> &'static str {
        crate::settings_loader::variant_name(self)
    }
}

/// Damps the displacements of one scene's windows (`records`, per track) in place: errors,
/// displacements and box membership at `confidence`. Returns the factors α_1..α_H in force at
/// the scene's last prediction (empty without windows or without damping).
///
/// # Errors
/// [`TracksError::MismatchedWindows`] for windows of different step counts; `records` is
/// unchanged then.
pub fn damp_scene(
    records: &mut [Vec<WindowRecord>],
    frame_step: f64,
    confidence: f64,
    damping: SceneDamping,
) -> Result<Vec<f64>, TracksError> {
    let SceneDamping::Fitted { min_realised } = damping else {
        return Ok(Vec::new());
    };
    let order = SceneOrder::new(records, frame_step)?;
    let h = order.horizon();
    if h == 0 {
        return Ok(Vec::new());
    }
    // Undamped errors and displacements: what the leader learns from.
    let own = records.to_vec();
    let z = box_quantile(confidence);
    let mut leader = StepLeader::new(grid(0.6, 1.1, 51), h, min_realised);
    // True minus damped mean: e + (1 − α) d.
    let damped = |t: usize, k: usize, i: usize, a: f64| {
        let r: &WindowRecord = &own[t][k];
        r.errors[i] + r.displacement[i] * (1.0 - a)
    };
    leader.walk(
        &order,
        |t, k, i, a| damped(t, k, i, a).norm(),
        |t, k, i, a| {
            let a = a.unwrap_or(1.0);
            let e = damped(t, k, i, a);
            let r = &mut records[t][k];
            r.errors[i] = e;
            r.displacement[i] = own[t][k].displacement[i] * a;
            r.inside[i] = box_holds(e, r.variance[i], z);
        },
    );
    Ok((0..h).map(|i| leader.choice(i).unwrap_or(1.0)).collect())
}
