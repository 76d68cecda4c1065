//! `leapo.Navigator`, `leapo.TrackedObject` and `leapo.Decision`: the robot-side runtime.

use std::{
    collections::BTreeMap,
    sync::{Mutex, MutexGuard, PoisonError},
};

use leapo_core::{
    Error,
    chance::ConfidenceSchedule,
    predictor::PredictorKind,
    runtime::{Decision, Goal, InputSource, Navigator, NavigatorSettings, TrackedObject},
};
use numpy::{PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::{prelude::*, types::PyMapping};

use crate::{
    convert::{by_name, robot_state},
    errors::{invalid_input, predictor_error},
    planner_py::{ObstaclePy, PlanPy, points},
    predictor_py::rows,
    settings_args::settings_over,
};

/// A core error as the right exception class: the predictor's own classes, otherwise
/// `InvalidInputError` (bad input or settings).
pub(crate) fn core_error(py: Python<'_>, e: Error) -> PyErr {
    match e {
        Error::Predictor(p) => predictor_error(py, p),
        other => invalid_input(py, other.to_string()),
    }
}

/// One detected object: the perception's id, the time it was observed (seconds, on the
/// navigator's clock, at or before `now`), its centre (x, y) and its disc radius.
#[pyclass(name = "TrackedObject", module = "leapo", frozen)]
#[derive(Clone)]
pub struct TrackedObjectPy {
    inner: TrackedObject,
}

#[pymethods]
impl TrackedObjectPy {
    #[new]
    #[pyo3(signature = (id, time, position, radius=2.0))]
    fn new(py: Python<'_>, id: i64, time: f64, position: Vec<f64>, radius: f64) -> PyResult<Self> {
        let id = u64::try_from(id)
            .map_err(|_| invalid_input(py, format!("id must be >= 0, got {id}")))?;
        let position = crate::convert::position(py, &position)?;
        Ok(Self {
            inner: TrackedObject {
                id,
                time,
                position,
                radius,
            },
        })
    }

    /// The perception's id.
    #[getter]
    fn id(&self) -> u64 {
        self.inner.id
    }

    /// When it was observed, s.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time
    }

    /// Its observed centre, shape (2,).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.position.as_slice())
    }

    /// Its disc radius, m.
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius
    }

    fn __repr__(&self) -> String {
        let o = &self.inner;
        format!(
            "TrackedObject(id={}, time={}, position=({}, {}), radius={})",
            o.id, o.time, o.position.x, o.position.y, o.radius
        )
    }
}

/// One period's decision: the input to apply now, where it comes from, the plan and what was
/// avoided.
#[pyclass(name = "Decision", module = "leapo", frozen)]
pub struct DecisionPy {
    inner: Decision,
}

#[pymethods]
impl DecisionPy {
    /// The input to apply now, (steer, accel), shape (2,).
    #[getter]
    fn input<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let u = self.inner.input;
        PyArray1::from_slice(py, &[u.steer, u.accel])
    }

    /// Where the input comes from: "plan", "recovery" or "fallback".
    #[getter]
    fn source(&self) -> &'static str {
        match self.inner.source {
            InputSource::Plan => "plan",
            InputSource::Recovery => "recovery",
            InputSource::Fallback => "fallback",
        }
    }

    /// This period's plan.
    #[getter]
    fn plan(&self) -> PlanPy {
        PlanPy::from(self.inner.plan.clone())
    }

    /// The reference r_1..r_N planned along, shape (N, 2): the one given to `step`, or the
    /// one `step_to_goal` built (along its coarse route, when it routed).
    #[getter]
    fn reference<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, &self.inner.reference)
    }

    /// What was avoided: track id -> the boxes at now + i dt, i = 1..H.
    #[getter]
    fn obstacles(&self) -> BTreeMap<u64, ObstaclePy> {
        self.inner
            .obstacles
            .iter()
            .map(|(id, o)| (*id, ObstaclePy::from(o.clone())))
            .collect()
    }

    /// The tracks whose model failed (id -> why); each is avoided as a constant-velocity box.
    #[getter]
    fn predictor_failures(&self) -> BTreeMap<u64, String> {
        self.inner
            .predictor_failures
            .iter()
            .map(|(id, e)| (*id, e.to_string()))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Decision(source={:?}, status={:?}, obstacles={})",
            self.source(),
            self.inner.plan.status.name(),
            self.inner.obstacles.len()
        )
    }
}

/// LEAP-O for a robot: call `step` once per control period with the time, the robot state,
/// the reference and the objects the perception reports; it keeps one predictor per object id,
/// re-times predictions to now + i dt, falls back to a constant-velocity box for a track whose
/// model fails, and runs the planner and the recovery mode.
#[pyclass(name = "Navigator", module = "leapo")]
pub struct NavigatorPy {
    // A predictor is Send but not Sync; the Mutex makes the class Sync, as Python requires.
    // It is never contended: every method holds the object (step mutably).
    inner: Mutex<Navigator>,
}

impl NavigatorPy {
    fn navigator(&self) -> MutexGuard<'_, Navigator> {
        self.inner.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

#[pymethods]
impl NavigatorPy {
    #[new]
    #[pyo3(signature = (settings=None, *, preset="car", predictor=None, confidence=None, horizon=None, dt=None, recovery=None, forget_after=None))]
    fn new(
        py: Python<'_>,
        settings: Option<&Bound<'_, PyMapping>>,
        preset: &str,
        predictor: Option<&str>,
        confidence: Option<f64>,
        horizon: Option<i64>,
        dt: Option<f64>,
        recovery: Option<bool>,
        forget_after: Option<f64>,
    ) -> PyResult<Self> {
        let kind: PredictorKind = match predictor {
            Some(name) => by_name(py, "predictor", name)?,
            None => PredictorKind::default(),
        };
        let mut resolved = match preset {
            "car" => NavigatorSettings::car(kind),
            "pedestrian" => NavigatorSettings::pedestrian(kind),
            other => {
                return Err(invalid_input(
                    py,
                    format!("preset {other:?} is not valid: expected \"car\" or \"pedestrian\""),
                ));
            }
        };
        if let Some(over) = settings {
            resolved = settings_over(py, resolved, over, "settings")?;
        }
        // Keyword arguments win over the settings mapping.
        if predictor.is_some() {
            resolved.predictor.kind = kind;
        }
        if let Some(h) = horizon {
            resolved.planner.horizon = usize::try_from(h)
                .map_err(|_| invalid_input(py, format!("horizon must be >= 1, got {h}")))?;
        }
        if let Some(dt) = dt {
            resolved.planner.dt = dt;
        }
        if let Some(gamma) = confidence {
            resolved.predictor = resolved
                .predictor
                .with_confidence(ConfidenceSchedule::Constant(gamma));
        }
        resolved.recovery = recovery.unwrap_or(resolved.recovery);
        resolved.forget_after = forget_after.unwrap_or(resolved.forget_after);
        let inner = Navigator::new(resolved).map_err(|e| core_error(py, e))?;
        Ok(Self {
            inner: Mutex::new(inner),
        })
    }

    /// The resolved settings, as a dict of the `NavigatorSettings` fields (what `settings=`
    /// takes).
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::to_python(py, self.navigator().settings())
    }

    /// One control period at time `now` (s): `state` is (x, y, theta, v), `reference` the
    /// points r_1..r_H at now + i dt, shape (H, 2), `objects` the TrackedObjects observed since
    /// the last call. The GIL is released while it runs.
    ///
    /// Bad input raises InvalidInputError and changes nothing.
    #[pyo3(signature = (now, state, reference, objects=Vec::new()))]
    fn step(
        &mut self,
        py: Python<'_>,
        now: f64,
        state: Vec<f64>,
        reference: PyReadonlyArray2<'_, f64>,
        objects: Vec<PyRef<'_, TrackedObjectPy>>,
    ) -> PyResult<DecisionPy> {
        let state = robot_state(py, &state)?;
        let reference = points(py, "reference", &reference)?;
        let objects: Vec<TrackedObject> = objects.iter().map(|o| o.inner).collect();
        let inner = self.inner.get_mut().unwrap_or_else(PoisonError::into_inner);
        let decision = py
            .detach(|| inner.step(now, &state, &reference, &objects))
            .map_err(|e| core_error(py, e))?;
        Ok(DecisionPy { inner: decision })
    }

    /// One control period towards `goal` (x, y) at `speed` m/s, through the way points `path`
    /// (shape (K, 2)) when given: the reference is built from them every period, from the
    /// point of the way nearest the robot, along a coarse route around the people in the way
    /// when the settings' `route` is on (the pedestrian preset's default). Otherwise as `step`.
    ///
    /// Bad input raises InvalidInputError and changes nothing.
    #[pyo3(signature = (now, state, goal, speed, objects=Vec::new(), *, path=None))]
    #[allow(clippy::too_many_arguments)]
    fn step_to_goal(
        &mut self,
        py: Python<'_>,
        now: f64,
        state: Vec<f64>,
        goal: Vec<f64>,
        speed: f64,
        objects: Vec<PyRef<'_, TrackedObjectPy>>,
        path: Option<PyReadonlyArray2<'_, f64>>,
    ) -> PyResult<DecisionPy> {
        let state = robot_state(py, &state)?;
        let [x, y] = goal[..] else {
            return Err(invalid_input(
                py,
                format!("goal must be (x, y), got {} numbers", goal.len()),
            ));
        };
        let path = match &path {
            Some(p) => points(py, "path", p)?,
            None => Vec::new(),
        };
        let goal = Goal {
            position: nalgebra::Vector2::new(x, y),
            speed,
            path,
        };
        let objects: Vec<TrackedObject> = objects.iter().map(|o| o.inner).collect();
        let inner = self.inner.get_mut().unwrap_or_else(PoisonError::into_inner);
        let decision = py
            .detach(|| inner.step_to_goal(now, &state, &goal, &objects))
            .map_err(|e| core_error(py, e))?;
        Ok(DecisionPy { inner: decision })
    }

    /// The ids of the current tracks, ascending.
    #[getter]
    fn tracked_ids(&self) -> Vec<u64> {
        self.navigator().tracked_ids()
    }

    /// The horizon H: the plan's fine steps.
    #[getter]
    fn horizon(&self) -> usize {
        self.navigator().horizon()
    }

    /// N: the plan's steps, and the points of a reference.
    #[getter]
    fn steps(&self) -> usize {
        self.navigator().steps()
    }

    /// The times from now, s, of the plan's states and of a reference's points.
    #[getter]
    fn step_times(&self) -> Vec<f64> {
        self.navigator().step_times()
    }

    /// The control period dt, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.navigator().dt()
    }

    /// Forgets every track, the warm start, the recovery manoeuvre and the time.
    fn reset(&mut self) {
        self.navigator().reset();
    }

    fn __repr__(&self) -> String {
        let nav = self.navigator();
        let s = nav.settings();
        format!(
            "Navigator(horizon={}, dt={}, recovery={}, forget_after={}, tracked_ids={:?})",
            nav.horizon(),
            nav.dt(),
            if s.recovery { "True" } else { "False" },
            s.forget_after,
            nav.tracked_ids()
        )
    }
}
