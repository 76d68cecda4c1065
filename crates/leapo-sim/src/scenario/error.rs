//! Scenario errors.

/// A scenario that cannot be loaded or simulated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// No built-in scenario of that name.
    #[error("unknown scenario `{name}` (built-in: {known}; or give a path ending in .toml)")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The built-in names.
        known: String,
    },
    /// The file could not be read.
    #[error("cannot read scenario file {path}: {message}")]
    Read {
        /// The path.
        path: String,
        /// The I/O error.
        message: String,
    },
    /// The TOML does not describe a scenario.
    #[error("scenario {origin} is not valid TOML for a scenario: {message}")]
    Parse {
        /// File or built-in name.
        origin: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A field out of range.
    #[error("scenario {scenario}: `{field}` {reason}")]
    Invalid {
        /// The scenario's name.
        scenario: String,
        /// The offending field.
        field: String,
        /// Why.
        reason: String,
    },
}
