//! Errors of the MCAP log writer and the live view.

/// Why a log could not be written or a run not served.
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
        /// What it was doing: `header`, `channel`, `encode`, `message`, `metadata` or `finish`.
        stage: &'static str,
        /// The writer's error.
        reason: String,
    },
    /// The live WebSocket server could not start (a port in use) or failed.
    #[error("the live WebSocket server failed: {reason}")]
    Server {
        /// The server's error.
        reason: String,
    },
    /// A setting of the live view is out of range.
    #[error("invalid live setting `{field}`: {reason}")]
    InvalidSetting {
        /// The setting.
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
}
