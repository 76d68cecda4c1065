//! The `leapo-sim crowd` command.

use std::path::PathBuf;

use leapo_sim::{
    PredictorKind, SimError,
    closed_loop::LoopOptions,
    crowd::{
        CrowdError, CrowdReport, CrowdScenario, Recording, place_episodes, run_episode,
        run_episodes,
    },
    mcap_log::write_episode_file,
    plot::write_crowd_svg,
};

use crate::cli::{args::ByName, printing::print_json};

/// `leapo-sim crowd`: episodes among a recorded crowd.
#[derive(Debug, Clone, clap::Args)]
pub struct CrowdArgs {
    /// A `frame ped_id x y` recording (with the default crowd scenario around it) or a crowd
    /// scenario TOML file.
    #[arg(long, value_name = "FILE")]
    pub input: PathBuf,
    /// Episodes (start/goal pairs at different start times) to place and run.
    #[arg(long, default_value_t = 50)]
    pub episodes: usize,
    /// The predictor of every person; comma-separated for several, run on the same episodes.
    /// `oracle` reads each person's future from the recording (zero variance): the ceiling of
    /// any predictor.
    #[arg(long, value_delimiter = ',', value_parser = ByName::<PredictorKind>::new(), default_value = "lds")]
    pub predictor: Vec<PredictorKind>,
    /// Seed of the episodes' placement (and, plus the episode's index, of the GRU's weights).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Horizon H in steps.
    #[arg(long, default_value_t = 8)]
    pub horizon: usize,
    /// Confidence γ of every person's boxes, in (0, 1) [default: 0.95].
    #[arg(long)]
    pub confidence: Option<f64>,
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
/// [`SimError`] for a bad scenario or recording (naming file and line), or a bad option.
pub fn execute(args: CrowdArgs) -> Result<(), SimError> {
    if args.horizon == 0 {
        return Err(SimError::InvalidOption {
            option: "--horizon",
            reason: "must be at least 1".into(),
        });
    }
    let invalid = |e: CrowdError| SimError::InvalidOption {
        option: "--input",
        reason: e.to_string(),
    };
    let scenario = CrowdScenario::load(&args.input).map_err(invalid)?;
    let recording = Recording::load(
        &scenario.recording.path,
        scenario.recording.step_seconds,
        scenario.recording.bounds,
    )
    .map_err(invalid)?;
    let tasks = place_episodes(&scenario, &recording, args.episodes, args.seed).map_err(invalid)?;
    let bar = indicatif::ProgressBar::new((tasks.len() * args.predictor.len()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} episodes, eta {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    let mut reports = Vec::new();
    for &kind in &args.predictor {
        let config = LoopOptions {
            predictor: Some(kind),
            horizon: Some(args.horizon),
            confidence: args.confidence,
            ..LoopOptions::default()
        }
        .config(args.seed)?;
        let episodes = run_episodes(
            &scenario,
            &recording,
            &tasks,
            &config,
            args.threads,
            &|| bar.inc(1),
        );
        let episodes = match episodes {
            Ok(e) => e,
            Err(e) => {
                bar.finish_and_clear();
                return Err(e);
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
                    &recording,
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
                let radius = scenario.recording.radius;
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
            recording.path,
            tasks.len(),
            args.seed,
            args.horizon,
            args.threads
        );
        println!("{}", CrowdReport::table_header());
        for r in &reports {
            println!("{}", r.table_row());
        }
    }
    Ok(())
}
