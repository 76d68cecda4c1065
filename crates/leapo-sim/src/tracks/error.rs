//! Errors of the track evaluation: every data error names the file and the line.

use leapo_core::predictor::PredictorError;

/// Anything that stops `eval-tracks`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TracksError {
    /// A settings file or table with an unknown key or a bad value.
    #[error(transparent)]
    SettingsFile(#[from] crate::settings_loader::SettingsError),
    /// A track file that cannot be read or is malformed (names the file and line).
    #[error(transparent)]
    File(#[from] crate::track_file::TrackFileError),
    /// A command-line option or setting out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Why.
        reason: String,
    },
    /// Two sets of a scene's windows that must match (the predictor's and constant velocity's,
    /// to be combined) do not.
    #[error("scene combination: {reason}")]
    MismatchedWindows {
        /// How they differ.
        reason: String,
    },
    /// The predictor settings are invalid.
    #[error("predictor settings: {0}")]
    Settings(PredictorError),
    /// A predictor failed on a track.
    #[error("{path}: pedestrian {id}: {source}")]
    Predictor {
        /// The file.
        path: String,
        /// The pedestrian id.
        id: f64,
        /// The predictor's error.
        source: PredictorError,
    },
}
