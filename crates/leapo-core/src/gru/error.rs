//! The error type of the GRU module.

use std::fmt;

/// Errors reported by the GRU mean function and its trainer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum GruError {
    /// An input value (a displacement component) was NaN or infinite.
    NonFiniteInput {
        /// Index of the offending displacement in the given slice.
        index: usize,
    },
    /// A settings field is out of its allowed range.
    InvalidSettings {
        /// Name of the field, as spelt in `GruSettings`.
        field: &'static str,
        /// Why the value is rejected.
        reason: &'static str,
    },
    /// Two slices that must agree in length do not.
    LengthMismatch {
        /// Which slice has the wrong length.
        what: &'static str,
        /// The length required.
        expected: usize,
        /// The length given.
        actual: usize,
    },
}

impl fmt::Display for GruError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteInput { index } => {
                write!(f, "non-finite input at index {index}")
            }
            Self::InvalidSettings { field, reason } => {
                write!(f, "invalid GRU setting `{field}`: {reason}")
            }
            Self::LengthMismatch {
                what,
                expected,
                actual,
            } => write!(f, "length of {what} is {actual}, expected {expected}"),
        }
    }
}

impl std::error::Error for GruError {}
