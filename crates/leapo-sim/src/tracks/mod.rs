//! Prediction on recorded tracks (`frame ped_id x y` files such as the ETH/UCY pedestrian
//! benchmarks): every window of `obs` observed and `pred` future points of every track is
//! predicted and scored, by the chosen predictor and by constant velocity on the same windows.
//!
//! The pieces, one per file: the files are read by [`crate::track_file`], [`evaluate_track`] runs a predictor over a track's
//! windows under a [`Protocol`], the scene learners ([`combine_scene`], [`damp_scene`],
//! [`calibrate_scene`]) revise a scene's predictions from its realised ones, causally,
//! [`TrackScores`] scores the predictions, and [`TracksReport`] gathers them per file and overall.

mod calibrate;
mod combine;
mod config;
mod damp;
mod error;
mod evaluate;
mod leader;
mod order;
mod report;
mod score;

use std::path::PathBuf;

pub use calibrate::{SceneCalibration, calibrate_scene};
pub use combine::{SceneCombination, combine_scene};
pub use config::{Protocol, SettingsOverrides, TracksConfig};
pub use damp::{SceneDamping, damp_scene};
pub use error::TracksError;
pub use evaluate::{WindowRecord, evaluate_track, window_ends};
pub use report::{FileScores, PredictorScores, TracksReport};
pub use score::{NLL_MIN_VARIANCE, TrackScores};

use crate::{
    parallel::parallel_map,
    predictor_kind::PredictorKind,
    settings_loader::variant_name,
    sim_predictor_choice::SimPredictorChoice,
    track_file::{SceneTracks, read_rows, split_tracks},
};

/// The predictions of one file's windows, per track, for the evaluated predictor and for
/// constant velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct FileRecords {
    /// The path as given.
    pub path: String,
    /// Its tracks.
    pub scene: SceneTracks,
    /// The evaluated predictor's windows, per track (in track order).
    pub records: Vec<Vec<WindowRecord>>,
    /// Constant velocity's windows, per track.
    pub cv_records: Vec<Vec<WindowRecord>>,
    /// The scene combination's weights w_1..w_H at the scene's last prediction (empty without
    /// a combination).
    pub combination_weights: Vec<f64>,
    /// The scene damping's factors α_1..α_H at the scene's last prediction (empty without
    /// damping).
    pub damping_factors: Vec<f64>,
}

/// Reads every input and predicts every window, the evaluated predictor and constant velocity,
/// then, scene by scene, combines the predictor's windows with constant velocity's
/// (`config.scene_combination`), damps the predictor's displacements (`config.scene_damping`)
/// and applies `config.scene_calibration` to both.
///
/// # Errors
/// [`TracksError`]: a bad option, an unreadable or malformed file (naming the file and line), a
/// predictor failure (naming the file and pedestrian).
pub fn predict_files(
    inputs: &[PathBuf],
    config: &TracksConfig,
) -> Result<Vec<FileRecords>, TracksError> {
    config.validate()?;
    let (main_settings, cv_settings) = (
        config.settings(config.kind)?,
        config.settings(PredictorKind::Model(
            leapo_core::predictor::PredictorKind::Cv,
        ))?,
    );
    if inputs.is_empty() {
        return Err(TracksError::InvalidOption {
            option: "--input",
            reason: "give at least one file".into(),
        });
    }
    let mut scenes = Vec::with_capacity(inputs.len());
    for path in inputs {
        let name = path.display().to_string();
        let rows = read_rows(path)?;
        let scene = split_tracks(&name, &rows, config.dt)?;
        scenes.push((name, scene));
    }
    // One job per (file, track), longest tracks first for balance.
    let jobs: Vec<(usize, usize)> = scenes
        .iter()
        .enumerate()
        .flat_map(|(f, (_, s))| (0..s.tracks.len()).map(move |t| (f, t)))
        .collect();
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&j| std::cmp::Reverse(scenes[jobs[j].0].1.tracks[jobs[j].1].len()));
    type Pair = (Vec<WindowRecord>, Vec<WindowRecord>);
    let results: Vec<Result<Pair, TracksError>> = parallel_map(&order, config.threads, |j| {
        let (f, t) = jobs[j];
        let (path, scene) = &scenes[f];
        let track = &scene.tracks[t];
        let failed = |source| TracksError::Predictor {
            path: path.clone(),
            id: track.id,
            source,
        };
        let main = evaluate_track(track, config, &main_settings).map_err(failed)?;
        let cv = if config.kind == PredictorKind::Model(leapo_core::predictor::PredictorKind::Cv) {
            main.clone()
        } else {
            evaluate_track(track, config, &cv_settings).map_err(failed)?
        };
        Ok((main, cv))
    });
    let mut files: Vec<FileRecords> = scenes
        .into_iter()
        .map(|(path, scene)| FileRecords {
            path,
            scene,
            records: Vec::new(),
            cv_records: Vec::new(),
            combination_weights: Vec::new(),
            damping_factors: Vec::new(),
        })
        .collect();
    for ((f, _), result) in jobs.iter().zip(results) {
        let (main, cv) = result?;
        files[*f].records.push(main);
        files[*f].cv_records.push(cv);
    }
    for f in &mut files {
        if let Some(step) = f.scene.frame_step {
            f.combination_weights = combine_scene(
                &mut f.records,
                &f.cv_records,
                step,
                config.confidence,
                config.scene_combination,
            )?;
            f.damping_factors = damp_scene(
                &mut f.records,
                step,
                config.confidence,
                config.scene_damping,
            )?;
            for records in [&mut f.records, &mut f.cv_records] {
                calibrate_scene(records, step, config.confidence, config.scene_calibration)?;
            }
        }
    }
    Ok(files)
}

/// Scores the predictions of [`predict_files`] into the report.
///
/// # Errors
/// As [`TracksConfig::settings`].
pub fn report(files: &[FileRecords], config: &TracksConfig) -> Result<TracksReport, TracksError> {
    let scores = |pick: fn(&FileRecords) -> &Vec<Vec<WindowRecord>>, combined: bool| {
        let per_file: Vec<FileScores> = files
            .iter()
            .map(|f| FileScores {
                path: f.path.clone(),
                frame_step: f.scene.frame_step,
                tracks: f.scene.tracks.len(),
                combination_weights: if combined {
                    f.combination_weights.clone()
                } else {
                    Vec::new()
                },
                damping_factors: if combined {
                    f.damping_factors.clone()
                } else {
                    Vec::new()
                },
                scores: TrackScores::of(pick(f).iter().flatten(), config.pred),
            })
            .collect();
        let overall = TrackScores::of(
            files.iter().flat_map(|f| pick(f).iter().flatten()),
            config.pred,
        );
        PredictorScores {
            overall,
            files: per_file,
        }
    };
    let main = scores(|f| &f.records, true);
    // The report names the GP-based predictors' calibration and propagation (whatever the kind).
    let settings = match config.settings(PredictorKind::Model(
        leapo_core::predictor::PredictorKind::Gp,
    ))? {
        SimPredictorChoice::Model(choice) => choice.gp_settings(),
        SimPredictorChoice::Oracle { .. } => None,
    }
    .unwrap_or_default();
    Ok(TracksReport {
        predictor: config.kind.name().into(),
        protocol: config.protocol.name().into(),
        confidence: config.confidence,
        dt: config.dt,
        obs: config.obs,
        pred: config.pred,
        preset: variant_name(&config.preset).into(),
        calibration: variant_name(&settings.calibration).into(),
        propagation: variant_name(&settings.propagation).into(),
        scene_combination: config.scene_combination.name().into(),
        scene_damping: config.scene_damping.name().into(),
        scene_calibration: config.scene_calibration.name().into(),
        overall: main.overall,
        files: main.files,
        cv: scores(|f| &f.cv_records, false),
    })
}

/// [`predict_files`] then [`report`]: what `leapo-sim eval-tracks` runs.
///
/// # Errors
/// As [`predict_files`].
pub fn eval_tracks(inputs: &[PathBuf], config: &TracksConfig) -> Result<TracksReport, TracksError> {
    let files = predict_files(inputs, config)?;
    report(&files, config)
}
