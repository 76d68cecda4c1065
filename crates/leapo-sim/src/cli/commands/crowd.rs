//! The `leapo-sim crowd` command.

use std::path::PathBuf;

use leapo_sim::{
    PredictorKind,
    closed_loop::{LoopOptions, SettingsSource},
    crowd::{
        CrowdError, CrowdReport, CrowdScenario, PeopleMotion, Recording, run_episode, run_episodes,
        setup_episodes,
    },
    mcap_log::write_episode_file,
    plot::write_crowd_svg,
};

use crate::cli::{CliError, args::ByName, printing::print_json};

/// `leapo-sim crowd`: episodes among a recorded crowd or CrowdNav's circle crossing.
#[derive(Debug, Clone, clap::Args)]
pub struct CrowdArgs {
    /// A `frame ped_id x y` recording (with the default crowd scenario around it), a crowd
    /// scenario TOML file, or `circle_crossing` (the built-in CrowdNav layout).
    #[arg(long, value_name = "FILE")]
    pub input: PathBuf,
    /// Episodes to place and run (a recording: start/goal pairs at different start times; a
    /// circle crossing: humans drawn anew).
    #[arg(long, default_value_t = 50)]
    pub episodes: usize,
    /// How a recording's people move: `replay` (as recorded, the default) or `orca` (each an
    /// ORCA walker from the track's first position and time to its last position at its mean
    /// speed, avoiding the others and the robot). A circle crossing's are always ORCA.
    #[arg(long, value_parser = ByName::<PeopleMotion>::new())]
    pub people: Option<PeopleMotion>,
    /// ORCA people do not see the robot (the default of a circle crossing).
    #[arg(long, conflicts_with = "robot_visible")]
    pub robot_invisible: bool,
    /// ORCA people see and avoid the robot (the default of `--people orca`).
    #[arg(long)]
    pub robot_visible: bool,
    /// The predictor of every person; comma-separated for several, run on the same episodes.
    /// `oracle` reads each person's future from the recording (zero variance): the ceiling of
    /// any predictor. Default: the `--settings` file's, or `lds`.
    #[arg(long, value_delimiter = ',', value_parser = ByName::<PredictorKind>::new())]
    pub predictor: Vec<PredictorKind>,
    /// Seed of the episodes' placement (and, plus the episode's index, of the GRU's weights).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A TOML file of navigator settings, as `run --settings` takes (`leapo-sim settings show
    /// --preset pedestrian` prints them all), merged over the scenario robot's: its planner, the
    /// people's predictors with the scenario's `predictor_preset`, no check of plans that keep
    /// the margin. The flags win over it. The robot's body, which collides, stays the
    /// scenario's `[robot]`; τ is the scenario's plan step. Choose the predictor with
    /// `--predictor`: a `[predictor]` table with a `kind` replaces the predictors' settings
    /// whole, as in every settings file (core defaults for what it leaves out).
    #[arg(long, value_name = "FILE")]
    pub settings: Option<PathBuf>,
    /// Horizon H in steps [default: 8].
    #[arg(long)]
    pub horizon: Option<usize>,
    /// Confidence γ of every person's boxes, in (0, 1) [default: 0.95].
    #[arg(long)]
    pub confidence: Option<f64>,
    /// The planner's real-time budget per period, ms, as `batch --time-budget-ms`. Default:
    /// the settings file's, else none, so that an episode's outcome does not depend on the
    /// machine's load (a robot would use the planner's 50 ms).
    #[arg(long, value_name = "MS")]
    pub time_budget_ms: Option<f64>,
    /// Worker threads.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Print one JSON object per predictor (one line each) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Draw episode 0 and the episodes that collided or did not arrive (at most 6 per
    /// predictor) as SVG files `<scene>_<predictor>_<episode>.svg` into DIR.
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Write the same episodes as `--plots` as MCAP logs `<scene>_<predictor>_<episode>.mcap`
    /// into DIR: the robot, every person (tracked or not), the boxes planned around, the plan.
    #[arg(long, value_name = "DIR")]
    pub mcap: Option<PathBuf>,
}

/// Runs the command: places the episodes, runs them for every predictor (progress on stderr)
/// and prints the table or the JSON.
///
/// # Errors
/// [`CliError`] for a bad scenario or recording (naming file and line), or a bad option.
pub fn execute(args: CrowdArgs) -> Result<(), CliError> {
    if args.horizon == Some(0) {
        return Err(CliError::InvalidOption {
            option: "--horizon",
            reason: "must be at least 1".into(),
        });
    }
    let invalid = |e: CrowdError| CliError::InvalidOption {
        option: "--input",
        reason: e.to_string(),
    };
    let scenario = CrowdScenario::load(&args.input).map_err(invalid)?;
    let kinds: Vec<Option<PredictorKind>> = if args.predictor.is_empty() {
        vec![None]
    } else {
        args.predictor.iter().copied().map(Some).collect()
    };
    let configs = kinds
        .into_iter()
        .map(|kind| {
            let options = LoopOptions {
                settings: args.settings.clone().map(SettingsSource::File),
                predictor: kind,
                horizon: args.horizon,
                confidence: args.confidence,
                time_budget_ms: args.time_budget_ms,
                ..LoopOptions::default()
            };
            scenario.loop_config(&options, args.seed)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let recording = match &scenario.recording {
        Some(r) => Some(Recording::load(&r.path, r.step_seconds, r.bounds).map_err(invalid)?),
        None => None,
    };
    let visible = match (args.robot_visible, args.robot_invisible) {
        (true, _) => Some(true),
        (_, true) => Some(false),
        _ => None,
    };
    let tasks = setup_episodes(
        &scenario,
        recording.as_ref(),
        args.episodes,
        args.seed,
        args.people,
        visible,
    )
    .map_err(invalid)?;
    let bar = indicatif::ProgressBar::new((tasks.len() * configs.len()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} episodes, eta {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    let mut reports = Vec::new();
    for config in &configs {
        let kind = config.predictor();
        let episodes = run_episodes(&scenario, &tasks, config, args.threads, &|| bar.inc(1));
        let episodes = match episodes {
            Ok(e) => e,
            Err(e) => {
                bar.finish_and_clear();
                return Err(e.into());
            }
        };
        let report = CrowdReport::of(&scenario.name, kind.name(), &episodes);
        if args.plots.is_some() || args.mcap.is_some() {
            let mut chosen = vec![0];
            chosen.extend(&report.collision_episode_indices);
            chosen.extend(&report.unreached_episode_indices);
            chosen.sort_unstable();
            chosen.dedup();
            for e in chosen.into_iter().filter(|&e| e < tasks.len()).take(6) {
                let record = run_episode(
                    &scenario,
                    &tasks[e],
                    &config.with_seed(args.seed + e as u64),
                )?;
                let m = &record.metrics;
                let title = format!(
                    "{} episode {e}, {}: {}, min clearance {:.2} m",
                    scenario.name,
                    kind.name(),
                    if m.success {
                        "success"
                    } else if m.collided {
                        "collision"
                    } else {
                        "not arrived"
                    },
                    m.min_clearance
                );
                let stem = format!("{}_{}_{e}", scenario.name, kind.name());
                let shape = scenario.robot.planner_config().shape;
                let radius = scenario.people_radius();
                if let Some(dir) = &args.plots {
                    let path = dir.join(format!("{stem}.svg"));
                    write_crowd_svg(&path, &record, &shape, radius, &title)?;
                }
                if let Some(dir) = &args.mcap {
                    let labels = [
                        ("scene", scenario.name.clone()),
                        ("episode", e.to_string()),
                        ("predictor", kind.name().to_string()),
                    ];
                    let path = dir.join(format!("{stem}.mcap"));
                    write_episode_file(&path, &record, &shape, radius, labels)?;
                }
            }
        }
        reports.push(report);
    }
    bar.finish_and_clear();
    if args.json {
        for r in &reports {
            print_json(r);
        }
    } else {
        println!(
            "crowd: {} ({}), {} episodes, seed {}, H = {}, {} threads",
            scenario.name,
            recording
                .as_ref()
                .map_or(args.input.display().to_string(), |r| r.path.clone()),
            tasks.len(),
            args.seed,
            configs.first().map_or(0, |c| c.horizon()),
            args.threads
        );
        println!("{}", CrowdReport::table_header());
        for r in &reports {
            println!("{}", r.table_row());
        }
    }
    Ok(())
}
