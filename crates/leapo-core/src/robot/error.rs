use thiserror::Error;

/// An invalid robot parameter.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RobotError {
    /// A model or shape parameter is out of its valid range.
    #[error("invalid robot parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the offending field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What the valid range is.
        reason: &'static str,
    },
}
