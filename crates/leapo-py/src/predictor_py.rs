//! `leapo.ObstaclePredictor` and `leapo.Prediction`.

use leapo_core::predictor::{
    Calibration, MeanFunction, ObstaclePredictor, Prediction, Predictor, PredictorSettings,
    Propagation,
};
use nalgebra::Vector2;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::{
    prelude::*,
    types::{PyDict, PyMapping},
};
use serde_json::{Map, Value};

use crate::{
    convert::by_name,
    errors::{invalid_input, predictor_error},
    settings_args::{overrides_of, resolve_settings},
};

/// A (H, 2) float64 array from H vectors.
pub(crate) fn rows<'py>(
    py: Python<'py>,
    v: &[Vector2<f64>],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y]).collect();
    PyArray1::from_vec(py, flat).reshape([v.len(), 2])
}

/// An obstacle-centre prediction for steps 1..H.
#[pyclass(name = "Prediction", module = "leapo", frozen)]
pub struct PredictionPy {
    inner: Prediction,
}

impl From<Prediction> for PredictionPy {
    fn from(inner: Prediction) -> Self {
        Self { inner }
    }
}

/// `propagation=`: "joint" or "independent" (the serde names of `Propagation`).
pub(crate) fn propagation_of(py: Python<'_>, name: &str) -> PyResult<Propagation> {
    by_name(py, "propagation", name)
}

#[pymethods]
impl PredictionPy {
    /// Times of the predicted positions, shape (H,).
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.times())
    }

    /// Expected centres, shape (H, 2).
    #[getter]
    fn mean<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, self.inner.mean())
    }

    /// Per-axis variances of the centres, shape (H, 2).
    #[getter]
    fn var<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, self.inner.variance())
    }

    /// Box half-widths d_i of Prop. 5.1, shape (H, 2).
    #[getter]
    fn half_widths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, self.inner.half_widths())
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        match (self.inner.mean().first(), self.inner.mean().last()) {
            (Some(a), Some(b)) => format!(
                "Prediction(horizon={}, first=({:.3}, {:.3}), last=({:.3}, {:.3}))",
                self.inner.len(),
                a.x,
                a.y,
                b.x,
                b.y
            ),
            _ => "Prediction(horizon=0)".to_string(),
        }
    }
}

/// LEAP-O's online predictor of one obstacle (GP whose prior mean is learned online: linear
/// dynamics by default, or the GRU).
#[pyclass(name = "ObstaclePredictor", module = "leapo")]
pub struct ObstaclePredictorPy {
    inner: ObstaclePredictor,
}

/// The keyword arguments that are no settings fields: H, τ and the GP's mean, which a navigator
/// sets from its planner and its predictor's kind.
#[derive(Default)]
struct Unfiled {
    horizon: Option<usize>,
    dt: Option<f64>,
    mean: Option<MeanFunction>,
}

impl Unfiled {
    fn set(self, settings: &mut PredictorSettings) {
        settings.horizon = self.horizon.unwrap_or(settings.horizon);
        settings.dt = self.dt.unwrap_or(settings.dt);
        settings.mean = self.mean.unwrap_or(settings.mean);
    }
}

/// Takes `horizon`, `dt` and `mean` out of the keyword arguments.
fn take_unfiled(py: Python<'_>, overrides: &mut Map<String, Value>) -> PyResult<Unfiled> {
    let mut unfiled = Unfiled::default();
    if let Some(h) = overrides.remove("horizon") {
        let horizon = h.as_u64().and_then(|h| usize::try_from(h).ok());
        unfiled.horizon = Some(
            horizon.ok_or_else(|| invalid_input(py, format!("horizon must be >= 0, got {h}")))?,
        );
    }
    if let Some(dt) = overrides.remove("dt") {
        unfiled.dt = Some(
            dt.as_f64()
                .ok_or_else(|| invalid_input(py, format!("dt must be a number, got {dt}")))?,
        );
    }
    if let Some(mean) = overrides.remove("mean") {
        let Value::String(name) = &mean else {
            return Err(invalid_input(
                py,
                format!("mean must be a name, got {mean}"),
            ));
        };
        unfiled.mean = Some(by_name(py, "mean", name)?);
    }
    Ok(unfiled)
}

/// The predictor's keyword arguments as settings fields, with the shorthands its keyword
/// arguments have always had: `seed` is the GRU's (`gru.seed`), a number `confidence` is the
/// constant γ, and `propagation` and `calibration` are read by name as the command line
/// reads them (`miss_floor` is the miss floor with its default window).
fn predictor_overrides(
    py: Python<'_>,
    mut overrides: Map<String, Value>,
) -> PyResult<Map<String, Value>> {
    fn named<T: serde::Serialize + serde::de::DeserializeOwned>(
        py: Python<'_>,
        what: &str,
        value: &mut Value,
    ) -> PyResult<()> {
        if let Value::String(name) = value {
            let parsed: T = by_name(py, what, name)?;
            *value = serde_json::to_value(parsed)
                .map_err(|e| invalid_input(py, format!("{what}: {e}")))?;
        }
        Ok(())
    }
    if let Some(seed) = overrides.remove("seed") {
        let gru = overrides
            .entry("gru")
            .or_insert_with(|| Value::Object(Map::new()));
        if let Value::Object(gru) = gru {
            gru.insert("seed".into(), seed);
        }
    }
    if let Some(gamma) = overrides.get_mut("confidence")
        && gamma.is_number()
    {
        *gamma = serde_json::json!({ "constant": gamma.take() });
    }
    for (key, value) in overrides.iter_mut() {
        match key.as_str() {
            "propagation" => named::<Propagation>(py, "propagation", value)?,
            "calibration" => named::<Calibration>(py, "calibration", value)?,
            _ => {}
        }
    }
    Ok(overrides)
}

#[pymethods]
impl ObstaclePredictorPy {
    /// The default settings (see the Rust `PredictorSettings::default`); `settings` replaces
    /// some of its fields (a dict nested like its TOML, e.g. `{"gp": {"min_points_to_fit": 4}}`),
    /// and each keyword argument one top-level field over that (`window=30`), or H, τ and the
    /// GP's mean, which are no settings-file fields (`horizon=8`, `dt=0.1`, `mean="gru"`).
    #[new]
    #[pyo3(signature = (settings=None, **overrides))]
    fn new(
        py: Python<'_>,
        settings: Option<&Bound<'_, PyMapping>>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let mut overrides = overrides_of(overrides)?;
        let unfiled = take_unfiled(py, &mut overrides)?;
        let overrides = predictor_overrides(py, overrides)?;
        let mut settings = resolve_settings(py, PredictorSettings::default(), settings, overrides)?;
        unfiled.set(&mut settings);
        let inner = ObstaclePredictor::new(settings).map_err(|e| predictor_error(py, e))?;
        Ok(Self { inner })
    }

    /// Adds the obstacle's centre `position` (2 numbers) observed at `time` (seconds) and
    /// updates the model.
    fn observe(&mut self, py: Python<'_>, time: f64, position: Vec<f64>) -> PyResult<()> {
        let position = crate::convert::position(py, &position)?;
        let inner = &mut self.inner;
        py.detach(|| inner.observe(time, position))
            .map_err(|e| predictor_error(py, e))
    }

    /// The prediction for steps 1..H after the latest observation.
    fn predict(&self, py: Python<'_>) -> PyResult<PredictionPy> {
        let inner = &self.inner;
        let prediction = py
            .detach(|| inner.predict())
            .map_err(|e| predictor_error(py, e))?;
        Ok(PredictionPy { inner: prediction })
    }

    /// Forgets the obstacle.
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// Positions observed since the last reset.
    #[getter]
    fn n_observations(&self) -> usize {
        self.inner.n_observations()
    }

    /// The horizon H.
    #[getter]
    fn horizon(&self) -> usize {
        self.inner.horizon()
    }

    fn __repr__(&self) -> String {
        let s = self.inner.settings();
        format!(
            "ObstaclePredictor(horizon={}, dt={}, mean={:?}, propagation={:?}, n_observations={})",
            s.horizon,
            s.dt,
            match s.mean {
                MeanFunction::LinearDynamics => "linear_dynamics",
                MeanFunction::Gru => "gru",
                MeanFunction::Constant => "constant",
            },
            format!("{:?}", s.propagation).to_lowercase(),
            self.inner.n_observations()
        )
    }
}
