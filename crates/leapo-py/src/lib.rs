//! Python bindings of leapo: thin wrappers that convert arguments, release the GIL around the
//! work, and turn every Rust error into one of leapo's exception classes (`errors`).

mod batch_py;
mod convert;
mod crowd_py;
mod errors;
mod navigator_py;
mod planner_py;
mod predictor_py;
mod settings_args;
mod sim_py;

use pyo3::prelude::*;

/// The extension module `leapo._leapo`.
#[pymodule]
fn _leapo(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::add_classes(m)?;
    m.add_class::<predictor_py::ObstaclePredictorPy>()?;
    m.add_class::<predictor_py::PredictionPy>()?;
    m.add_class::<planner_py::PlannerPy>()?;
    m.add_class::<planner_py::ObstaclePy>()?;
    m.add_class::<planner_py::PlanPy>()?;
    m.add_class::<sim_py::SimulationResultPy>()?;
    m.add_class::<navigator_py::NavigatorPy>()?;
    m.add_class::<navigator_py::TrackedObjectPy>()?;
    m.add_class::<navigator_py::DecisionPy>()?;
    m.add_function(wrap_pyfunction!(sim_py::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sim_py::scenarios, m)?)?;
    m.add_function(wrap_pyfunction!(sim_py::predict_eval, m)?)?;
    m.add_function(wrap_pyfunction!(batch_py::scenario_dict, m)?)?;
    m.add_function(wrap_pyfunction!(batch_py::run_outcome, m)?)?;
    m.add_function(wrap_pyfunction!(batch_py::summarise, m)?)?;
    m.add_function(wrap_pyfunction!(crowd_py::crowd_episode, m)?)?;
    m.add_function(wrap_pyfunction!(crowd_py::crowd_summary, m)?)?;
    Ok(())
}
