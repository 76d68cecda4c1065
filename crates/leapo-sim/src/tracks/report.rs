//! What `leapo-sim eval-tracks` prints.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use super::TrackScores;

/// One input file's scores.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileScores {
    /// The path as given.
    pub path: String,
    /// Frame numbers per step, read from the data (`null` if nobody is seen twice).
    pub frame_step: Option<f64>,
    /// Pedestrians (tracks) in the file.
    pub tracks: usize,
    /// The scene combination's weights of the predictor's mean, steps 1..pred, at the scene's
    /// last prediction (empty without a combination, and for constant velocity itself).
    pub combination_weights: Vec<f64>,
    /// The scene damping's factors of the predictor's displacements, steps 1..pred, at the
    /// scene's last prediction (empty without damping, and for constant velocity itself).
    pub damping_factors: Vec<f64>,
    /// Its scores.
    #[serde(flatten)]
    pub scores: TrackScores,
}

/// The scores of one predictor: over all windows and per file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictorScores {
    /// Over every window of every file.
    pub overall: TrackScores,
    /// One entry per input, in input order.
    pub files: Vec<FileScores>,
}

/// The report of one run (`--json` prints it as one object).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TracksReport {
    /// `gru`, `gp` or `cv`.
    pub predictor: String,
    /// `strict` or `online`.
    pub protocol: String,
    /// γ of the boxes.
    pub confidence: f64,
    /// Seconds per step.
    pub dt: f64,
    /// Observed points per window.
    pub obs: usize,
    /// Predicted points per window.
    pub pred: usize,
    /// `pedestrian` or `core`.
    pub preset: String,
    /// Box calibration of the GP-based predictor: `model`, `miss_floor` or `miss_ratio`.
    pub calibration: String,
    /// Variance propagation of the GP-based predictor: `independent` or `joint`.
    pub propagation: String,
    /// Scene-level combination of the predictor's mean with constant velocity's: `none` or
    /// `with_cv`.
    pub scene_combination: String,
    /// Scene-level damping of the predictor's displacements: `none` or `fitted`.
    pub scene_damping: String,
    /// Scene-level calibration applied to both predictors: `none` or `conformal`.
    pub scene_calibration: String,
    /// Over every window of every file.
    pub overall: TrackScores,
    /// One entry per input, in input order.
    pub files: Vec<FileScores>,
    /// Constant velocity on the same windows in the same run.
    pub cv: PredictorScores,
}

fn f3(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |v| format!("{v:.3}"))
}

impl TracksReport {
    /// A readable table: one row per file and predictor, then the overall rows.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "eval-tracks: predictor {}, protocol {}, {} + {} steps of {} s, confidence {}, preset {}, calibration {}, propagation {}, scene combination {}, scene damping {}, scene calibration {}",
            self.predictor,
            self.protocol,
            self.obs,
            self.pred,
            self.dt,
            self.confidence,
            self.preset,
            self.calibration,
            self.propagation,
            self.scene_combination,
            self.scene_damping,
            self.scene_calibration
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "  {:<40} {:<6} {:>8} {:>7} {:>7} {:>9} {:>7} {:>10}",
            "file", "pred", "windows", "ADE", "FDE", "coverage", "NLL", "median us"
        );
        let mut row = |name: &str, predictor: &str, sc: &TrackScores| {
            let _ = writeln!(
                s,
                "  {:<40} {:<6} {:>8} {:>7} {:>7} {:>9} {:>7} {:>10}",
                name,
                predictor,
                sc.windows,
                f3(sc.ade),
                f3(sc.fde),
                f3(sc.coverage),
                f3(sc.nll),
                sc.predict_us
                    .map_or_else(|| "-".into(), |v| format!("{v:.0}"))
            );
        };
        for (f, c) in self.files.iter().zip(&self.cv.files) {
            let name = std::path::Path::new(&f.path)
                .file_name()
                .map_or(f.path.clone(), |n| n.to_string_lossy().into_owned());
            row(&name, &self.predictor, &f.scores);
            row("", "cv", &c.scores);
        }
        if self.files.len() > 1 {
            row("overall", &self.predictor, &self.overall);
            row("", "cv", &self.cv.overall);
        }
        let by_step: Vec<String> = self
            .overall
            .coverage_by_step
            .iter()
            .map(|c| format!("{c:.2}"))
            .collect();
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "  coverage by step ({}, overall): {}",
            self.predictor,
            by_step.join(" ")
        );
        s
    }
}
