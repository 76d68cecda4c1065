//! Errors of the MCAP log writer.

/// Why a log could not be written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LogError {
    /// The file or its folder could not be created or written.
    #[error("cannot write the MCAP log {path}: {reason}")]
    Io {
        /// The log's path.
        path: String,
        /// The I/O error.
        reason: String,
    },
    /// The MCAP writer failed (adding a schema or channel, writing a message, or `finish`).
    #[error("MCAP writer failed during {stage}: {reason}")]
    Mcap {
        /// What it was doing: `schema`, `channel`, `message`, `metadata`, `finish` or `flush`.
        stage: &'static str,
        /// The writer's error.
        reason: String,
    },
}
