//! The one shape of an "invalid setting" error, shared by every settings type of the crate.

use std::fmt::Display;

/// A setting out of its valid range. Every module error embeds it in its `InvalidSetting`
/// variant ([`GpError`](crate::gp::GpError), [`GruError`](crate::gru::GruError),
/// [`PredictorError`](crate::predictor::PredictorError),
/// [`PlannerError`](crate::planner::PlannerError), [`RobotError`](crate::robot::RobotError),
/// [`RuntimeError`](crate::runtime::RuntimeError)), and a settings type that holds another
/// names the nested field by its full path from its own root.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid setting `{field}` = {value}: {reason}")]
pub struct InvalidSetting {
    /// Full path of the field from the root of the settings validated, as in a settings file:
    /// `gp.bounds.lower.length_scale`, `scp.trust_min`.
    pub field: String,
    /// The value given, as displayed.
    pub value: String,
    /// What the valid range is.
    pub reason: String,
}

impl InvalidSetting {
    /// `field` = `value` is invalid because of `reason`.
    pub fn new(field: impl Into<String>, value: impl Display, reason: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// The same error for settings held at `parent` of larger ones (`gp` + `max_iterations` is
    /// `gp.max_iterations`).
    #[must_use]
    pub fn within(self, parent: &str) -> Self {
        Self {
            field: format!("{parent}.{}", self.field),
            ..self
        }
    }
}

/// A module error that may be an [`InvalidSetting`], so that settings holding other settings
/// can report it under its full path ([`nested`]).
pub(crate) trait MaybeInvalidSetting: Sized {
    /// The invalid setting, or the error itself when it is something else.
    fn into_invalid_setting(self) -> Result<InvalidSetting, Self>;
}

/// Implements [`MaybeInvalidSetting`] for a module error with an `InvalidSetting` variant.
macro_rules! maybe_invalid_setting {
    ($error:ty) => {
        impl crate::MaybeInvalidSetting for $error {
            fn into_invalid_setting(self) -> Result<crate::InvalidSetting, Self> {
                match self {
                    Self::InvalidSetting(s) => Ok(s),
                    other => Err(other),
                }
            }
        }
    };
}
pub(crate) use maybe_invalid_setting;

/// Maps the error of settings held at `parent` of larger ones to the outer error: an invalid
/// setting gets its full path and is wrapped by `wrap` (the outer `InvalidSetting` variant),
/// anything else converts as usual.
pub(crate) fn nested<'a, E, F>(
    parent: &'a str,
    wrap: impl FnOnce(InvalidSetting) -> F + 'a,
) -> impl FnOnce(E) -> F + 'a
where
    E: MaybeInvalidSetting,
    F: From<E>,
{
    move |e| match e.into_invalid_setting() {
        Ok(setting) => wrap(setting.within(parent)),
        Err(other) => other.into(),
    }
}
