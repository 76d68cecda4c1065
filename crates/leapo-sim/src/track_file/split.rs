//! From rows to tracks: one per pedestrian, one frame step apart.

use std::collections::HashMap;

use nalgebra::Vector2;

use super::{Row, TrackFileError};

/// One pedestrian's observations, in frame order, one frame step apart.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// The pedestrian id.
    pub id: f64,
    /// Frame numbers.
    pub frames: Vec<f64>,
    /// Times, seconds: frame steps since the file's first frame times `dt`.
    pub times: Vec<f64>,
    /// Positions, metres.
    pub positions: Vec<Vector2<f64>>,
    /// 1-based line of each observation.
    pub lines: Vec<usize>,
}

impl Track {
    /// Observations.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// Whether it has no observation.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }
}

/// The tracks of one file.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneTracks {
    /// Frame numbers per step: the smallest difference between consecutive frames of one
    /// pedestrian. `None` when no pedestrian is seen twice.
    pub frame_step: Option<f64>,
    /// One track per pedestrian id, in order of first appearance in the file.
    pub tracks: Vec<Track>,
}

/// Splits the rows of file `path` into one track per pedestrian id.
///
/// Rules: the rows need not be sorted (each track is sorted by frame); the frame step is read
/// from the data, as the smallest difference between consecutive frames of one pedestrian; one
/// step is `dt` seconds. Every pedestrian must then be seen at every step from its first frame to
/// its last, once per frame.
///
/// # Errors
/// The error with the smallest line number among: [`TrackFileError::DuplicateObservation`] (a
/// (frame, id) pair seen twice), [`TrackFileError::NonUniformStep`] (a track that skips frames or
/// steps by a different amount).
pub fn split_tracks(path: &str, rows: &[Row], dt: f64) -> Result<SceneTracks, TrackFileError> {
    let mut index: HashMap<u64, usize> = HashMap::new();
    let mut grouped: Vec<Vec<Row>> = Vec::new();
    for row in rows {
        let k = *index.entry(row.id.to_bits()).or_insert_with(|| {
            grouped.push(Vec::new());
            grouped.len() - 1
        });
        grouped[k].push(*row);
    }
    for g in &mut grouped {
        g.sort_by(|a, b| a.frame.total_cmp(&b.frame).then(a.line.cmp(&b.line)));
    }
    // Duplicates first: they would read as a zero step.
    let duplicate = grouped
        .iter()
        .flat_map(|g| g.windows(2))
        .filter(|w| w[0].frame == w[1].frame)
        .min_by_key(|w| w[1].line);
    if let Some(w) = duplicate {
        return Err(TrackFileError::DuplicateObservation {
            path: path.to_string(),
            line: w[1].line,
            first_line: w[0].line,
            frame: w[1].frame,
            id: w[1].id,
        });
    }
    let frame_step = grouped
        .iter()
        .flat_map(|g| g.windows(2))
        .map(|w| w[1].frame - w[0].frame)
        .min_by(f64::total_cmp);
    let first_frame = rows.iter().map(|r| r.frame).min_by(f64::total_cmp);
    let (Some(step), Some(first_frame)) = (frame_step, first_frame) else {
        // Nobody is seen twice: single-point tracks.
        let tracks = grouped.iter().map(|g| track(g, |_| 0.0)).collect();
        return Ok(SceneTracks {
            frame_step: None,
            tracks,
        });
    };
    let tolerance = 1e-9 * step.max(1.0);
    let jump = grouped
        .iter()
        .flat_map(|g| g.windows(2))
        .filter(|w| (w[1].frame - w[0].frame - step).abs() > tolerance)
        .min_by_key(|w| w[1].line);
    if let Some(w) = jump {
        return Err(TrackFileError::NonUniformStep {
            path: path.to_string(),
            line: w[1].line,
            previous_line: w[0].line,
            previous_frame: w[0].frame,
            frame: w[1].frame,
            step,
            id: w[1].id,
        });
    }
    let time = |frame: f64| ((frame - first_frame) / step).round() * dt;
    Ok(SceneTracks {
        frame_step: Some(step),
        tracks: grouped.iter().map(|g| track(g, time)).collect(),
    })
}

fn track(rows: &[Row], time: impl Fn(f64) -> f64) -> Track {
    Track {
        id: rows[0].id,
        frames: rows.iter().map(|r| r.frame).collect(),
        times: rows.iter().map(|r| time(r.frame)).collect(),
        positions: rows.iter().map(|r| Vector2::new(r.x, r.y)).collect(),
        lines: rows.iter().map(|r| r.line).collect(),
    }
}
