//! Errors of a `frame ped_id x y` file: every one names the file, and the line where there is one.

/// A track file that cannot be read or is malformed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackFileError {
    /// The file cannot be read.
    #[error("{path}: cannot read: {reason}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's reason.
        reason: String,
    },
    /// A line that is not four finite numbers `frame ped_id x y`.
    #[error("{path}:{line}: {reason}")]
    Malformed {
        /// The file.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// The same pedestrian twice in one frame.
    #[error(
        "{path}:{line}: pedestrian {id} appears twice at frame {frame} (first on line {first_line})"
    )]
    DuplicateObservation {
        /// The file.
        path: String,
        /// 1-based line of the second occurrence.
        line: usize,
        /// 1-based line of the first occurrence.
        first_line: usize,
        /// The frame number.
        frame: f64,
        /// The pedestrian id.
        id: f64,
    },
    /// Consecutive observations of one pedestrian that are not one frame step apart.
    #[error(
        "{path}:{line}: pedestrian {id} jumps from frame {previous_frame} (line {previous_line}) \
         to frame {frame}, but the file's frame step is {step}: a track must be observed at every \
         step"
    )]
    NonUniformStep {
        /// The file.
        path: String,
        /// 1-based line of the later observation.
        line: usize,
        /// 1-based line of the earlier observation.
        previous_line: usize,
        /// The earlier frame number.
        previous_frame: f64,
        /// The later frame number.
        frame: f64,
        /// The file's frame step (smallest step of any pedestrian).
        step: f64,
        /// The pedestrian id.
        id: f64,
    },
}
