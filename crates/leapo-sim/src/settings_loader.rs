//! The one way settings reach the code: serde data (a TOML file, a TOML text, or any serde
//! value such as a Python dict) merged over a base and deserialised with every settings type denying
//! unknown fields. Errors name the full path of the bad key or value, e.g. `scp.max_iteratons`.
//!
//! The CLI (`--planner-config`, `--settings`), the Python bindings and the replay example all
//! load settings through [`settings_over`] and its wrappers [`settings_from_value`],
//! [`settings_from_toml`] and [`settings_file`].

use serde::{Serialize, de::DeserializeOwned};
use toml::{Table, Value};

/// Settings that could not be loaded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{source_name}: invalid setting `{path}`: {reason}")]
pub struct SettingsError {
    /// Where the settings came from (a file path, `--settings`, a Python argument).
    pub source_name: String,
    /// Full path of the bad key or value (`scp.max_iteratons`), or `.` for the whole.
    pub path: String,
    /// What serde or the file reader said.
    pub reason: String,
}

/// `base` with the fields given in `over` replaced (recursively; a tagged enum, a table with
/// a `kind`, is replaced whole). `source_name` names `over` in errors. The values travel as TOML
/// values, which, unlike JSON, hold the infinite numbers some settings default to.
///
/// # Errors
/// [`SettingsError`] naming the path of an unknown key or a value of the wrong type.
pub fn settings_over<T: Serialize + DeserializeOwned>(
    base: &T,
    over: &Table,
    source_name: &str,
) -> Result<T, SettingsError> {
    let mut merged = Value::try_from(base).map_err(|e| SettingsError {
        source_name: source_name.into(),
        path: ".".into(),
        reason: format!("the base settings do not serialise: {e}"),
    })?;
    merge(&mut merged, &Value::Table(over.clone()));
    serde_path_to_error::deserialize(merged).map_err(|e| SettingsError {
        source_name: source_name.into(),
        path: e.path().to_string(),
        reason: e.inner().to_string(),
    })
}

/// As [`settings_over`], with `over` any serde value of a map (a Python dict as JSON, say).
///
/// # Errors
/// [`SettingsError`] for a value that is not a map of TOML-representable values (no nulls),
/// an unknown key or a bad value.
pub fn settings_from_value<T: Serialize + DeserializeOwned>(
    base: &T,
    over: &impl Serialize,
    source_name: &str,
) -> Result<T, SettingsError> {
    let over = Table::try_from(over).map_err(|e| SettingsError {
        source_name: source_name.into(),
        path: ".".into(),
        reason: format!("not a map of settings: {e}"),
    })?;
    settings_over(base, &over, source_name)
}

/// As [`settings_over`], with `over` a TOML text.
///
/// # Errors
/// [`SettingsError`] for TOML that does not parse, an unknown key or a bad value.
pub fn settings_from_toml<T: Serialize + DeserializeOwned>(
    base: &T,
    text: &str,
    source_name: &str,
) -> Result<T, SettingsError> {
    let over: Table = toml::from_str(text).map_err(|e: toml::de::Error| SettingsError {
        source_name: source_name.into(),
        path: ".".into(),
        reason: e.message().to_string(),
    })?;
    settings_over(base, &over, source_name)
}

/// As [`settings_from_toml`], reading the file at `path`.
///
/// # Errors
/// [`SettingsError`] for a file that cannot be read, or as [`settings_from_toml`].
pub fn settings_file<T: Serialize + DeserializeOwned>(
    base: &T,
    path: &std::path::Path,
) -> Result<T, SettingsError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SettingsError {
        source_name: name.clone(),
        path: ".".into(),
        reason: format!("cannot read it: {e}"),
    })?;
    settings_from_toml(base, &text, &name)
}

/// Recursive update of `base` by `over`; a tagged enum (a table with `kind`) is replaced whole.
fn merge(base: &mut Value, over: &Value) {
    match (base, over) {
        (Value::Table(b), Value::Table(o)) if !o.contains_key("kind") => {
            for (k, v) in o {
                match b.get_mut(k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        b.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (slot, v) => *slot = v.clone(),
    }
}
