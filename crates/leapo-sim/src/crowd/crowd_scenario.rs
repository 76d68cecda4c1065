//! A crowd scenario: a recording replayed as obstacles, the robot, and how it perceives and
//! judges; as a TOML file, or the defaults around a bare recording.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::{CrowdError, RobotSpec, Task, recording::Bounds};
use leapo_core::predictor::PredictorPreset;

/// Where the people come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordingSpec {
    /// The `frame ped_id x y` file; relative to the scenario file's folder.
    pub path: PathBuf,
    /// Seconds per frame step (default 0.4, the ETH/UCY step); the step in frame numbers is
    /// read from the data.
    #[serde(default = "default_step")]
    pub step_seconds: f64,
    /// The recording's time at scenario time 0 \[s\] (default 0).
    #[serde(default)]
    pub time_offset: f64,
    /// Every person's disc radius, for the planner and for collisions \[m\] (default 0.3).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// The scene [x_min, y_min, x_max, y_max] \[m\]: a recorded position outside it is an error,
    /// and episodes are placed inside it. Default: the recording's bounding box.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Bounds>,
}

fn default_step() -> f64 {
    0.4
}

fn default_radius() -> f64 {
    0.3
}

/// A whole crowd scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrowdScenario {
    /// Name, for reports (default: the recording's file stem).
    #[serde(default)]
    pub name: String,
    /// Control period \[s\] (default 0.1): the robot is moved, people are observed and a plan
    /// is made this often.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Step τ of the plan and of the predictions \[s\] (default: the control period); with H
    /// steps the plan looks H τ ahead. A step longer than the period looks further ahead at the
    /// same problem size; the plan is still remade every period.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plan_step: Option<f64>,
    /// The settings every person's predictor starts from (default `pedestrian`: the walker
    /// preset, [`leapo_core::predictor::pedestrian_settings`]; `core`: the simulation
    /// defaults).
    #[serde(default = "default_predictor_preset")]
    pub predictor_preset: PredictorPreset,
    /// The people.
    pub recording: RecordingSpec,
    /// A person is observed while their centre is this close to the robot's \[m\] (default 8).
    #[serde(default = "default_detection_range")]
    pub detection_range: f64,
    /// The robot (default: the pedestrian preset).
    #[serde(default)]
    pub robot: RobotSpec,
    /// Reference speed along the straight line to the goal \[m/s\] (default 1.2).
    #[serde(default = "default_speed")]
    pub speed: f64,
    /// The goal is reached when the robot's centre is this close \[m\] (default 0.3).
    #[serde(default = "default_goal_tolerance")]
    pub goal_tolerance: f64,
    /// Personal space: time with the robot's rectangle this close to a person's disc counts
    /// as an intrusion \[m\] (default 0.5).
    #[serde(default = "default_personal_space")]
    pub personal_space: f64,
    /// One task to run (`crowd` places its own episodes instead).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<Task>,
}

fn default_dt() -> f64 {
    0.1
}
fn default_predictor_preset() -> PredictorPreset {
    PredictorPreset::Pedestrian
}
fn default_detection_range() -> f64 {
    8.0
}
fn default_speed() -> f64 {
    1.2
}
fn default_goal_tolerance() -> f64 {
    0.3
}
fn default_personal_space() -> f64 {
    0.5
}

impl CrowdScenario {
    /// The defaults around the recording at `path`.
    pub fn around(path: &Path) -> Self {
        Self {
            name: String::new(),
            dt: default_dt(),
            plan_step: None,
            predictor_preset: default_predictor_preset(),
            recording: RecordingSpec {
                path: path.to_path_buf(),
                step_seconds: default_step(),
                time_offset: 0.0,
                radius: default_radius(),
                bounds: None,
            },
            detection_range: default_detection_range(),
            robot: RobotSpec::default(),
            speed: default_speed(),
            goal_tolerance: default_goal_tolerance(),
            personal_space: default_personal_space(),
            task: None,
        }
        .named()
    }

    /// A scenario TOML file (`.toml`), or the defaults around a recording (any other file).
    ///
    /// # Errors
    /// [`CrowdError::Parse`] for an unreadable or invalid TOML file, [`CrowdError::Invalid`]
    /// naming a bad field.
    pub fn load(path: &Path) -> Result<Self, CrowdError> {
        let scenario = if path.extension().is_some_and(|e| e == "toml") {
            let origin = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| CrowdError::Parse {
                origin: origin.clone(),
                message: e.to_string(),
            })?;
            let mut s: Self = toml::from_str(&text).map_err(|e| CrowdError::Parse {
                origin,
                message: e.to_string(),
            })?;
            if s.recording.path.is_relative()
                && let Some(dir) = path.parent()
            {
                s.recording.path = dir.join(&s.recording.path);
            }
            s.named()
        } else {
            Self::around(path)
        };
        scenario.validate()?;
        Ok(scenario)
    }

    /// The plan's step τ \[s\]: `plan_step`, or the control period.
    pub fn plan_step(&self) -> f64 {
        self.plan_step.unwrap_or(self.dt)
    }

    fn named(mut self) -> Self {
        if self.name.is_empty() {
            self.name = self
                .recording
                .path
                .file_stem()
                .map_or_else(|| "crowd".into(), |s| s.to_string_lossy().into_owned());
        }
        self
    }

    /// Checks every field.
    ///
    /// # Errors
    /// [`CrowdError::Invalid`] naming the first bad field.
    pub fn validate(&self) -> Result<(), CrowdError> {
        let bad = |field: &str, reason: &str| {
            Err(CrowdError::Invalid {
                scenario: self.name.clone(),
                field: field.into(),
                reason: reason.into(),
            })
        };
        let positive = [
            ("dt", self.dt),
            ("plan_step", self.plan_step()),
            ("recording.step_seconds", self.recording.step_seconds),
            ("detection_range", self.detection_range),
            ("speed", self.speed),
            ("goal_tolerance", self.goal_tolerance),
        ];
        for (field, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return bad(field, "must be finite and > 0");
            }
        }
        let nonneg = [
            ("recording.radius", self.recording.radius),
            ("personal_space", self.personal_space),
        ];
        for (field, v) in nonneg {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, "must be finite and >= 0");
            }
        }
        if !self.recording.time_offset.is_finite() {
            return bad("recording.time_offset", "must be finite");
        }
        if let Some([x0, y0, x1, y1]) = self.recording.bounds
            && !([x0, y0, x1, y1].iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1)
        {
            return bad(
                "recording.bounds",
                "must be finite [x_min, y_min, x_max, y_max] with min < max",
            );
        }
        if let Err(e) = self.robot.planner_config().validate() {
            return bad("robot", &e.to_string());
        }
        if let Some(t) = &self.task {
            let all = t.start.iter().chain(&t.goal).chain([&t.start_time]);
            if !all.into_iter().all(|v| v.is_finite()) {
                return bad("task", "start, goal and start_time must be finite");
            }
            if !(t.time_limit.is_finite() && t.time_limit > 0.0) {
                return bad("task.time_limit", "must be finite and > 0");
            }
        }
        Ok(())
    }
}
