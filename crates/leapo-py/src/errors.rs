//! The exception classes of `leapo`, created once, and Rust errors raised as them.
//!
//! Every class derives from `LeapoError`; `InvalidInputError` is also a `ValueError`, so code
//! that catches `ValueError` for bad arguments keeps working.

use leapo_core::{gp::GpError, predictor::PredictorError};
use leapo_sim::{closed_loop::RunError, predict_eval::PredictEvalError};
use pyo3::{
    create_exception,
    exceptions::{PyException, PyValueError},
    prelude::*,
    sync::PyOnceLock,
    types::{PyDict, PyTuple, PyType},
};

create_exception!(
    leapo,
    LeapoError,
    PyException,
    "Base class of every error leapo raises."
);
create_exception!(
    leapo,
    SolverError,
    LeapoError,
    "A numerical failure inside leapo that is not the caller's input."
);

/// `InvalidInputError(LeapoError, ValueError)`: two bases, so made with `type` on first use.
static INVALID_INPUT: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The class `leapo.InvalidInputError`.
pub fn invalid_input_class(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    INVALID_INPUT
        .get_or_try_init(py, || {
            let bases = PyTuple::new(
                py,
                [py.get_type::<LeapoError>(), py.get_type::<PyValueError>()],
            )?;
            let namespace = PyDict::new(py);
            namespace.set_item("__module__", "leapo")?;
            namespace.set_item(
                "__doc__",
                "Bad input: wrong shape, NaN or infinite values, bad settings, unknown names.",
            )?;
            let class = py.import("builtins")?.getattr("type")?.call1((
                "InvalidInputError",
                bases,
                namespace,
            ))?;
            Ok(class.cast_into::<PyType>()?.unbind())
        })
        .map(|class| class.bind(py))
}

/// The exception classes, for the module to export.
pub fn add_classes(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("LeapoError", py.get_type::<LeapoError>())?;
    m.add("SolverError", py.get_type::<SolverError>())?;
    m.add("InvalidInputError", invalid_input_class(py)?)?;
    Ok(())
}

/// `leapo.InvalidInputError(message)`.
pub fn invalid_input(py: Python<'_>, message: impl Into<String>) -> PyErr {
    match invalid_input_class(py) {
        Ok(class) => PyErr::from_type(class.clone(), message.into()),
        // Only if the interpreter cannot make a class: still a LeapoError, never a panic.
        Err(_) => LeapoError::new_err(message.into()),
    }
}

/// A predictor error as the right exception class.
pub fn predictor_error(py: Python<'_>, e: PredictorError) -> PyErr {
    match e {
        PredictorError::Gp(GpError::NotPositiveDefinite { .. })
        | PredictorError::ModelUnavailable => SolverError::new_err(e.to_string()),
        PredictorError::NoObservations => LeapoError::new_err(e.to_string()),
        _ => invalid_input(py, e.to_string()),
    }
}

/// A closed-loop run's error as the right exception class: the predictor's own classes,
/// otherwise `InvalidInputError` (the scenario, a setting or the start state is bad).
pub fn run_error(py: Python<'_>, e: RunError) -> PyErr {
    match e {
        RunError::Predictor(p) => predictor_error(py, p),
        other => invalid_input(py, other.to_string()),
    }
}

/// A prediction evaluation's error as the right exception class, as [`run_error`].
pub fn predict_eval_error(py: Python<'_>, e: PredictEvalError) -> PyErr {
    match e {
        PredictEvalError::Predictor(p) => predictor_error(py, p),
        other => invalid_input(py, other.to_string()),
    }
}
