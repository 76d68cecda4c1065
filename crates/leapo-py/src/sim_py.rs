//! `leapo.simulate`, `leapo.SimulationResult`, `leapo.scenarios` and `leapo.predict_eval`:
//! the simulator of `leapo-sim` from Python.

use std::{sync::OnceLock, time::Instant};

use leapo_core::{chance::ConfidenceSchedule, planner::PlannerConfig};
use leapo_sim::{
    PredictorConfig, PredictorKind,
    closed_loop::{LoopOptions, PlannerSource, RunRecord, SettingsSource, run_closed_loop},
    predict_eval::predict_eval as rust_predict_eval,
    scenario::{Scenario, builtin_names},
};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::{
    exceptions::PyTypeError,
    prelude::*,
    types::{PyMapping, PyString},
};

use crate::{
    convert::{by_name, to_json, to_python, type_name},
    errors::{LeapoError, SolverError, invalid_input, predict_eval_error, run_error},
    planner_py::PlanPy,
    predictor_py::PredictionPy,
};

/// A scenario from a built-in name, a path to a TOML file (str ending in `.toml`, or any
/// `os.PathLike`) or a mapping with the TOML file's fields.
pub(crate) fn scenario_from(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    if let Ok(name) = scenario.cast::<PyString>() {
        return Scenario::load(&name.extract::<String>()?)
            .map_err(|e| invalid_input(py, e.to_string()));
    }
    if let Ok(mapping) = scenario.cast::<PyMapping>() {
        let value = to_json(mapping.as_any(), "scenario")?;
        let parsed: Scenario = serde_json::from_value(value).map_err(|e| {
            invalid_input(py, format!("scenario dict is not a valid scenario: {e}"))
        })?;
        parsed
            .validate()
            .map_err(|e| invalid_input(py, e.to_string()))?;
        return Ok(parsed);
    }
    let os = py.import("os")?;
    if scenario.is_instance(&os.getattr("PathLike")?)? {
        let path: String = os.call_method1("fspath", (scenario,))?.extract()?;
        let text = std::fs::read_to_string(&path)
            .map_err(|e| invalid_input(py, format!("cannot read scenario file {path}: {e}")))?;
        return Scenario::from_toml(&text, &path).map_err(|e| invalid_input(py, e.to_string()));
    }
    Err(PyTypeError::new_err(format!(
        "scenario must be a built-in name, a path to a TOML file or a dict, got {}",
        type_name(scenario)
    )))
}

pub(crate) fn predictor_kind(py: Python<'_>, name: &str) -> PyResult<PredictorKind> {
    by_name(py, "predictor", name)
}

/// `planner=`: a preset name, or a mapping of `PlannerConfig` fields (missing ones default).
#[derive(FromPyObject)]
pub enum PlannerArg<'py> {
    /// "default" or "reference".
    Name(String),
    /// Settings.
    Settings(Bound<'py, PyMapping>),
}

/// Where the planner comes from for `planner`: a preset as `LoopConfig::new` makes it (the
/// real-time budget lifted, so that a seed gives the same run on any machine, as `leapo-sim run`
/// does), or settings over the default planner (their own budget, as `leapo-sim run
/// --planner-config` reads a file).
fn planner_source(py: Python<'_>, planner: &PlannerArg<'_>) -> PyResult<PlannerSource> {
    match planner {
        PlannerArg::Name(name) => Ok(PlannerSource::Preset(by_name(
            py,
            "planner (a preset name, or a dict)",
            name,
        )?)),
        PlannerArg::Settings(mapping) => Ok(PlannerSource::Given(
            Box::new(crate::settings_args::settings_over(
                py,
                PlannerConfig::default(),
                mapping,
                "planner",
            )?),
            "custom".to_string(),
        )),
    }
}

/// `settings=` as the table the settings loader merges (`NavigatorSettings` fields).
fn settings_source(
    py: Python<'_>,
    settings: Option<&Bound<'_, PyMapping>>,
) -> PyResult<Option<SettingsSource>> {
    let Some(mapping) = settings else {
        return Ok(None);
    };
    let value = to_json(mapping.as_any(), "settings")?;
    let table = toml::Table::try_from(value)
        .map_err(|e| invalid_input(py, format!("settings: not a map of settings: {e}")))?;
    Ok(Some(SettingsSource::Table(table, "settings".to_string())))
}

fn count(py: Python<'_>, name: &str, value: i64, min: i64) -> PyResult<usize> {
    if value < min {
        return Err(invalid_input(
            py,
            format!("{name} must be >= {min}, got {value}"),
        ));
    }
    usize::try_from(value).map_err(|_| invalid_input(py, format!("{name} is too large: {value}")))
}

fn confidence_of(py: Python<'_>, confidence: f64) -> PyResult<f64> {
    if confidence.is_finite() && confidence > 0.0 && confidence < 1.0 {
        Ok(confidence)
    } else {
        Err(invalid_input(
            py,
            format!("confidence must be in (0, 1), got {confidence}"),
        ))
    }
}

/// Seconds since the first simulation of this process, on a monotonic clock.
fn monotonic_seconds() -> f64 {
    static ANCHOR: OnceLock<Instant> = OnceLock::new();
    ANCHOR.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// The names of the built-in scenarios.
#[pyfunction]
pub fn scenarios() -> Vec<&'static str> {
    builtin_names()
}

/// Runs `scenario` in closed loop (robot, obstacles, a predictor per obstacle, the planner
/// every period), with the GIL released.
#[pyfunction]
#[pyo3(
    signature = (scenario, seed=0, predictor=None, planner=PlannerArg::Name("default".into()), horizon=None, recovery=None, confidence=None, rk4_substeps=10, mcap=None, calibration=None, settings=None),
    text_signature = "(scenario, seed=0, predictor=None, planner='default', horizon=None, recovery=None, confidence=None, rk4_substeps=10, mcap=None, calibration=None, settings=None)"
)]
pub fn simulate(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    seed: i64,
    predictor: Option<&str>,
    planner: PlannerArg<'_>,
    horizon: Option<i64>,
    recovery: Option<bool>,
    confidence: Option<f64>,
    rk4_substeps: i64,
    mcap: Option<std::path::PathBuf>,
    calibration: Option<&str>,
    settings: Option<&Bound<'_, PyMapping>>,
) -> PyResult<SimulationResultPy> {
    let scenario = scenario_from(py, scenario)?;
    let seed = u64::try_from(seed)
        .map_err(|_| invalid_input(py, format!("seed must be >= 0, got {seed}")))?;
    let options = LoopOptions {
        planner: planner_source(py, &planner)?,
        settings: settings_source(py, settings)?,
        predictor: predictor.map(|name| predictor_kind(py, name)).transpose()?,
        horizon: horizon.map(|h| count(py, "horizon", h, 1)).transpose()?,
        confidence,
        calibration: calibration
            .map(|name| by_name(py, "calibration", name))
            .transpose()?,
        recovery,
        time_budget_ms: None,
    };
    let mut config = options
        .config(seed)
        .map_err(|e| invalid_input(py, e.to_string()))?;
    config.rk4_substeps = count(py, "rk4_substeps", rk4_substeps, 1)?;
    let (record, interval) = py
        .detach(|| {
            let start = monotonic_seconds();
            let record = run_closed_loop(&scenario, &config);
            record.map(|r| (r, (start, monotonic_seconds())))
        })
        .map_err(|e| run_error(py, e))?;
    if let Some(path) = mcap {
        let shape = config.settings.planner.shape;
        py.detach(|| leapo_sim::mcap_log::write_run_file(&path, &record, &shape))
            .map_err(|e| LeapoError::new_err(e.to_string()))?;
    }
    Ok(SimulationResultPy { record, interval })
}

/// Prediction accuracy and calibration with the robot on its reference (no planner), over seeds
/// 0..seeds: the command line's `predict-eval --json` object as a dict. The GIL is released.
#[pyfunction]
#[pyo3(signature = (scenario, predictor="lds", seeds=10, propagation="joint", confidence=0.95, horizon=8, calibration="miss_ratio"))]
pub fn predict_eval<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    predictor: &str,
    seeds: i64,
    propagation: &str,
    confidence: f64,
    horizon: i64,
    calibration: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let scenario = scenario_from(py, scenario)?;
    let seeds = count(py, "seeds", seeds, 1)? as u64;
    let config = PredictorConfig {
        kind: predictor_kind(py, predictor)?,
        horizon: count(py, "horizon", horizon, 1)?,
        dt: scenario.dt,
        propagation: crate::predictor_py::propagation_of(py, propagation)?,
        confidence: ConfidenceSchedule::Constant(confidence_of(py, confidence)?),
        calibration: by_name(py, "calibration", calibration)?,
        seed: 0,
    };
    let report = py
        .detach(|| rust_predict_eval(&scenario, &config, seeds))
        .map_err(|e| predict_eval_error(py, e))?;
    to_python(py, &report)
}

/// One closed-loop run: T = periods + 1 steps (the last one only observed), M obstacles.
#[pyclass(name = "SimulationResult", module = "leapo", frozen)]
pub struct SimulationResultPy {
    record: RunRecord,
    interval: (f64, f64),
}

impl SimulationResultPy {
    /// The run's record.
    pub(crate) fn record(&self) -> &RunRecord {
        &self.record
    }

    fn steps(&self) -> usize {
        self.record.steps.len()
    }

    fn n_obstacles(&self) -> usize {
        self.record.steps.first().map_or(0, |s| s.obstacles.len())
    }

    fn per_obstacle<T: Copy + numpy::Element>(
        &self,
        f: impl Fn(&leapo_sim::closed_loop::ObstacleStep) -> T,
    ) -> Vec<T> {
        (0..self.n_obstacles())
            .flat_map(|j| self.record.steps.iter().map(move |s| (j, s)))
            .map(|(j, s)| f(&s.obstacles[j]))
            .collect()
    }
}

#[pymethods]
impl SimulationResultPy {
    /// The run's measures, as `leapo-sim run --json` prints them.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.record.metrics)
    }

    /// Times t_k = k τ, shape (T,).
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t: Vec<f64> = self.record.steps.iter().map(|s| s.time).collect();
        PyArray1::from_vec(py, t)
    }

    /// The robot's true states (x, y, theta, v), shape (T, 4).
    #[getter]
    fn robot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self
            .record
            .steps
            .iter()
            .flat_map(|s| [s.state.x, s.state.y, s.state.theta, s.state.v])
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.steps(), 4])
    }

    /// The reference r(t_k), shape (T, 2).
    #[getter]
    fn reference<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let r: Vec<_> = self.record.steps.iter().map(|s| s.reference).collect();
        crate::predictor_py::rows(py, &r)
    }

    /// The inputs applied (steer, accel) over each period, shape (T - 1, 2).
    #[getter]
    fn inputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self
            .record
            .steps
            .iter()
            .filter_map(|s| s.input)
            .flat_map(|u| [u.steer, u.accel])
            .collect();
        let n = flat.len() / 2;
        PyArray1::from_vec(py, flat).reshape([n, 2])
    }

    /// Whether the loop's recovery mode chose the input, per period, shape (T - 1,).
    #[getter]
    fn recovery<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        let r: Vec<bool> = self
            .record
            .steps
            .iter()
            .filter(|s| s.plan.is_some())
            .map(|s| s.recovery)
            .collect();
        PyArray1::from_vec(py, r)
    }

    /// The obstacles' true centres, shape (M, T, 2).
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let flat: Vec<f64> = (0..self.n_obstacles())
            .flat_map(|j| {
                self.record
                    .steps
                    .iter()
                    .flat_map(move |s| [s.obstacles[j].truth.x, s.obstacles[j].truth.y])
            })
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.n_obstacles(), self.steps(), 2])
    }

    /// Exact signed clearance between the robot rectangle and each true obstacle disc, shape
    /// (M, T); negative = collision.
    #[getter]
    fn clearance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray1::from_vec(py, self.per_obstacle(|o| o.clearance))
            .reshape([self.n_obstacles(), self.steps()])
    }

    /// Whether each obstacle was within detection range (observed and predicted), shape (M, T).
    #[getter]
    fn tracked<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<bool>>> {
        PyArray1::from_vec(py, self.per_obstacle(|o| o.tracked))
            .reshape([self.n_obstacles(), self.steps()])
    }

    /// The plan of every period, a list of T - 1 `Plan`s.
    #[getter]
    fn plans(&self) -> Vec<PlanPy> {
        self.record
            .steps
            .iter()
            .filter_map(|s| s.plan.clone())
            .map(PlanPy::from)
            .collect()
    }

    /// The predictions of obstacle `obstacle` at every step: a list of T entries, each a
    /// `Prediction`, or None where it was not tracked.
    fn predictions(&self, py: Python<'_>, obstacle: i64) -> PyResult<Vec<Option<PredictionPy>>> {
        let m = self.n_obstacles();
        let j = usize::try_from(obstacle)
            .ok()
            .filter(|&j| j < m)
            .ok_or_else(|| {
                invalid_input(py, format!("obstacle must be in 0..{m}, got {obstacle}"))
            })?;
        Ok(self
            .record
            .steps
            .iter()
            .map(|s| s.obstacles[j].prediction.clone().map(PredictionPy::from))
            .collect())
    }

    /// The whole run record (every step) as JSON: what `leapo-sim run --record FILE` writes.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.record).map_err(|e| SolverError::new_err(e.to_string()))
    }

    /// Scenario name.
    #[getter]
    fn scenario(&self) -> &str {
        &self.record.scenario
    }

    /// Seed of the obstacle noise and of the GRU's initial weights.
    #[getter]
    fn seed(&self) -> u64 {
        self.record.seed
    }

    /// Predictor name.
    #[getter]
    fn predictor(&self) -> &str {
        &self.record.predictor
    }

    /// Planner name (a preset, or "custom").
    #[getter]
    fn planner(&self) -> &str {
        &self.record.planner
    }

    /// Horizon H.
    #[getter]
    fn horizon(&self) -> usize {
        self.record.horizon
    }

    /// Control period, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.record.dt
    }

    /// When the Rust run started and ended (GIL released), in seconds on a monotonic clock
    /// shared by every run of this process.
    #[getter]
    fn run_interval(&self) -> (f64, f64) {
        self.interval
    }

    fn __len__(&self) -> usize {
        self.steps()
    }

    fn __repr__(&self) -> String {
        let m = &self.record.metrics;
        format!(
            "SimulationResult(scenario={:?}, seed={}, predictor={:?}, planner={:?}, horizon={}, periods={}, collision_steps={}, min_clearance={:.3}, tracking_error_mean={:.3})",
            self.record.scenario,
            self.record.seed,
            self.record.predictor,
            self.record.planner,
            self.record.horizon,
            m.periods,
            m.collision_steps,
            m.min_clearance,
            m.tracking_error_mean
        )
    }
}
