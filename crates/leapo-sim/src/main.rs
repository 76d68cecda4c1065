//! The `leapo-sim` command line.

use std::{
    path::{Path, PathBuf},
    process::ExitCode,
    sync::Mutex,
    time::{Duration, Instant},
};

use clap::{Parser, Subcommand, ValueEnum};
use leapo_core::{
    chance::ConfidenceSchedule,
    planner::PlannerConfig,
    predictor::{Calibration, Propagation},
    robot::RobotShape,
};
use leapo_sim::{
    PredictorConfig, PredictorKind, SimError,
    batch::{BatchReport, run_batch_observed},
    closed_loop::{LoopConfig, PlannerPreset, RunRecord, run_closed_loop},
    mcap_log::{LogSummary, write_run_file},
    plot::{BatchPlotData, ScenarioPlotOptions, write_batch_plots, write_scenario_svg},
    predict_eval::{PredictEvalReport, TABLE_STEPS, predict_eval},
    scenario::{Scenario, builtin_names, builtin_toml},
    settings_loader::{enum_from_name, settings_file},
    tracks::{
        Preset, Protocol, SceneCalibration, SceneCombination, SceneDamping, SettingsOverrides,
        TracksConfig, TracksError, eval_tracks,
    },
};

#[derive(Parser)]
#[command(
    name = "leapo-sim",
    version,
    about = "LEAP-O simulator: scenarios, evaluations, logs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum CalibrationArg {
    /// Boxes from the model variance alone (Prop. 5.1).
    Model,
    /// Variance floored by the predictor's own recent misses (the default).
    MissFloor,
}

#[derive(Clone, Copy, ValueEnum)]
enum SceneCalibrationArg {
    /// The predictor's own boxes.
    None,
    /// Rolling split-conformal factor per step over the scene's realised predictions
    /// (window 500, from 50 scores on).
    Conformal,
}

#[derive(Clone, Copy, ValueEnum)]
enum SceneCombinationArg {
    /// The predictor's own mean.
    None,
    /// The predictor's mean and constant velocity's, weighted per step by the weight (of 0,
    /// 0.05, ..., 1) with the least distance error over the scene's realised predictions
    /// (½ until 50 per step).
    WithCv,
}

#[derive(Clone, Copy, ValueEnum)]
enum SceneDampingArg {
    /// The displacements as predicted.
    None,
    /// The predicted displacement scaled per step by the factor (of 0.60, 0.61, ..., 1.10) with
    /// the least distance error over the scene's realised predictions (1 until 50 per step).
    Fitted,
}

#[derive(Clone, Copy, ValueEnum)]
enum RecoveryArg {
    /// The loop's recovery mode (the default).
    On,
    /// Apply the planner's first input whatever its status.
    Off,
}

/// Options shared by `run` and `batch`.
#[derive(clap::Args)]
struct LoopArgs {
    /// The predictor of every obstacle.
    #[arg(long, value_parser = by_name::<PredictorKind>, default_value = "lds")]
    predictor: PredictorKind,
    /// Planner preset: `default` (measured best) or `reference` (the paper code's NLP).
    #[arg(long, value_parser = by_name::<PlannerPreset>, default_value = "default")]
    planner: PlannerPreset,
    /// A TOML file of planner settings (fields of `PlannerConfig`; missing ones default), used
    /// instead of the preset.
    #[arg(long, value_name = "FILE")]
    planner_config: Option<String>,
    /// Horizon H in steps.
    #[arg(long, default_value_t = 8)]
    horizon: usize,
    /// Recovery mode when the plan is not safe by the method's guarantee.
    #[arg(long, value_enum, default_value = "on")]
    recovery: RecoveryArg,
    /// The planner's real-time budget per period, ms. Default: none, so that the outcome of a
    /// run does not depend on the machine's load (a robot would use the planner's 50 ms).
    #[arg(long, value_name = "MS")]
    time_budget_ms: Option<f64>,
}

impl LoopArgs {
    fn config(&self, seed: u64) -> Result<LoopConfig, SimError> {
        let mut config = LoopConfig::new(self.predictor, self.planner, self.horizon, seed);
        if let Some(path) = &self.planner_config {
            // Missing fields default (the preset's real-time budget too, as the file says).
            config.planner = settings_file(&PlannerConfig::default(), Path::new(path))?;
            config.planner_name = path.clone();
        }
        if let RecoveryArg::Off = self.recovery {
            config.recovery = false;
        }
        if let Some(ms) = self.time_budget_ms {
            config.planner.scp.time_budget_ms = ms;
        }
        Ok(config)
    }
}

#[derive(Subcommand)]
enum ScenarioCommand {
    /// The names of the built-in scenarios.
    List,
    /// Prints a built-in scenario's TOML.
    Show {
        /// Its name.
        name: String,
    },
}

#[derive(Subcommand)]
enum Command {
    /// One closed-loop run: the robot, the obstacles, a predictor per obstacle and the planner.
    Run {
        /// A built-in scenario (see `scenario list`) or a scenario TOML file.
        #[arg(default_value = "circle")]
        scenario: String,
        /// A scenario TOML file (instead of the positional name).
        #[arg(long, value_name = "FILE")]
        config: Option<String>,
        /// Seed of the obstacle noise and the GRU's initial weights.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        #[command(flatten)]
        options: LoopArgs,
        /// Print the run's metrics as one JSON object instead of a summary.
        #[arg(long)]
        json: bool,
        /// Also write the whole run record (every step) as JSON to FILE.
        #[arg(long, value_name = "FILE")]
        record: Option<String>,
        /// Where to write the run's MCAP log (default `out/<scenario>.mcap`).
        #[arg(long, value_name = "PATH", conflicts_with = "no_mcap")]
        mcap: Option<PathBuf>,
        /// Write no MCAP log.
        #[arg(long)]
        no_mcap: bool,
        /// Where to write the run's picture (default `out/<scenario>.svg`).
        #[arg(long, value_name = "PATH", conflicts_with = "no_plot")]
        plot: Option<PathBuf>,
        /// Draw no picture.
        #[arg(long)]
        no_plot: bool,
        /// After the run, serve it live to the Foxglove app (WebSocket on 127.0.0.1), paced at
        /// its simulated time; starts when a client subscribes, ends with the run.
        #[arg(long)]
        live: bool,
        /// Port of the live view (0: any free port; the one used is printed).
        #[arg(long, default_value_t = 8765, requires = "live")]
        port: u16,
        /// Simulated seconds per wall-clock second of the live view.
        #[arg(long, default_value_t = 1.0, requires = "live")]
        speed: f64,
    },
    /// Many seeds of several scenarios in closed loop, in parallel.
    Batch {
        /// Comma-separated scenarios: built-in names or TOML files.
        #[arg(long, value_delimiter = ',', default_value = "circle,sine,two")]
        scenario: Vec<String>,
        /// Number of seeds (0..N) per scenario.
        #[arg(long, default_value_t = 100)]
        seeds: u64,
        /// Worker threads.
        #[arg(long, default_value_t = 2)]
        threads: usize,
        #[command(flatten)]
        options: LoopArgs,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
        /// Write summary plots (prediction RMSE and coverage by horizon step, planner-time
        /// histogram) as SVG files into DIR.
        #[arg(long, value_name = "DIR")]
        plots: Option<PathBuf>,
    },
    /// Episodes among a recorded crowd (`frame ped_id x y`, e.g. ETH/UCY) replayed as
    /// non-reactive obstacles: success, collisions, clearance, personal space, planner time.
    Crowd(leapo_sim::crowd::cli::CrowdArgs),
    /// Built-in scenarios.
    Scenario {
        #[command(subcommand)]
        command: ScenarioCommand,
    },
    /// Prediction accuracy and calibration with the robot on its reference (no planner).
    PredictEval {
        /// A built-in scenario (circle, sine, two) or a scenario TOML file.
        #[arg(long, default_value = "circle")]
        scenario: String,
        /// The predictor.
        #[arg(long, value_parser = by_name::<PredictorKind>, default_value = "lds")]
        predictor: PredictorKind,
        /// Variance propagation.
        #[arg(long, value_parser = by_name::<Propagation>, default_value = "joint")]
        propagation: Propagation,
        /// Number of seeds (0..N).
        #[arg(long, default_value_t = 50)]
        seeds: u64,
        /// Box calibration of the GP-based predictors.
        #[arg(long, value_enum, default_value = "miss-floor")]
        calibration: CalibrationArg,
        /// Confidence γ of the boxes, in (0, 1).
        #[arg(long, default_value_t = 0.95)]
        confidence: f64,
        /// Horizon H in steps.
        #[arg(long, default_value_t = 8)]
        horizon: usize,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Prediction accuracy and calibration on recorded tracks (`frame ped_id x y` files, e.g.
    /// ETH/UCY): every window of every track, the chosen predictor and constant velocity.
    EvalTracks {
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
        #[arg(long, value_parser = by_name::<PredictorKind>)]
        predictor: Option<PredictorKind>,
        /// strict: a fresh predictor sees only the last `obs` points; online: one predictor
        /// per track sees all of its past.
        #[arg(long, value_parser = by_name::<Protocol>, default_value = "strict")]
        protocol: Protocol,
        /// Confidence γ of the boxes, in (0, 1).
        #[arg(long, default_value_t = 0.95)]
        confidence: f64,
        /// Settings the predictors start from.
        #[arg(long, value_parser = by_name::<Preset>, default_value = "pedestrian")]
        preset: Preset,
        /// Overrides the preset's box calibration (GP-based predictors).
        #[arg(long, value_enum)]
        calibration: Option<CalibrationArg>,
        /// Overrides the preset's variance propagation (GP-based predictors).
        #[arg(long, value_parser = by_name::<Propagation>)]
        propagation: Option<Propagation>,
        /// A TOML file of overrides over the preset: tables `[predictor]` (PredictorSettings
        /// fields, e.g. `gru_min_points = 5`, `[predictor.gp.initial]`) and `[cv]`.
        #[arg(long)]
        settings: Option<PathBuf>,
        /// Scene-level combination of the predictor's mean with constant velocity's, weighted
        /// by the realised predictions of every pedestrian so far (causal; before the scene
        /// calibration).
        /// Default: the recommended pedestrian predictor's.
        #[arg(long, value_enum)]
        scene_combination: Option<SceneCombinationArg>,
        /// Scene-level damping of the predictor's displacements from the last observed
        /// position, fitted to the realised predictions of every pedestrian so far (causal;
        /// after the combination, before the scene calibration).
        /// Default: the recommended pedestrian predictor's.
        #[arg(long, value_enum)]
        scene_damping: Option<SceneDampingArg>,
        /// Scene-level calibration of both predictors' boxes from the realised predictions of
        /// every pedestrian so far (causal).
        /// Default: the recommended pedestrian predictor's.
        #[arg(long, value_enum)]
        scene_calibration: Option<SceneCalibrationArg>,
        /// Seed of the GRU's initial weights.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Worker threads (default: available cores); results do not depend on it.
        #[arg(long)]
        threads: Option<usize>,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
    },
}

/// A command-line value by the serde name of its Rust type (`enum_from_name`).
fn by_name<T: serde::de::DeserializeOwned>(name: &str) -> Result<T, String> {
    enum_from_name(name)
}

fn calibration(c: CalibrationArg) -> Calibration {
    match c {
        CalibrationArg::Model => Calibration::Model,
        CalibrationArg::MissFloor => Calibration::default(),
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `run --live`: serves the finished run to the Foxglove app.
#[cfg(feature = "live")]
fn serve_live(run: &RunRecord, shape: &RobotShape, port: u16, speed: f64) -> Result<(), SimError> {
    let settings = leapo_sim::mcap_log::LiveSettings { port, speed };
    let summary = leapo_sim::mcap_log::serve_run(run, shape, &settings, |port| {
        println!(
            "  live: ws://127.0.0.1:{port} (Foxglove: Open connection, Foxglove WebSocket); \
             waiting for a client to subscribe"
        );
    })?;
    println!(
        "  live: {} messages in {:.1} s at {speed}x, server stopped",
        summary.messages,
        summary.playback_time.as_secs_f64()
    );
    Ok(())
}

#[cfg(not(feature = "live"))]
fn serve_live(_: &RunRecord, _: &RobotShape, _: u16, _: f64) -> Result<(), SimError> {
    Err(SimError::InvalidOption {
        option: "--live",
        reason: "this leapo-sim was built without the `live` feature".into(),
    })
}

fn run(cli: Cli) -> Result<(), SimError> {
    match cli.command {
        Command::EvalTracks {
            input,
            dt,
            obs,
            pred,
            predictor,
            protocol,
            confidence,
            preset,
            calibration: calibration_arg,
            propagation: propagation_arg,
            settings,
            scene_combination,
            scene_damping,
            scene_calibration,
            seed,
            threads,
            json,
        } => {
            let overrides = match settings {
                None => SettingsOverrides::default(),
                Some(path) => {
                    let name = path.display().to_string();
                    let text = std::fs::read_to_string(&path).map_err(|e| TracksError::Io {
                        path: name.clone(),
                        reason: e.to_string(),
                    })?;
                    SettingsOverrides::parse(&name, &text)?
                }
            };
            // Without flags, the recommended pedestrian predictor; each flag overrides one part.
            let recommended = TracksConfig::recommended();
            let config = TracksConfig {
                dt,
                obs,
                pred,
                kind: predictor.unwrap_or(recommended.kind),
                protocol,
                confidence,
                preset,
                calibration: calibration_arg.map(calibration),
                propagation: propagation_arg,
                seed,
                threads: threads
                    .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
                overrides,
                scene_combination: scene_combination.map_or(recommended.scene_combination, |c| {
                    match c {
                        SceneCombinationArg::None => SceneCombination::None,
                        SceneCombinationArg::WithCv => SceneCombination::WITH_CV,
                    }
                }),
                scene_damping: scene_damping.map_or(recommended.scene_damping, |d| match d {
                    SceneDampingArg::None => SceneDamping::None,
                    SceneDampingArg::Fitted => SceneDamping::FITTED,
                }),
                scene_calibration: scene_calibration.map_or(recommended.scene_calibration, |c| {
                    match c {
                        SceneCalibrationArg::None => SceneCalibration::None,
                        SceneCalibrationArg::Conformal => SceneCalibration::CONFORMAL,
                    }
                }),
            };
            let report = eval_tracks(&input, &config)?;
            if json {
                println!(
                    "{}",
                    serde_json::to_string(&report).expect("report serialises")
                );
            } else {
                print!("{}", report.table());
            }
            Ok(())
        }
        Command::Run {
            scenario,
            config,
            seed,
            options,
            json,
            record,
            mcap,
            no_mcap,
            plot,
            no_plot,
            live,
            port,
            speed,
        } => {
            let scenario = Scenario::load(config.as_deref().unwrap_or(&scenario))?;
            let loop_config = options.config(seed)?;
            let shape = loop_config.planner.shape;
            let start = Instant::now();
            let run = run_closed_loop(&scenario, &loop_config)?;
            let run_time = start.elapsed();
            let out = |ext: &str| Path::new("out").join(format!("{}.{ext}", scenario.name));
            let log = if no_mcap {
                None
            } else {
                let path = mcap.unwrap_or_else(|| out("mcap"));
                Some((write_run_file(&path, &run, &shape)?, path))
            };
            let picture = if no_plot {
                None
            } else {
                let path = plot.unwrap_or_else(|| out("svg"));
                let start = Instant::now();
                let options = ScenarioPlotOptions {
                    shape,
                    ..ScenarioPlotOptions::default()
                };
                write_scenario_svg(&path, &run, &options)?;
                Some((path, start.elapsed()))
            };
            if let Some(path) = record {
                let text = serde_json::to_string(&run).expect("run record serialises");
                std::fs::write(&path, text).map_err(|e| SimError::InvalidOption {
                    option: "--record",
                    reason: format!("cannot write {path}: {e}"),
                })?;
            }
            if json {
                println!(
                    "{}",
                    serde_json::to_string(&run.metrics).expect("metrics serialise")
                );
            } else {
                print_run(&run);
                println!("  run time: {:.1} ms", ms(run_time));
                if let Some((summary, path)) = &log {
                    print_log(path, summary, run_time);
                }
                if let Some((path, time)) = &picture {
                    println!("  picture: {} ({:.1} ms)", path.display(), ms(*time));
                }
            }
            if live {
                serve_live(&run, &shape, port, speed)?;
            }
            Ok(())
        }
        Command::Batch {
            scenario,
            seeds,
            threads,
            options,
            json,
            plots,
        } => {
            let scenarios: Vec<Scenario> = scenario
                .iter()
                .map(|s| Scenario::load(s))
                .collect::<Result<_, _>>()?;
            let bar = indicatif::ProgressBar::new(seeds * scenarios.len() as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} runs, eta {eta}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            let loop_config = options.config(0)?;
            let plot_data = Mutex::new(BatchPlotData::new(
                loop_config.predictor.name(),
                loop_config.confidence,
            ));
            let collect = |record: &RunRecord| {
                if plots.is_some() {
                    plot_data
                        .lock()
                        .expect("no worker panics holding the lock")
                        .add_run(record);
                }
            };
            let report = run_batch_observed(
                &scenarios,
                &loop_config,
                seeds,
                threads,
                &|| bar.inc(1),
                &collect,
            );
            bar.finish_and_clear();
            let report = report?;
            let written = match &plots {
                Some(dir) => {
                    let data = plot_data.into_inner().expect("workers finished");
                    write_batch_plots(dir, &data)?
                }
                None => Vec::new(),
            };
            if json {
                println!(
                    "{}",
                    serde_json::to_string(&report).expect("report serialises")
                );
            } else {
                print_batch(&report);
                for path in &written {
                    println!("  plot: {}", path.display());
                }
            }
            Ok(())
        }
        Command::Crowd(args) => leapo_sim::crowd::cli::run(&args).map(drop),
        Command::Scenario { command } => {
            match command {
                ScenarioCommand::List => {
                    for name in builtin_names() {
                        println!("{name}");
                    }
                }
                ScenarioCommand::Show { name } => {
                    // Checks the name (and gives the list of known ones when wrong).
                    Scenario::builtin(&name)?;
                    print!("{}", builtin_toml(&name).expect("checked above"));
                }
            }
            Ok(())
        }
        Command::PredictEval {
            scenario,
            predictor,
            propagation,
            calibration,
            seeds,
            confidence,
            horizon,
            json,
        } => {
            if seeds == 0 {
                return Err(SimError::InvalidOption {
                    option: "--seeds",
                    reason: "must be at least 1".into(),
                });
            }
            let scenario = Scenario::load(&scenario)?;
            let config = PredictorConfig {
                kind: predictor,
                horizon,
                dt: scenario.dt,
                propagation,
                confidence: ConfidenceSchedule::Constant(confidence),
                calibration: self::calibration(calibration),
                seed: 0,
            };
            let report = predict_eval(&scenario, &config, seeds)?;
            if json {
                println!(
                    "{}",
                    serde_json::to_string(&report).expect("report serialises")
                );
            } else {
                print_table(&report);
            }
            Ok(())
        }
    }
}

fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.3}"))
}

fn print_table(r: &PredictEvalReport) {
    println!(
        "predict-eval: scenario {}, predictor {}, propagation {}, calibration {}, confidence {}, {} seeds, H = {}",
        r.scenario, r.predictor, r.propagation, r.calibration, r.confidence, r.seeds, r.horizon
    );
    println!();
    let header: Vec<String> = TABLE_STEPS.iter().map(|k| format!("{k:>7}")).collect();
    println!("  RMSE [m] at step {}   mean", header.join(""));
    let row: Vec<String> = TABLE_STEPS
        .iter()
        .map(|k| format!("{:>7}", fmt(r.rmse_at[&k.to_string()])))
        .collect();
    println!(
        "                   {} {:>6}",
        row.join(""),
        fmt(r.rmse_at_mean)
    );
    println!();
    println!(
        "  mean RMSE over all {} predictions: {} m",
        r.predictions,
        fmt(r.rmse_mean)
    );
    println!(
        "  coverage of the {:.0}% boxes: {:.3}",
        100.0 * r.confidence,
        r.coverage
    );
    let by_step: Vec<String> = r
        .coverage_by_step
        .iter()
        .map(|c| format!("{c:.3}"))
        .collect();
    println!("  coverage by horizon step: {}", by_step.join(" "));
    println!(
        "  update + predict: median {:.1} us, p99 {:.1} us",
        r.update_us.median, r.update_us.p99
    );
}

fn print_run(run: &RunRecord) {
    let m = &run.metrics;
    println!(
        "run: scenario {}, seed {}, predictor {}, planner {}, H = {}, {} periods",
        run.scenario, run.seed, run.predictor, run.planner, run.horizon, m.periods
    );
    println!("  collisions: {} steps", m.collision_steps);
    println!("  min clearance: {:.3} m", m.min_clearance);
    println!(
        "  tracking error: mean {:.3} m, max {:.3} m; detour {:.3} m, max lateral deviation {:.3} m",
        m.tracking_error_mean, m.tracking_error_max, m.detour, m.max_lateral_deviation
    );
    println!(
        "  planner time: median {:.2} ms, p99 {:.2} ms, max {:.2} ms",
        m.plan_ms.median, m.plan_ms.p99, m.plan_ms.max
    );
    println!("  SCP iterations: mean {:.2}", m.scp_iterations_mean);
    let statuses: Vec<String> = m.statuses.iter().map(|(k, v)| format!("{k} {v}")).collect();
    println!("  statuses: {}", statuses.join(", "));
    println!(
        "  fallbacks: {}, recovery periods: {}",
        m.fallbacks, m.recoveries
    );
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn print_log(path: &Path, s: &LogSummary, run_time: Duration) {
    println!(
        "  log: {} ({} messages on {} channels, {:.1} KB), written in {:.1} ms = {:.2}% of the run's time",
        path.display(),
        s.messages,
        s.channels,
        s.bytes as f64 / 1e3,
        ms(s.write_time),
        100.0 * s.write_time.as_secs_f64() / run_time.as_secs_f64().max(1e-12)
    );
}

fn print_batch(r: &BatchReport) {
    println!(
        "batch: predictor {}, planner {}, H = {}, {} seeds, {} threads",
        r.predictor, r.planner, r.horizon, r.seeds, r.threads
    );
    println!(
        "  {:<12} {:>5} {:>9} {:>9} {:>9} {:>23} {:>6} {:>9} {:>9}",
        "scenario",
        "runs",
        "coll.runs",
        "min clr",
        "track err",
        "plan ms med/p99/max",
        "iters",
        "fallbacks",
        "recovery"
    );
    for (name, s) in &r.scenarios {
        println!(
            "  {:<12} {:>5} {:>9} {:>9.3} {:>9.3} {:>7.2}/{:>7.2}/{:>7.2} {:>6.2} {:>9} {:>9}",
            name,
            s.runs,
            s.collision_runs,
            s.min_clearance,
            s.tracking_error_mean,
            s.plan_ms.median,
            s.plan_ms.p99,
            s.plan_ms.max,
            s.scp_iterations_mean,
            s.fallbacks,
            s.recoveries
        );
    }
}
