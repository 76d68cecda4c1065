//! `leapo.Planner`, `leapo.Obstacle` and `leapo.Plan`.

use leapo_core::{
    chance::InflatedObstacle,
    planner::{Plan, Planner, PlannerConfig, PlannerError, RiskCost},
};
use nalgebra::Vector2;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::{
    prelude::*,
    types::{PyDict, PyMapping},
};

use crate::{
    convert::robot_state,
    errors::{SolverError, invalid_input},
    settings_args::{overrides_of, resolve_settings},
};

/// H rows of 2 numbers from a float64 array of shape (H, 2).
pub(crate) fn points(
    py: Python<'_>,
    name: &str,
    a: &PyReadonlyArray2<'_, f64>,
) -> PyResult<Vec<Vector2<f64>>> {
    let view = a.as_array();
    if view.ncols() != 2 {
        return Err(invalid_input(
            py,
            format!("{name} must have shape (H, 2), got {:?}", view.shape()),
        ));
    }
    Ok(view
        .rows()
        .into_iter()
        .map(|r| Vector2::new(r[0], r[1]))
        .collect())
}

/// A predicted obstacle as the planner sees it: per horizon step a box centre and half-widths,
/// grown by the disc radius.
#[pyclass(name = "Obstacle", module = "leapo", frozen)]
#[derive(Clone)]
pub struct ObstaclePy {
    inner: InflatedObstacle,
}

impl From<InflatedObstacle> for ObstaclePy {
    fn from(inner: InflatedObstacle) -> Self {
        Self { inner }
    }
}

#[pymethods]
impl ObstaclePy {
    #[new]
    #[pyo3(signature = (center, half_widths, radius=2.0))]
    fn new(
        py: Python<'_>,
        center: PyReadonlyArray2<'_, f64>,
        half_widths: PyReadonlyArray2<'_, f64>,
        radius: f64,
    ) -> PyResult<Self> {
        let centers = points(py, "center", &center)?;
        let half_widths = points(py, "half_widths", &half_widths)?;
        if centers.len() != half_widths.len() {
            return Err(invalid_input(
                py,
                format!(
                    "center has {} rows but half_widths has {}",
                    centers.len(),
                    half_widths.len()
                ),
            ));
        }
        Ok(Self {
            inner: InflatedObstacle {
                centers,
                half_widths,
                radius,
            },
        })
    }

    /// Box centres, shape (H, 2).
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        crate::predictor_py::rows(py, &self.inner.centers)
    }

    /// Box half-widths, shape (H, 2).
    #[getter]
    fn half_widths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        crate::predictor_py::rows(py, &self.inner.half_widths)
    }

    /// Disc radius, m.
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius
    }

    fn __repr__(&self) -> String {
        format!(
            "Obstacle(horizon={}, radius={})",
            self.inner.centers.len(),
            self.inner.radius
        )
    }
}

/// A planned trajectory with its status.
#[pyclass(name = "Plan", module = "leapo", frozen)]
pub struct PlanPy {
    inner: Plan,
}

impl From<Plan> for PlanPy {
    fn from(inner: Plan) -> Self {
        Self { inner }
    }
}

#[pymethods]
impl PlanPy {
    /// Planned states s_1..s_H as rows (x, y, theta, v), shape (H, 4).
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self
            .inner
            .states
            .iter()
            .flat_map(|s| [s.x, s.y, s.theta, s.v])
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.states.len(), 4])
    }

    /// Planned inputs u_0..u_{H-1} as rows (steer, accel), shape (H, 2).
    #[getter]
    fn inputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self
            .inner
            .inputs
            .iter()
            .flat_map(|u| [u.steer, u.accel])
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.inputs.len(), 2])
    }

    /// The status name: converged, max_iterations, time_budget, stalled, infeasible,
    /// fallback_shifted_previous or fallback_braking.
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.name()
    }

    /// Whether the plan is the optimiser's and meets the collision constraints.
    #[getter]
    fn ok(&self) -> bool {
        self.inner.ok()
    }

    /// Whether the plan is a fallback (shifted previous plan or braking).
    #[getter]
    fn is_fallback(&self) -> bool {
        self.inner.is_fallback()
    }

    /// Sequential-convex iterations.
    #[getter]
    fn iterations(&self) -> usize {
        self.inner.iterations
    }

    /// Wall time of the plan call, ms.
    #[getter]
    fn solve_ms(&self) -> f64 {
        self.inner.solve_time.as_secs_f64() * 1e3
    }

    /// The planner's objective at the plan.
    #[getter]
    fn cost(&self) -> f64 {
        self.inner.cost
    }

    /// True clearance to each inflated obstacle at each step, shape (n_obstacles, H).
    #[getter]
    fn clearance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let h = self.inner.states.len();
        let flat: Vec<f64> = self.inner.clearance.iter().flatten().copied().collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.clearance.len(), h])
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan(status={:?}, iterations={}, solve_ms={:.3})",
            self.inner.status.name(),
            self.inner.iterations,
            self.solve_ms()
        )
    }
}

/// The chance-constrained trajectory planner (sequential convex programming on Clarabel).
#[pyclass(name = "Planner", module = "leapo")]
pub struct PlannerPy {
    inner: Planner,
}

fn planner_error(py: Python<'_>, e: PlannerError) -> PyErr {
    invalid_input(py, e.to_string())
}

fn build(
    py: Python<'_>,
    base: PlannerConfig,
    settings: Option<&Bound<'_, PyMapping>>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<PlannerPy> {
    let config = resolve_settings(py, base, settings, overrides_of(overrides)?)?;
    let inner = Planner::new(config).map_err(|e| planner_error(py, e))?;
    Ok(PlannerPy { inner })
}

#[pymethods]
impl PlannerPy {
    /// The default planner (see the Rust `PlannerConfig::default`); `settings` replaces some
    /// of its fields (a dict nested like the planner TOML, e.g. `{"scp": {"max_iterations": 5}}`),
    /// and each keyword argument one top-level field over that (`horizon=6`, `dt=0.2`).
    #[new]
    #[pyo3(signature = (settings=None, **overrides))]
    fn new(
        py: Python<'_>,
        settings: Option<&Bound<'_, PyMapping>>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        build(py, PlannerConfig::default(), settings, overrides)
    }

    /// The planner that solves the NLP of the paper's public code (cost Σ||p − r||² − 10 Σ α,
    /// α in [2, 10]): like for like with the Python peer.
    /// `settings` and the keyword arguments as for the constructor.
    #[staticmethod]
    #[pyo3(signature = (settings=None, **overrides))]
    fn reference(
        py: Python<'_>,
        settings: Option<&Bound<'_, PyMapping>>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        build(py, PlannerConfig::reference(), settings, overrides)
    }

    /// The planner's settings (the Rust `PlannerConfig`) as a dict, nested like its TOML.
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::to_python(py, self.inner.config())
    }

    /// Plans from `state` (x, y, theta, v) along `reference` (H, 2) around `obstacles`.
    ///
    /// Solver trouble is never an exception: the plan's `status` says what happened and a
    /// fallback plan is returned.
    #[pyo3(signature = (state, reference, obstacles=Vec::new()))]
    fn plan(
        &mut self,
        py: Python<'_>,
        state: Vec<f64>,
        reference: PyReadonlyArray2<'_, f64>,
        obstacles: Vec<PyRef<'_, ObstaclePy>>,
    ) -> PyResult<PlanPy> {
        let state = robot_state(py, &state)?;
        let reference = points(py, "reference", &reference)?;
        let obstacles: Vec<InflatedObstacle> = obstacles.iter().map(|o| o.inner.clone()).collect();
        let inner = &mut self.inner;
        let plan = py
            .detach(|| inner.plan(&state, &reference, &obstacles))
            .map_err(|e| planner_error(py, e))?;
        if !plan.states.iter().all(|s| s.is_finite()) {
            return Err(SolverError::new_err(
                "the planner returned non-finite states",
            ));
        }
        Ok(PlanPy { inner: plan })
    }

    /// Forgets the warm start.
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The horizon H: the plan's fine steps.
    #[getter]
    fn horizon(&self) -> usize {
        self.inner.config().horizon
    }

    /// N: the plan's steps, and the points of a reference and of each obstacle's boxes.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.config().steps()
    }

    /// The times from now, s, of the plan's states, the reference's points and the boxes.
    #[getter]
    fn step_times(&self) -> Vec<f64> {
        self.inner.config().step_times().collect()
    }

    fn __repr__(&self) -> String {
        let c = self.inner.config();
        let risk = match c.risk {
            RiskCost::Linear { .. } => "linear",
            RiskCost::Hinge { .. } => "hinge",
        };
        format!(
            "Planner(horizon={}, dt={}, risk={risk:?}, max_iterations={}, time_budget_ms={})",
            c.horizon, c.dt, c.scp.max_iterations, c.scp.time_budget_ms
        )
    }
}
