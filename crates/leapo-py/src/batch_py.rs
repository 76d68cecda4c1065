//! The Rust side of `leapo.batch` (`leapo/_batch.py`): scenarios as plain dicts for the work
//! units, a run's contribution to its summary, and the summary itself, computed by the same code
//! as `leapo-sim batch`. Everything crosses the boundary as plain Python data, so a run can be
//! made in another process or on another machine.

use leapo_sim::batch::{RunOutcome, ScenarioSummary};
use pyo3::{prelude::*, types::PyList};

use crate::{
    convert::{to_json, to_python},
    errors::invalid_input,
    sim_py::{SimulationResultPy, scenario_from},
};

/// `scenario` (a built-in name, a TOML path or a dict) read and validated, as the dict of its
/// fields: what a work unit carries, since a name or path may mean nothing on another machine.
#[pyfunction]
pub fn scenario_dict<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    to_python(py, &scenario_from(py, scenario)?)
}

/// What the run `result` contributes to its scenario's summary, as a dict.
#[pyfunction]
pub fn run_outcome<'py>(
    py: Python<'py>,
    result: PyRef<'py, SimulationResultPy>,
) -> PyResult<Bound<'py, PyAny>> {
    to_python(py, &RunOutcome::of(result.record()))
}

/// The summary of one scenario's run outcomes (dicts from `run_outcome`, in seed order): the
/// object `leapo-sim batch --json` prints for the scenario.
#[pyfunction]
pub fn summarise<'py>(
    py: Python<'py>,
    outcomes: &Bound<'py, PyList>,
) -> PyResult<Bound<'py, PyAny>> {
    let outcomes = outcomes
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let path = format!("outcomes[{i}]");
            serde_json::from_value(to_json(&o, &path)?)
                .map_err(|e| invalid_input(py, format!("{path} is not a run outcome: {e}")))
        })
        .collect::<PyResult<Vec<RunOutcome>>>()?;
    if outcomes.is_empty() {
        return Err(invalid_input(py, "no run outcomes to summarise"));
    }
    to_python(py, &ScenarioSummary::of(&outcomes))
}
