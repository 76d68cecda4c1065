//! The predictor presets: which obstacles the settings are tuned for.
//!
//! The core defaults are tuned for the paper's simulated vehicles: 0.1 s steps, speeds of a few
//! m/s, detected well before they matter. Pedestrians walk at about 1.3 m/s, stand still for long
//! stretches, and in the literature's protocol are seen for only 8 points (7 displacements), so
//! they get a walker's priors (chosen on ETH/UCY by `leapo-sim eval-tracks`, figures in
//! `docs/results/`):
//! - a walker's GP prior (σ_f² = 0.5 (m/s)², ℓ = 2 s, σ² = 0.02), fitted from 4 points, because
//!   the vehicle prior (σ_f² = 25 (m/s)², σ² = 1) is kept until 8 points and a strict window
//!   would never be fitted;
//! - a GRU learning rate of 1e-4, which keeps the GRU near its residual skip on 4-7
//!   displacements (the vehicle rate 0.002 overfits them);
//! - n0 = 5, so that the learned mean is used inside an 8-point window.

use serde::{Deserialize, Serialize};

use super::{
    Calibration, ConstantMean, ConstantVelocitySettings, CoordinatedTurnSettings, PredictorSettings,
};
use crate::{
    chance::ConfidenceSchedule,
    gp::{GpBounds, GpHyperparameters, GpSettings},
    gru::GruSettings,
};

/// Which obstacles a predictor's settings are tuned for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PredictorPreset {
    /// The core defaults ([`PredictorSettings::default`] and its siblings): the paper's
    /// vehicles.
    #[default]
    Core,
    /// Walkers: [`pedestrian_settings`], [`pedestrian_cv_settings`],
    /// [`pedestrian_ct_settings`].
    Pedestrian,
}

/// LEAP-O settings for pedestrians at step `dt` and horizon `horizon` (both kinds of mean).
pub fn pedestrian_settings(
    dt: f64,
    horizon: usize,
    confidence: ConfidenceSchedule,
) -> PredictorSettings {
    let core = PredictorSettings::default();
    PredictorSettings {
        horizon,
        dt,
        confidence,
        gru_min_points: 5,
        // The pedestrian rows were chosen with the miss floor (the core default before it
        // moved to the miss ratio); eval-tracks' scene calibration corrects the boxes after.
        calibration: Calibration::MISS_FLOOR,
        // The pedestrian rows were chosen with the fitted constant; the core default moved to
        // zero with its near-fixed vehicle prior, which this preset does not use.
        constant_mean: ConstantMean::Fitted,
        gp: GpSettings {
            initial: GpHyperparameters {
                signal_variance: 0.5,
                length_scale: 2.0,
                noise_variance: 0.02,
            },
            bounds: GpBounds {
                lower: GpHyperparameters {
                    signal_variance: 1e-4,
                    length_scale: dt,
                    noise_variance: 1e-4,
                },
                upper: GpHyperparameters {
                    signal_variance: 10.0,
                    length_scale: 30.0,
                    noise_variance: 1.0,
                },
            },
            min_points_to_fit: 4,
            // The core prior's medians are a vehicle's (σ_f² 25 (m/s)²); the pedestrian rows
            // were chosen by maximum likelihood within these bounds.
            prior: None,
            ..core.gp
        },
        gru: GruSettings {
            learning_rate: 1e-4,
            ..core.gru
        },
        ..core
    }
}

/// Constant-velocity settings for pedestrians: the speed-change prior of a walker, not a car.
pub fn pedestrian_cv_settings(
    dt: f64,
    horizon: usize,
    confidence: ConfidenceSchedule,
) -> ConstantVelocitySettings {
    ConstantVelocitySettings {
        horizon,
        dt,
        confidence,
        prior_speed_std: 0.5,
        ..ConstantVelocitySettings::default()
    }
}

/// Coordinated-turn settings for pedestrians: a walker's velocity noise and turn rates.
pub fn pedestrian_ct_settings(
    dt: f64,
    horizon: usize,
    confidence: ConfidenceSchedule,
) -> CoordinatedTurnSettings {
    CoordinatedTurnSettings {
        horizon,
        dt,
        confidence,
        velocity_noise: 0.05,
        velocity_diffusion: 0.05,
        // As the LEAP-O preset's: the pedestrian rows were chosen with the miss floor.
        calibration: Calibration::MISS_FLOOR,
        ..CoordinatedTurnSettings::default()
    }
}
