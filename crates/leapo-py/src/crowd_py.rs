//! The Rust side of `leapo.crowd` (`leapo/_crowd.py`): one crowd episode from a plain dict, and
//! the summary of a predictor's episodes, by the same code as `leapo-sim crowd --json`. Units
//! and results are plain Python data, so an episode can run in another process or machine.

use std::path::PathBuf;

use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopOptions, SettingsSource},
    crowd::{
        CrowdReport, CrowdScenario, EpisodeMetrics, PeopleMotion, Recording, run_episode,
        setup_episode,
    },
};
use pyo3::{prelude::*, types::PyList};
use serde::{Deserialize, Serialize};

use crate::{
    convert::{to_json, to_python},
    errors::invalid_input,
};

/// One crowd episode to run: what `leapo-sim crowd` runs as episode `episode`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CrowdUnit {
    /// A recording, a crowd scenario TOML file, or `circle_crossing`.
    input: PathBuf,
    /// The episode's index.
    episode: usize,
    /// The predictor's name.
    predictor: PredictorKind,
    /// The placement's seed (the episode runs with seed + episode).
    seed: u64,
    /// Horizon H in steps (default: the settings', or 8).
    horizon: Option<usize>,
    /// A constant γ of every person's boxes (default: the settings', or 0.95).
    confidence: Option<f64>,
    /// Navigator settings (`NavigatorSettings` fields, as `leapo-sim crowd --settings` reads
    /// them from a file) over the scenario robot's.
    settings: Option<serde_json::Value>,
    /// How a recording's people move (default replay).
    people: Option<PeopleMotion>,
    /// Whether ORCA people see the robot (default: the scenario's).
    robot_visible: Option<bool>,
}

/// What one episode gives back.
#[derive(Debug, Clone, Serialize)]
struct CrowdEpisode {
    /// The scenario's name.
    scene: String,
    /// The episode's measures.
    metrics: EpisodeMetrics,
}

/// Runs the episode of `unit` (a dict with `input`, `episode`, `predictor`, `seed`, `horizon`,
/// `confidence`, `settings`, `people`, `robot_visible`) and returns `{"scene": name,
/// "metrics": dict}`.
#[pyfunction]
pub fn crowd_episode<'py>(
    py: Python<'py>,
    unit: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let unit: CrowdUnit = serde_json::from_value(to_json(unit, "unit")?)
        .map_err(|e| invalid_input(py, format!("unit: {e}")))?;
    if unit.horizon == Some(0) {
        return Err(invalid_input(py, "horizon must be at least 1"));
    }
    let settings = match &unit.settings {
        Some(value) => Some(SettingsSource::Table(
            toml::Table::try_from(value)
                .map_err(|e| invalid_input(py, format!("settings: not a map of settings: {e}")))?,
            "settings".to_string(),
        )),
        None => None,
    };
    let options = LoopOptions {
        settings,
        predictor: Some(unit.predictor),
        horizon: unit.horizon,
        confidence: unit.confidence,
        ..LoopOptions::default()
    };
    let done = py.detach(|| -> Result<CrowdEpisode, String> {
        let scenario = CrowdScenario::load(&unit.input).map_err(|e| e.to_string())?;
        let recording = match &scenario.recording {
            Some(r) => Some(
                Recording::load(&r.path, r.step_seconds, r.bounds).map_err(|e| e.to_string())?,
            ),
            None => None,
        };
        let setup = setup_episode(
            &scenario,
            recording.as_ref(),
            unit.episode,
            unit.seed,
            unit.people,
            unit.robot_visible,
        )
        .map_err(|e| e.to_string())?;
        let config = scenario
            .loop_config(&options, unit.seed)
            .map_err(|e| e.to_string())?
            .with_seed(unit.seed + unit.episode as u64);
        let record = run_episode(&scenario, &setup, &config).map_err(|e| e.to_string())?;
        Ok(CrowdEpisode {
            scene: scenario.name.clone(),
            metrics: record.metrics,
        })
    });
    let done = done.map_err(|e| invalid_input(py, e))?;
    to_python(py, &done)
}

/// The summary of one predictor's episodes (`metrics` dicts from `crowd_episode`, in episode
/// order) in scene `scene`: the object `leapo-sim crowd --json` prints, but for the planner's
/// wall times, which episodes do not carry back.
#[pyfunction]
pub fn crowd_summary<'py>(
    py: Python<'py>,
    scene: &str,
    predictor: &str,
    metrics: &Bound<'py, PyList>,
) -> PyResult<Bound<'py, PyAny>> {
    let episodes = metrics
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let path = format!("metrics[{i}]");
            serde_json::from_value(to_json(&m, &path)?)
                .map_err(|e| invalid_input(py, format!("{path} is not an episode's metrics: {e}")))
        })
        .collect::<PyResult<Vec<EpisodeMetrics>>>()?;
    if episodes.is_empty() {
        return Err(invalid_input(py, "no episodes to summarise"));
    }
    to_python(py, &CrowdReport::of(scene, predictor, &episodes))
}
