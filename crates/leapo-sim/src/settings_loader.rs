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
    load(base, over, &[], source_name)
}

/// `base` merged with `over`, then the keys at `cleared` removed (so that they take their serde
/// default), then deserialised.
fn load<T: Serialize + DeserializeOwned>(
    base: &T,
    over: &Table,
    cleared: &[Vec<String>],
    source_name: &str,
) -> Result<T, SettingsError> {
    let mut merged = Value::try_from(base).map_err(|e| SettingsError {
        source_name: source_name.into(),
        path: ".".into(),
        reason: format!("the base settings do not serialise: {e}"),
    })?;
    merge(&mut merged, &Value::Table(over.clone()));
    for path in cleared {
        if let Some((last, parents)) = path.split_last() {
            let mut table = merged.as_table_mut();
            for key in parents {
                table = table
                    .and_then(|t| t.get_mut(key))
                    .and_then(Value::as_table_mut);
            }
            if let Some(t) = table {
                t.remove(last);
            }
        }
    }
    serde_path_to_error::deserialize(merged).map_err(|e| SettingsError {
        source_name: source_name.into(),
        path: e.path().to_string(),
        reason: e.inner().to_string(),
    })
}

/// The value of the enum `T` whose serde name is `name`, hyphens read as underscores (so that
/// the command line's `head-on` style and the files' `head_on` name the same): how the command
/// line and the Python bindings map names to enums, so that the accepted names are the Rust
/// types' own. A variant with fields is named alone when each field has a serde default
/// (`miss_floor` is `MissFloor { window: 25 }`), the same value a settings file gets from
/// `{ miss_floor = {} }`.
///
/// # Errors
/// Serde's message, which lists the accepted names (`unknown variant `lstm`, expected one of
/// `gru`, `gp`, ...`), or names the field a variant needs.
pub fn enum_from_name<T: DeserializeOwned>(name: &str) -> Result<T, String> {
    let name = name.replace('-', "_");
    let unit_error = match T::deserialize(serde::de::value::StrDeserializer::<
        serde::de::value::Error,
    >::new(&name))
    {
        Ok(value) => return Ok(value),
        Err(e) => e.to_string(),
    };
    if unit_error.starts_with("unknown variant") {
        return Err(unit_error);
    }
    let with_defaults = serde_json::json!({ name.as_str(): {} });
    T::deserialize(with_defaults).map_err(|e| format!("`{name}` needs its fields given: {e}"))
}

/// The serde name of `value`'s variant (what a settings file, the command line and a report
/// call it), so that a type's `name()` cannot drift from its serde attributes; empty for a
/// value that is not a variant of an externally tagged enum.
pub fn variant_name<T: Serialize + DeserializeOwned>(value: &T) -> &'static str {
    let json = serde_json::to_value(value).ok();
    let name = match &json {
        Some(serde_json::Value::String(name)) => Some(name.as_str()),
        // A variant with fields: `{ "name": { fields } }`.
        Some(serde_json::Value::Object(map)) if map.len() == 1 => {
            map.keys().next().map(String::as_str)
        }
        _ => None,
    };
    variant_names::<T>()
        .iter()
        .find(|&&v| Some(v) == name)
        .copied()
        .unwrap_or_default()
}

/// The serde names of the variants of the enum `T`, as the type declares them (for help
/// texts); empty for a type that is not an enum.
pub fn variant_names<T: DeserializeOwned>() -> &'static [&'static str] {
    let mut names = VariantNames(&[]);
    // The probe reports the names, then refuses the value, so the result is always an error.
    let _ = T::deserialize(&mut names);
    names.0
}

/// A deserializer that records the variant names an enum asks for and gives no value.
struct VariantNames(&'static [&'static str]);

impl<'de> serde::Deserializer<'de> for &mut VariantNames {
    type Error = serde::de::value::Error;

    fn deserialize_any<V: serde::de::Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
        Err(serde::de::Error::custom("not an enum"))
    }

    fn deserialize_enum<V: serde::de::Visitor<'de>>(
        self,
        _: &'static str,
        variants: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, Self::Error> {
        self.0 = variants;
        Err(serde::de::Error::custom("variant names only"))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map struct identifier
        ignored_any
    }
}

/// As [`settings_over`], with `over` any serde value of a map (a Python dict as JSON, say); a
/// null clears its key, which then takes its default (`None` for an optional setting).
///
/// # Errors
/// [`SettingsError`] for a value that is not a map, an unknown key or a bad value.
pub fn settings_from_value<T: Serialize + DeserializeOwned>(
    base: &T,
    over: &impl Serialize,
    source_name: &str,
) -> Result<T, SettingsError> {
    let not_a_map = |e: String| SettingsError {
        source_name: source_name.into(),
        path: ".".into(),
        reason: format!("not a map of settings: {e}"),
    };
    let mut over = serde_json::to_value(over).map_err(|e| not_a_map(e.to_string()))?;
    // TOML has no null: a null (Python's None) clears its key instead.
    let mut cleared = Vec::new();
    take_nulls(&mut over, &mut Vec::new(), &mut cleared);
    let over = Table::try_from(over).map_err(|e| not_a_map(e.to_string()))?;
    load(base, &over, &cleared, source_name)
}

/// Removes every null of `value` (at `path`), recording where it was into `cleared`.
fn take_nulls(
    value: &mut serde_json::Value,
    path: &mut Vec<String>,
    cleared: &mut Vec<Vec<String>>,
) {
    if let serde_json::Value::Object(map) = value {
        map.retain(|k, v| {
            if v.is_null() {
                let mut at = path.clone();
                at.push(k.clone());
                cleared.push(at);
                return false;
            }
            true
        });
        for (k, v) in map.iter_mut() {
            path.push(k.clone());
            take_nulls(v, path, cleared);
            path.pop();
        }
    }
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
