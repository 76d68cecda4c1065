//! A crowd scenario: the people (a recording, or CrowdNav's circle crossing), the robot, and
//! how it perceives and judges; as a TOML file, the defaults around a bare recording, or the
//! built-in `circle_crossing`.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::{CircleCrossing, CrowdError, OrcaSettings, RobotSpec, Task, recording::Bounds};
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
    /// The people as recorded (exactly one of `recording` and `circle_crossing`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub recording: Option<RecordingSpec>,
    /// The people of CrowdNav's circle crossing, driven by ORCA.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circle_crossing: Option<CircleCrossing>,
    /// How ORCA people avoid each other (circle crossing, `crowd --people orca`).
    #[serde(default)]
    pub orca: OrcaSettings,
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
    /// Discomfort: steps with the robot this close to a person's disc \[m\] (default 0.2,
    /// CrowdNav's).
    #[serde(default = "default_discomfort_distance")]
    pub discomfort_distance: f64,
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
fn default_discomfort_distance() -> f64 {
    0.2
}

/// The name `crowd --input` takes for the built-in circle crossing.
pub const CIRCLE_CROSSING: &str = "circle_crossing";

/// The built-in circle crossing: CrowdNav's layout and step (0.25 s, the control period), a
/// disc robot of 0.3 m (the pedestrian preset's model capped at CrowdNav's 1 m/s) with reference
/// speed 1 m/s, planned at the preset's step of 0.1 s (at 0.25 s its coarse steps would look
/// 7.5 s ahead, through boxes held for seconds).
const CIRCLE_CROSSING_TOML: &str = r#"
name = "circle_crossing"
dt = 0.25
plan_step = 0.1
speed = 1.0

[robot]
preset = "pedestrian"
disc_radius = 0.3

[robot.model]
wheelbase = 0.3
steer_max = 1.0
accel_min = -2.0
accel_max = 1.0
v_min = 0.0
v_max = 1.0

[circle_crossing]
"#;

impl CrowdScenario {
    /// The defaults around the recording at `path`.
    pub fn around(path: &Path) -> Self {
        Self {
            name: String::new(),
            dt: default_dt(),
            plan_step: None,
            predictor_preset: default_predictor_preset(),
            recording: Some(RecordingSpec {
                path: path.to_path_buf(),
                step_seconds: default_step(),
                time_offset: 0.0,
                radius: default_radius(),
                bounds: None,
            }),
            circle_crossing: None,
            orca: OrcaSettings::default(),
            detection_range: default_detection_range(),
            robot: RobotSpec::default(),
            speed: default_speed(),
            goal_tolerance: default_goal_tolerance(),
            personal_space: default_personal_space(),
            discomfort_distance: default_discomfort_distance(),
            task: None,
        }
        .named()
    }

    /// The built-in circle crossing ([`CIRCLE_CROSSING`]).
    pub fn circle_crossing() -> Self {
        Self::parse(CIRCLE_CROSSING, CIRCLE_CROSSING_TOML).expect("the built-in scenario parses")
    }

    /// A scenario TOML text from `origin` (a recording's path stays as written).
    ///
    /// # Errors
    /// [`CrowdError::Parse`] for invalid TOML or an unknown key, [`CrowdError::Invalid`]
    /// naming a bad field.
    pub fn parse(origin: &str, text: &str) -> Result<Self, CrowdError> {
        let s: Self = toml::from_str(text).map_err(|e| CrowdError::Parse {
            origin: origin.into(),
            message: e.to_string(),
        })?;
        let s = s.named();
        s.validate()?;
        Ok(s)
    }

    /// A scenario TOML file (`.toml`), the built-in circle crossing ([`CIRCLE_CROSSING`], when
    /// no such file exists), or the defaults around a recording (any other file).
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
            let mut s = Self::parse(&origin, &text)?;
            if let Some(r) = &mut s.recording
                && r.path.is_relative()
                && let Some(dir) = path.parent()
            {
                r.path = dir.join(&r.path);
            }
            s
        } else if path == Path::new(CIRCLE_CROSSING) && !path.exists() {
            Self::circle_crossing()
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

    /// Every person's disc radius \[m\]: the recording's or the circle crossing's.
    pub fn people_radius(&self) -> f64 {
        match (&self.recording, &self.circle_crossing) {
            (Some(r), _) => r.radius,
            (None, Some(c)) => c.human_radius,
            (None, None) => default_radius(),
        }
    }

    fn named(mut self) -> Self {
        if self.name.is_empty() {
            self.name = match &self.recording {
                Some(r) => r
                    .path
                    .file_stem()
                    .map_or_else(|| "crowd".into(), |s| s.to_string_lossy().into_owned()),
                None => CIRCLE_CROSSING.into(),
            };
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
        if self.recording.is_some() == self.circle_crossing.is_some() {
            return bad(
                "recording",
                "exactly one of `recording` and `circle_crossing` must be given",
            );
        }
        let positive = [
            ("dt", self.dt),
            ("plan_step", self.plan_step()),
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
            ("personal_space", self.personal_space),
            ("discomfort_distance", self.discomfort_distance),
        ];
        for (field, v) in nonneg {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, "must be finite and >= 0");
            }
        }
        if let Some(r) = &self.recording {
            if !(r.step_seconds.is_finite() && r.step_seconds > 0.0) {
                return bad("recording.step_seconds", "must be finite and > 0");
            }
            if !(r.radius.is_finite() && r.radius >= 0.0) {
                return bad("recording.radius", "must be finite and >= 0");
            }
            if !r.time_offset.is_finite() {
                return bad("recording.time_offset", "must be finite");
            }
            if let Some([x0, y0, x1, y1]) = r.bounds
                && !([x0, y0, x1, y1].iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1)
            {
                return bad(
                    "recording.bounds",
                    "must be finite [x_min, y_min, x_max, y_max] with min < max",
                );
            }
        }
        if let Some(c) = &self.circle_crossing {
            c.validate(&self.name)?;
        }
        self.orca.validate(&self.name)?;
        if let Err((field, reason)) = self.robot.validate() {
            return bad(&field, &reason);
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
