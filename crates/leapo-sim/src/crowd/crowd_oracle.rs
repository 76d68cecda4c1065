//! The oracle among the crowd: it knows each person's future, read from the recording or from
//! a copy of the ORCA crowd rolled forward every period ([`super::OrcaCrowd::futures`]), so the
//! episodes it runs are the ceiling of any predictor (what is left is the planner's and the
//! task's).

use std::{
    collections::BTreeMap,
    sync::{Arc, RwLock},
};

use leapo_core::chance::ConfidenceSchedule;
use nalgebra::Vector2;

use super::RecordedTrack;
use crate::oracle::{KnownFuture, Moments, Oracle};

/// Every present ORCA person's positions at iτ from now, i = 1..=H, by id: the episode writes
/// it each period, the oracles read it.
pub type SharedFutures = Arc<RwLock<BTreeMap<usize, Vec<Vector2<f64>>>>>;

/// Where the crowd oracle reads a person's future.
#[derive(Debug, Clone)]
pub enum CrowdFuture {
    /// A recorded track, whose recording time is `clock` plus the observations' times.
    Recorded {
        /// The track.
        track: RecordedTrack,
        /// Seconds between its frames.
        step: f64,
        /// Recording time at observation time 0 \[s\].
        clock: f64,
    },
    /// Person `id`'s entry of the shared futures.
    Simulated {
        /// The ORCA person's id.
        id: usize,
        /// The futures the episode writes.
        futures: SharedFutures,
    },
}

/// Predicts a person's positions p̄_i = p(t + iτ) from their future, with zero variance (the
/// boxes are the person's disc); past a track's end, or without a future, the last position.
pub type CrowdOracle = Oracle<CrowdFuture>;

/// With zero variance every γ gives the same (empty) inflation.
const ANY_CONFIDENCE: ConfidenceSchedule = ConfidenceSchedule::Constant(0.95);

impl Oracle<CrowdFuture> {
    /// The oracle of `track` (frames `step` seconds apart), whose recording time is `clock`
    /// plus the observations' times; H = `horizon` steps of `dt` seconds.
    pub fn recorded(track: RecordedTrack, step: f64, clock: f64, horizon: usize, dt: f64) -> Self {
        let future = CrowdFuture::Recorded { track, step, clock };
        Self::with_future(future, horizon, dt, ANY_CONFIDENCE)
    }

    /// The oracle of ORCA person `id`, reading `futures`; H = `horizon` steps of `dt` seconds.
    pub fn simulated(id: usize, futures: SharedFutures, horizon: usize, dt: f64) -> Self {
        let future = CrowdFuture::Simulated { id, futures };
        Self::with_future(future, horizon, dt, ANY_CONFIDENCE)
    }
}

impl KnownFuture for CrowdFuture {
    fn predict_from(&self, (_, position): (f64, Vector2<f64>), _: f64, times: &[f64]) -> Moments {
        let horizon = times.len();
        let mean = match self {
            Self::Recorded { track, step, clock } => {
                let end = track.end(*step);
                times
                    .iter()
                    .map(|&ti| {
                        track
                            .position_at((clock + ti).min(end), *step)
                            .unwrap_or(position)
                    })
                    .collect()
            }
            Self::Simulated { id, futures } => {
                let futures = futures
                    .read()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                match futures.get(id) {
                    Some(f) if f.len() == horizon => f.clone(),
                    _ => vec![position; horizon],
                }
            }
        };
        (mean, vec![Vector2::zeros(); horizon])
    }
}
