//! Rust errors as the Python exception classes defined in `leapo/_errors.py`.

use leapo_core::{gp::GpError, predictor::PredictorError};
use leapo_sim::SimError;
use pyo3::{exceptions::PyRuntimeError, prelude::*};

/// An instance of the exception class `class` of `leapo._errors`.
pub fn raise_class(py: Python<'_>, class: &str, message: String) -> PyErr {
    let made = py
        .import("leapo._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1((message.clone(),)));
    match made {
        Ok(instance) => PyErr::from_value(instance),
        // Only if the package is broken: still an exception, never a panic.
        Err(_) => PyRuntimeError::new_err(message),
    }
}

/// `leapo.InvalidInputError(message)`.
pub fn invalid_input(py: Python<'_>, message: impl Into<String>) -> PyErr {
    raise_class(py, "InvalidInputError", message.into())
}

/// A predictor error as the right exception class.
pub fn predictor_error(py: Python<'_>, e: PredictorError) -> PyErr {
    match e {
        PredictorError::Gp(GpError::NotPositiveDefinite { .. })
        | PredictorError::ModelUnavailable => raise_class(py, "SolverError", e.to_string()),
        PredictorError::NoObservations => raise_class(py, "LeapoError", e.to_string()),
        _ => invalid_input(py, e.to_string()),
    }
}

/// A simulator error as the right exception class: the predictor's own classes, otherwise
/// `InvalidInputError` (the scenario, a setting or the start state is bad).
pub fn sim_error(py: Python<'_>, e: SimError) -> PyErr {
    match e {
        SimError::Predictor(p) => predictor_error(py, p),
        other => invalid_input(py, other.to_string()),
    }
}
