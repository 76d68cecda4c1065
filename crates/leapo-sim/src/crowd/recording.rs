//! A recorded crowd replayed as obstacles: every track of a `frame ped_id x y` file is present
//! from its first to its last frame, its position interpolated linearly between frames.
//!
//! The people are non-reactive: they walk as recorded, whatever the robot does.

use std::path::Path;

use nalgebra::Vector2;

use super::CrowdError;
use crate::track_file::{read_rows, split_tracks};

/// One person's recorded track on the recording's clock.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedTrack {
    /// The file's pedestrian id.
    pub id: f64,
    /// Time of the first frame \[s\].
    pub start: f64,
    /// Positions at start, start + step, ... \[m\].
    pub positions: Vec<Vector2<f64>>,
}

/// A whole recording.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// The file as given.
    pub path: String,
    /// Seconds between frames.
    pub step: f64,
    /// Every track, in order of first appearance; a track's index is its obstacle id.
    pub tracks: Vec<RecordedTrack>,
    /// Bounding box of every recorded position, (min, max) \[m\].
    pub extent: (Vector2<f64>, Vector2<f64>),
}

/// Scene bounds [x_min, y_min, x_max, y_max] \[m\].
pub type Bounds = [f64; 4];

impl RecordedTrack {
    /// Time of the last frame \[s\].
    pub fn end(&self, step: f64) -> f64 {
        self.start + step * (self.positions.len() - 1) as f64
    }

    /// Where the person is at `time`, if the track is present then (between its first and last
    /// frame, both included).
    pub fn position_at(&self, time: f64, step: f64) -> Option<Vector2<f64>> {
        let s = (time - self.start) / step;
        let last = (self.positions.len() - 1) as f64;
        // A hair of tolerance so that a frame's own time is never lost to rounding.
        if !(-1e-9..=last + 1e-9).contains(&s) {
            return None;
        }
        let s = s.clamp(0.0, last);
        let k = (s.floor() as usize).min(self.positions.len().saturating_sub(2));
        let Some(next) = self.positions.get(k + 1) else {
            return Some(self.positions[k]);
        };
        let f = s - k as f64;
        Some(self.positions[k] + (next - self.positions[k]) * f)
    }

    /// The person's velocity at `time` \[m/s\]: that of the frame interval holding it (the
    /// interpolation's), zero for a one-frame track; `None` when absent then.
    pub fn velocity_at(&self, time: f64, step: f64) -> Option<Vector2<f64>> {
        self.position_at(time, step)?;
        let last = self.positions.len().saturating_sub(2);
        let k = (((time - self.start) / step).floor().max(0.0) as usize).min(last);
        Some(match self.positions.get(k + 1) {
            Some(next) => (next - self.positions[k]) / step,
            None => Vector2::zeros(),
        })
    }
}

impl Recording {
    /// Reads `path` (`frame ped_id x y`; the frame step is read from the data and is
    /// `step_seconds` long) and checks every position against `bounds`, when given.
    ///
    /// # Errors
    /// [`CrowdError::Recording`] for an unreadable or malformed file (file and line),
    /// [`CrowdError::OutsideScene`] for a position outside `bounds` (file and line),
    /// [`CrowdError::NoMotion`] when nobody is seen twice.
    pub fn load(
        path: &Path,
        step_seconds: f64,
        bounds: Option<Bounds>,
    ) -> Result<Self, CrowdError> {
        let name = path.display().to_string();
        let rows = read_rows(path)?;
        if let Some([x_min, y_min, x_max, y_max]) = bounds
            && let Some(r) = rows
                .iter()
                .find(|r| !(x_min..=x_max).contains(&r.x) || !(y_min..=y_max).contains(&r.y))
        {
            return Err(CrowdError::OutsideScene {
                path: name,
                line: r.line,
                id: r.id,
                x: r.x,
                y: r.y,
                x_min,
                x_max,
                y_min,
                y_max,
            });
        }
        let scene = split_tracks(&name, &rows, step_seconds)?;
        if scene.frame_step.is_none() {
            return Err(CrowdError::NoMotion { path: name });
        }
        let mut lo = Vector2::repeat(f64::INFINITY);
        let mut hi = Vector2::repeat(f64::NEG_INFINITY);
        let tracks = scene
            .tracks
            .into_iter()
            .map(|t| {
                for p in &t.positions {
                    lo = lo.inf(p);
                    hi = hi.sup(p);
                }
                RecordedTrack {
                    id: t.id,
                    start: t.times[0],
                    positions: t.positions,
                }
            })
            .collect();
        Ok(Self {
            path: name,
            step: step_seconds,
            tracks,
            extent: (lo, hi),
        })
    }

    /// The people present at `time` (recording clock): (track index, position).
    pub fn present_at(&self, time: f64) -> impl Iterator<Item = (usize, Vector2<f64>)> + '_ {
        self.tracks
            .iter()
            .enumerate()
            .filter_map(move |(j, t)| t.position_at(time, self.step).map(|p| (j, p)))
    }

    /// The recording's first and last frame times \[s\].
    pub fn span(&self) -> (f64, f64) {
        let first = self
            .tracks
            .iter()
            .map(|t| t.start)
            .fold(f64::INFINITY, f64::min);
        let last = self
            .tracks
            .iter()
            .map(|t| t.end(self.step))
            .fold(f64::NEG_INFINITY, f64::max);
        (first, last)
    }
}
