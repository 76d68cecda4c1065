//! The built-in scenarios, kept as TOML files beside the crate so they read like user ones.

use super::{Scenario, ScenarioError};

const BUILTIN: &[(&str, &str)] = &[
    ("circle", include_str!("../../scenarios/circle.toml")),
    ("sine", include_str!("../../scenarios/sine.toml")),
    ("two", include_str!("../../scenarios/two.toml")),
    ("crossing", include_str!("../../scenarios/crossing.toml")),
    ("head_on", include_str!("../../scenarios/head_on.toml")),
    (
        "converging",
        include_str!("../../scenarios/converging.toml"),
    ),
    (
        "sudden_turn",
        include_str!("../../scenarios/sudden_turn.toml"),
    ),
];

/// Names of the built-in scenarios.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(n, _)| *n).collect()
}

/// The TOML text of a built-in scenario.
pub fn builtin_toml(name: &str) -> Option<&'static str> {
    BUILTIN.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

impl Scenario {
    /// Parses and validates a scenario from TOML text; `origin` names it in errors.
    ///
    /// # Errors
    /// [`ScenarioError::Parse`] or [`ScenarioError::Invalid`].
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let scenario: Self = toml::from_str(text).map_err(|e| ScenarioError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// A built-in scenario by name.
    ///
    /// # Errors
    /// [`ScenarioError::Unknown`] listing the names there are.
    pub fn builtin(name: &str) -> Result<Self, ScenarioError> {
        let text = builtin_toml(name).ok_or_else(|| ScenarioError::Unknown {
            name: name.to_string(),
            known: builtin_names().join(", "),
        })?;
        Self::from_toml(text, name)
    }

    /// A built-in scenario by name, or a TOML file when `name_or_path` ends in `.toml`.
    ///
    /// # Errors
    /// As [`Self::builtin`] and [`Self::from_toml`], or [`ScenarioError::Read`].
    pub fn load(name_or_path: &str) -> Result<Self, ScenarioError> {
        if name_or_path.ends_with(".toml") {
            let text = std::fs::read_to_string(name_or_path).map_err(|e| ScenarioError::Read {
                path: name_or_path.to_string(),
                message: e.to_string(),
            })?;
            Self::from_toml(&text, name_or_path)
        } else {
            Self::builtin(name_or_path)
        }
    }

    /// As [`Self::load`], and a directory is every `.toml` file in it, by file name.
    ///
    /// # Errors
    /// As [`Self::load`]; [`ScenarioError::Read`] for a directory that cannot be listed or
    /// holds no scenario.
    pub fn load_all(name_or_path: &str) -> Result<Vec<Self>, ScenarioError> {
        let path = std::path::Path::new(name_or_path);
        if !path.is_dir() {
            return Ok(vec![Self::load(name_or_path)?]);
        }
        let unreadable = |message: String| ScenarioError::Read {
            path: name_or_path.to_string(),
            message,
        };
        let mut files: Vec<String> = std::fs::read_dir(path)
            .map_err(|e| unreadable(e.to_string()))?
            .filter_map(|entry| entry.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .map(|p| p.to_string_lossy().into_owned())
            .collect();
        if files.is_empty() {
            return Err(unreadable(
                "a directory without .toml scenario files".into(),
            ));
        }
        files.sort();
        files.iter().map(|f| Self::load(f)).collect()
    }
}
