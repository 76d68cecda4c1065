//! `leapo-sim eval-tracks`: prediction accuracy and calibration on recorded tracks.

use std::path::PathBuf;

use leapo_core::predictor::{Calibration, PredictorPreset, Propagation};
use leapo_sim::{
    PredictorKind,
    track_file::TrackFileError,
    tracks::{
        Protocol, SceneCalibration, SceneCombination, SceneDamping, SettingsOverrides,
        TracksConfig, TracksError, eval_tracks,
    },
};

use crate::cli::{CliError, args::ByName, printing::print_json};

#[derive(clap::Args)]
pub struct EvalTracksArgs {
    /// A `frame ped_id x y` file (TAB or whitespace separated); repeat for several.
    #[arg(long, required = true)]
    input: Vec<PathBuf>,
    /// Seconds per frame step of the data (the frame step itself is read from the data).
    #[arg(long, default_value_t = 0.4)]
    dt: f64,
    /// Observed points per window.
    #[arg(long, default_value_t = 8)]
    obs: usize,
    /// Predicted points per window (the predictor's horizon).
    #[arg(long, default_value_t = 12)]
    pred: usize,
    /// The predictor (constant velocity is always evaluated beside it). Default: the
    /// recommended pedestrian predictor's (`gp`, see `TracksConfig::recommended`).
    #[arg(long, value_parser = ByName::<PredictorKind>::new())]
    predictor: Option<PredictorKind>,
    /// strict: a fresh predictor sees only the last `obs` points; online: one predictor
    /// per track sees all of its past.
    #[arg(long, value_parser = ByName::<Protocol>::new(), default_value = "strict")]
    protocol: Protocol,
    /// Confidence γ of the boxes, in (0, 1).
    #[arg(long, default_value_t = 0.95)]
    confidence: f64,
    /// Settings the predictors start from.
    #[arg(long, value_parser = ByName::<PredictorPreset>::new(), default_value = "pedestrian")]
    preset: PredictorPreset,
    /// Overrides the preset's box calibration (GP-based predictors): `model`, `miss_floor` or
    /// `miss_ratio`.
    #[arg(long, value_parser = ByName::<Calibration>::new())]
    calibration: Option<Calibration>,
    /// Overrides the preset's variance propagation (GP-based predictors).
    #[arg(long, value_parser = ByName::<Propagation>::new())]
    propagation: Option<Propagation>,
    /// A TOML file of overrides over the preset: tables `[predictor]` (PredictorSettings
    /// fields, e.g. `gru_min_points = 5`, `[predictor.gp.initial]`) and `[cv]`.
    #[arg(long)]
    settings: Option<PathBuf>,
    /// Scene-level combination of the predictor's mean with constant velocity's, weighted
    /// by the realised predictions of every pedestrian so far (causal; before the scene
    /// calibration).
    /// `with_cv`: weighted per step by the weight (of 0, 0.05, ..., 1) with the least distance
    /// error over the scene's realised predictions (½ until 50 per step); `none`: the
    /// predictor's own mean.
    /// Default: the recommended pedestrian predictor's.
    #[arg(long, value_parser = ByName::<SceneCombination>::new())]
    scene_combination: Option<SceneCombination>,
    /// Scene-level damping of the predictor's displacements from the last observed
    /// position, fitted to the realised predictions of every pedestrian so far (causal;
    /// after the combination, before the scene calibration).
    /// `fitted`: the predicted displacement scaled per step by the factor (of 0.60, 0.61, ...,
    /// 1.10) with the least distance error over the scene's realised predictions (1 until 50
    /// per step); `none`: as predicted.
    /// Default: the recommended pedestrian predictor's.
    #[arg(long, value_parser = ByName::<SceneDamping>::new())]
    scene_damping: Option<SceneDamping>,
    /// Scene-level calibration of both predictors' boxes from the realised predictions of
    /// every pedestrian so far (causal).
    /// `conformal`: a rolling split-conformal factor per step (window 500, from 50 scores on);
    /// `none`: the predictor's own boxes.
    /// Default: the recommended pedestrian predictor's.
    #[arg(long, value_parser = ByName::<SceneCalibration>::new())]
    scene_calibration: Option<SceneCalibration>,
    /// Seed of the GRU's initial weights.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Worker threads (default: available cores); results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn execute(args: EvalTracksArgs) -> Result<(), CliError> {
    let overrides = match &args.settings {
        None => SettingsOverrides::default(),
        Some(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| {
                TracksError::from(TrackFileError::Io {
                    path: name.clone(),
                    reason: e.to_string(),
                })
            })?;
            SettingsOverrides::parse(&name, &text)?
        }
    };
    // Without flags, the recommended pedestrian predictor; each flag overrides one part.
    let recommended = TracksConfig::recommended();
    let config = TracksConfig {
        dt: args.dt,
        obs: args.obs,
        pred: args.pred,
        kind: args.predictor.unwrap_or(recommended.kind),
        protocol: args.protocol,
        confidence: args.confidence,
        preset: args.preset,
        calibration: args.calibration,
        propagation: args.propagation,
        seed: args.seed,
        threads: args
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        overrides,
        scene_combination: args
            .scene_combination
            .unwrap_or(recommended.scene_combination),
        scene_damping: args.scene_damping.unwrap_or(recommended.scene_damping),
        scene_calibration: args
            .scene_calibration
            .unwrap_or(recommended.scene_calibration),
    };
    let report = eval_tracks(&args.input, &config)?;
    if args.json {
        print_json(&report);
    } else {
        print!("{}", report.table());
    }
    Ok(())
}
