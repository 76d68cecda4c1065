//! The settings arguments of the constructors: a mapping of settings fields and keyword
//! overrides, merged over the defaults through the settings loader of the command line.

use leapo_sim::settings_loader::settings_from_value;
use pyo3::{
    prelude::*,
    types::{PyDict, PyMapping},
};
use serde_json::{Map, Value};

use crate::{convert::to_json, errors::invalid_input};

/// `base` with the fields of `over` (a mapping of settings fields, nested like their TOML)
/// replaced, through the settings loader of the command line; `path` names `over` in errors.
///
/// # Errors
/// `InvalidInputError` naming the full path of an unknown key or a bad value (`scp.max_iter`),
/// or a non-finite number.
pub(crate) fn settings_over<T: serde::Serialize + serde::de::DeserializeOwned>(
    py: Python<'_>,
    base: T,
    over: &Bound<'_, PyMapping>,
    path: &str,
) -> PyResult<T> {
    let given = to_json(over.as_any(), path)?;
    settings_from_value(&base, &given, path).map_err(|e| invalid_input(py, e.to_string()))
}

/// The keyword arguments of a constructor, as the JSON map of the settings fields they name.
///
/// # Errors
/// `InvalidInputError` for a value that is not plain data, or a non-finite number.
pub(crate) fn overrides_of(overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Map<String, Value>> {
    match overrides {
        Some(kwargs) => match to_json(kwargs.as_any(), "keyword arguments")? {
            Value::Object(map) => Ok(map),
            _ => Ok(Map::new()),
        },
        None => Ok(Map::new()),
    }
}

/// The constructors' one shape, `X(settings=None, **overrides)`: `base`, then the fields of
/// `settings` (a mapping nested like the settings TOML), then `overrides` (top-level fields,
/// from the keyword arguments), so that a keyword argument wins over the mapping.
///
/// # Errors
/// `InvalidInputError` naming the full path of an unknown key or a bad value.
pub(crate) fn resolve_settings<T: serde::Serialize + serde::de::DeserializeOwned>(
    py: Python<'_>,
    base: T,
    settings: Option<&Bound<'_, PyMapping>>,
    overrides: Map<String, Value>,
) -> PyResult<T> {
    let mut resolved = base;
    if let Some(settings) = settings {
        resolved = settings_over(py, resolved, settings, "settings")?;
    }
    if !overrides.is_empty() {
        resolved = settings_from_value(&resolved, &Value::Object(overrides), "keyword arguments")
            .map_err(|e| invalid_input(py, e.to_string()))?;
    }
    Ok(resolved)
}
