//! The error type of the GRU module.

/// Errors reported by the GRU mean function and its trainer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GruError {
    /// An input value (a displacement component) was NaN or infinite.
    #[error("non-finite input at index {index}")]
    NonFiniteInput {
        /// Index of the offending displacement in the given slice.
        index: usize,
    },
    /// A settings field is out of its allowed range (its path from
    /// [`GruSettings`](super::GruSettings)).
    #[error("GRU: {0}")]
    InvalidSetting(#[from] crate::InvalidSetting),
    /// Two slices that must agree in length do not.
    #[error("{what} has length {actual}, expected {expected}")]
    LengthMismatch {
        /// Which slice has the wrong length.
        what: &'static str,
        /// The length required.
        expected: usize,
        /// The length given.
        actual: usize,
    },
}

crate::invalid_setting::maybe_invalid_setting!(GruError);
