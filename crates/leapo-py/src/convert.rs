//! Python objects to and from JSON values: dicts of settings in, reports out.

use pyo3::{
    exceptions::PyTypeError,
    prelude::*,
    types::{PyBool, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple},
};
use serde::Serialize;
use serde_json::{Map, Number, Value};

use crate::errors::{SolverError, invalid_input};

/// The name of `obj`'s type, for messages.
pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

/// `obj` (nested dicts, lists, tuples, numbers, strings, booleans, None, numpy arrays and
/// scalars) as a JSON value. `path` names `obj` in errors, e.g. `scenario["obstacles"][0]`.
///
/// # Errors
/// `InvalidInputError` for a non-finite number or a non-string key, naming where it is;
/// `TypeError` for an object of another type.
pub fn to_json(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<Value> {
    let py = obj.py();
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(v) = obj.extract::<i64>() {
            return Ok(Value::Number(v.into()));
        }
        if let Ok(v) = obj.extract::<u64>() {
            return Ok(Value::Number(v.into()));
        }
        return Err(invalid_input(
            py,
            format!("{path} is an integer out of range: {obj}"),
        ));
    }
    if obj.is_instance_of::<PyFloat>() {
        let v: f64 = obj.extract()?;
        return Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| invalid_input(py, format!("{path} must be finite, got {v}")));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.extract::<String>()?));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in obj.try_iter()?.enumerate() {
            items.push(to_json(&item?, &format!("{path}[{i}]"))?);
        }
        return Ok(Value::Array(items));
    }
    if let Ok(mapping) = obj.cast::<PyMapping>() {
        let mut map = Map::new();
        for item in mapping.items()?.iter() {
            let (key, value): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
            let Ok(key) = key.cast::<PyString>() else {
                return Err(invalid_input(
                    py,
                    format!(
                        "{path} has a key {key} of type {}; keys must be strings",
                        type_name(&key)
                    ),
                ));
            };
            let key: String = key.extract()?;
            let value = to_json(&value, &format!("{path}[{key:?}]"))?;
            map.insert(key, value);
        }
        return Ok(Value::Object(map));
    }
    // numpy arrays and scalars.
    if obj.hasattr("tolist")? {
        let plain = obj.call_method0("tolist")?;
        if !plain.is(obj) {
            return to_json(&plain, path);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{path} has unsupported type {} (expected dict, list, number, string, bool or None)",
        type_name(obj)
    )))
}

/// A serialisable Rust value as plain Python objects, exactly as `json.loads` reads its JSON
/// (non-finite numbers become None, as in the command line's JSON).
///
/// # Errors
/// `SolverError` if the value cannot be serialised (never for leapo's reports).
pub fn to_python<'py>(py: Python<'py>, value: &impl Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| SolverError::new_err(format!("cannot serialise: {e}")))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// The enum value whose serde name is `name` (the names the Rust type itself accepts); `what`
/// names the argument in the error.
///
/// # Errors
/// `InvalidInputError` listing the accepted names.
pub fn by_name<T: serde::de::DeserializeOwned>(
    py: Python<'_>,
    what: &str,
    name: &str,
) -> PyResult<T> {
    leapo_sim::settings_loader::enum_from_name(name)
        .map_err(|e| invalid_input(py, format!("{what} {name:?} is not valid: {e}")))
}

/// A robot state from 4 numbers (x, y, theta, v).
///
/// # Errors
/// `InvalidInputError` for another count.
pub fn robot_state(py: Python<'_>, state: &[f64]) -> PyResult<leapo_core::robot::RobotState> {
    let [x, y, theta, v] = state[..] else {
        return Err(invalid_input(
            py,
            format!(
                "state must have 4 elements (x, y, theta, v), got {}",
                state.len()
            ),
        ));
    };
    Ok(leapo_core::robot::RobotState::new(x, y, theta, v))
}

/// A position from 2 numbers (x, y).
///
/// # Errors
/// `InvalidInputError` for another count.
pub fn position(py: Python<'_>, position: &[f64]) -> PyResult<nalgebra::Vector2<f64>> {
    let [x, y] = position[..] else {
        return Err(invalid_input(
            py,
            format!(
                "position must have 2 elements (x, y), got {}",
                position.len()
            ),
        ));
    };
    Ok(nalgebra::Vector2::new(x, y))
}
