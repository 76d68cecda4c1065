//! `leapo.ObstaclePredictor` and `leapo.Prediction`.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{
        Calibration, MeanFunction, ObstaclePredictor, Prediction, Predictor, PredictorSettings,
        Propagation,
    },
};
use nalgebra::Vector2;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;

use crate::{
    convert::by_name,
    errors::{invalid_input, predictor_error},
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

#[pymethods]
impl ObstaclePredictorPy {
    #[new]
    #[pyo3(signature = (horizon=8, dt=0.1, mean="linear_dynamics", propagation="joint", confidence=0.95, window=60, gru_min_points=9, seed=0, calibration="miss_ratio"))]
    fn new(
        py: Python<'_>,
        horizon: i64,
        dt: f64,
        mean: &str,
        propagation: &str,
        confidence: f64,
        window: i64,
        gru_min_points: i64,
        seed: i64,
        calibration: &str,
    ) -> PyResult<Self> {
        let count = |name: &str, v: i64| {
            usize::try_from(v)
                .map_err(|_| invalid_input(py, format!("{name} must be >= 0, got {v}")))
        };
        let mean: MeanFunction = by_name(py, "mean", mean)?;
        let propagation = propagation_of(py, propagation)?;
        let calibration: Calibration = by_name(py, "calibration", calibration)?;
        let seed = u64::try_from(seed)
            .map_err(|_| invalid_input(py, format!("seed must be >= 0, got {seed}")))?;
        let mut settings = PredictorSettings {
            horizon: count("horizon", horizon)?,
            dt,
            window: count("window", window)?,
            gru_min_points: count("gru_min_points", gru_min_points)?,
            mean,
            propagation,
            confidence: ConfidenceSchedule::Constant(confidence),
            calibration,
            ..PredictorSettings::default()
        };
        settings.gru.seed = seed;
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
