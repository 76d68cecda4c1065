//! Errors of a crowd scenario: every data error names the file and the line.

use crate::track_file::TrackFileError;

/// A crowd scenario or recording that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CrowdError {
    /// The recording is unreadable or malformed (names the file and line).
    #[error(transparent)]
    Recording(#[from] TrackFileError),
    /// A recorded position outside the scenario's scene bounds.
    #[error(
        "{path}:{line}: pedestrian {id} at ({x}, {y}) is outside the scene \
         [{x_min}, {x_max}] x [{y_min}, {y_max}]"
    )]
    OutsideScene {
        /// The recording.
        path: String,
        /// 1-based line.
        line: usize,
        /// The pedestrian id.
        id: f64,
        /// Its position, m.
        x: f64,
        /// Its position, m.
        y: f64,
        /// The scene's bounds, m.
        x_min: f64,
        /// The scene's bounds, m.
        x_max: f64,
        /// The scene's bounds, m.
        y_min: f64,
        /// The scene's bounds, m.
        y_max: f64,
    },
    /// A recording with no pedestrian seen twice: it has no motion to replay.
    #[error("{path}: no pedestrian is observed at two frames, nothing to replay")]
    NoMotion {
        /// The recording.
        path: String,
    },
    /// The scenario TOML cannot be read or parsed.
    #[error("crowd scenario {origin}: {message}")]
    Parse {
        /// File name.
        origin: String,
        /// The reader's or parser's message (with line and column).
        message: String,
    },
    /// A scenario field out of range.
    #[error("crowd scenario {scenario}: `{field}` {reason}")]
    Invalid {
        /// The scenario's name.
        scenario: String,
        /// The offending field.
        field: String,
        /// Why.
        reason: String,
    },
    /// No start and goal could be placed clear of people.
    #[error("{scene}: episode {episode}: no start clear of people found in {attempts} draws")]
    Placement {
        /// The scene.
        scene: String,
        /// Episode index.
        episode: usize,
        /// Draws tried.
        attempts: usize,
    },
}
