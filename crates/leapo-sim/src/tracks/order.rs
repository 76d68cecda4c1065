//! The order in which a scene's predictions are made and realised: what the scene-level
//! learners ([`super::combine_scene`], [`super::damp_scene`], [`super::calibrate_scene`]) walk
//! through, so that each stays causal.

use super::{TracksError, WindowRecord};

/// A scene's windows in prediction order (frame, then track, then position: deterministic), and
/// every step's realisation in frame order: step i (from 0) of a prediction made at frame f is
/// realised at frame f + (i + 1) · `frame_step`.
pub(super) struct SceneOrder {
    /// (frame, track, window), sorted.
    predictions: Vec<(f64, usize, usize)>,
    /// (frame realised, step, track, window), sorted.
    realisations: Vec<(f64, usize, usize, usize)>,
    horizon: usize,
}

impl SceneOrder {
    /// # Errors
    /// [`TracksError::MismatchedWindows`] unless every window has the same number of steps in
    /// each of its fields: the learners index them all by step.
    pub(super) fn new(tracks: &[Vec<WindowRecord>], frame_step: f64) -> Result<Self, TracksError> {
        let horizon = check_steps(tracks)?;
        let mut predictions: Vec<(f64, usize, usize)> = tracks
            .iter()
            .enumerate()
            .flat_map(|(t, w)| w.iter().enumerate().map(move |(k, r)| (r.frame, t, k)))
            .collect();
        predictions.sort_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
        let mut realisations: Vec<(f64, usize, usize, usize)> = predictions
            .iter()
            .flat_map(|&(f, t, k)| {
                (0..tracks[t][k].errors.len())
                    .map(move |i| (f + (i + 1) as f64 * frame_step, i, t, k))
            })
            .collect();
        realisations.sort_by(|a, b| {
            a.0.total_cmp(&b.0)
                .then((a.1, a.2, a.3).cmp(&(b.1, b.2, b.3)))
        });
        Ok(Self {
            predictions,
            realisations,
            horizon,
        })
    }

    /// Steps per prediction (0 for a scene without windows).
    pub(super) fn horizon(&self) -> usize {
        self.horizon
    }

    /// The scene's events in causal order: before each prediction, the realisation of every
    /// step realised at or before its frame.
    pub(super) fn events(&self) -> impl Iterator<Item = SceneEvent> + '_ {
        let mut next = 0;
        self.predictions.iter().flat_map(move |&(f, t, k)| {
            let start = next;
            while self.realisations.get(next).is_some_and(|r| r.0 <= f) {
                next += 1;
            }
            self.realisations[start..next]
                .iter()
                .map(|&(_, step, track, window)| SceneEvent::Realised {
                    step,
                    track,
                    window,
                })
                .chain(std::iter::once(SceneEvent::Predicted {
                    track: t,
                    window: k,
                }))
        })
    }
}

/// One event of [`SceneOrder::events`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum SceneEvent {
    /// Step `step` (from 0) of window `window` of track `track` is realised.
    Realised {
        step: usize,
        track: usize,
        window: usize,
    },
    /// Window `window` of track `track` is predicted.
    Predicted { track: usize, window: usize },
}

/// The scene's steps per window, checking that every window has that many in each of its fields.
///
/// # Errors
/// [`TracksError::MismatchedWindows`] naming the first window that differs.
pub(super) fn check_steps(tracks: &[Vec<WindowRecord>]) -> Result<usize, TracksError> {
    let horizon = tracks.iter().flatten().next().map_or(0, |r| r.errors.len());
    for (t, windows) in tracks.iter().enumerate() {
        for (k, r) in windows.iter().enumerate() {
            let steps = [
                r.errors.len(),
                r.displacement.len(),
                r.variance.len(),
                r.inside.len(),
            ];
            if steps.iter().any(|&n| n != horizon) {
                return Err(TracksError::MismatchedWindows {
                    reason: format!(
                        "track {t}, window {k}: {steps:?} steps (errors, displacement, \
                         variance, inside) where the scene's first window has {horizon}"
                    ),
                });
            }
        }
    }
    Ok(horizon)
}
