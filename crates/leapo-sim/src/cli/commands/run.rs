//! `leapo-sim run`: one closed-loop run, its log, picture and summary.

use std::{
    path::{Path, PathBuf},
    time::Instant,
};

#[cfg(feature = "live")]
use leapo_sim::mcap_log::{LiveSettings, LiveView};
use leapo_sim::{
    closed_loop::{StepRecord, run_closed_loop_observed},
    mcap_log::{LogError, LogMessage, step_messages, write_run_file},
    plot::{ScenarioPlotOptions, write_scenario_svg},
    scenario::Scenario,
};

use crate::cli::CliError;

use crate::cli::{
    args::LoopArgs,
    printing::{ms, print_json, print_log, print_run},
};

#[derive(clap::Args)]
pub struct RunArgs {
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
    /// Serve the run live to the Foxglove app (WebSocket on 127.0.0.1) while it is computed,
    /// paced at its simulated time; the loop starts when a client subscribes, and the server
    /// stops when the run ends.
    #[arg(long)]
    live: bool,
    /// Port of the live view (0: any free port; the one used is printed).
    #[arg(long, default_value_t = 8765, requires = "live")]
    port: u16,
    /// Simulated seconds per wall-clock second of the live view.
    #[arg(long, default_value_t = 1.0, requires = "live")]
    speed: f64,
}

pub fn execute(args: RunArgs) -> Result<(), CliError> {
    let scenario = Scenario::load(args.config.as_deref().unwrap_or(&args.scenario))?;
    let loop_config = args.options.config(args.seed)?;
    let shape = loop_config.settings.planner.shape;
    // With --json, stdout is the JSON alone; what the live view says goes to stderr.
    let say = |line: String| {
        if args.json {
            eprintln!("{line}");
        } else {
            println!("{line}");
        }
    };
    let mut live = if args.live {
        Some(start_live(args.port, args.speed, &say)?)
    } else {
        None
    };
    // The live view publishes each step's log messages as soon as the loop has made it.
    let reference_path = [
        scenario.reference.at(0.0),
        scenario.reference.at(scenario.steps as f64 * scenario.dt),
    ];
    let mut live_error = None;
    let mut messages = Vec::new();
    let mut on_step = |step: &StepRecord| {
        if let (Some(view), None) = (&mut live, &live_error) {
            messages.clear();
            step_messages(
                step,
                loop_config.predictor().name(),
                &reference_path,
                &shape,
                &mut messages,
            );
            live_error = publish_live(view, &messages).err();
        }
    };
    let start = Instant::now();
    let run = run_closed_loop_observed(&scenario, &loop_config, &mut on_step)?;
    let run_time = start.elapsed();
    if let Some(e) = live_error {
        return Err(e.into());
    }
    if let Some(view) = live {
        finish_live(view, args.speed, &say);
    }
    let out = |ext: &str| Path::new("out").join(format!("{}.{ext}", scenario.name));
    let log = if args.no_mcap {
        None
    } else {
        let path = args.mcap.unwrap_or_else(|| out("mcap"));
        Some((write_run_file(&path, &run, &shape)?, path))
    };
    let picture = if args.no_plot {
        None
    } else {
        let path = args.plot.unwrap_or_else(|| out("svg"));
        let start = Instant::now();
        let options = ScenarioPlotOptions {
            shape,
            ..ScenarioPlotOptions::default()
        };
        write_scenario_svg(&path, &run, &options)?;
        Some((path, start.elapsed()))
    };
    if let Some(path) = args.record {
        let text = serde_json::to_string(&run).expect("run record serialises");
        std::fs::write(&path, text).map_err(|e| CliError::InvalidOption {
            option: "--record",
            reason: format!("cannot write {path}: {e}"),
        })?;
    }
    if args.json {
        print_json(&run.metrics);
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
    Ok(())
}

/// `run --live`: the Foxglove WebSocket server, started before the loop and waiting for a
/// client to subscribe.
#[cfg(feature = "live")]
type Live = LiveView;

/// Without the `live` feature there is no live view.
#[cfg(not(feature = "live"))]
enum Live {}

#[cfg(feature = "live")]
fn start_live(port: u16, speed: f64, say: &dyn Fn(String)) -> Result<Live, CliError> {
    Ok(LiveView::start(&LiveSettings { port, speed }, |port| {
        say(format!(
            "  live: ws://127.0.0.1:{port} (Foxglove: Open connection, Foxglove WebSocket); \
             waiting for a client to subscribe"
        ));
    })?)
}

#[cfg(feature = "live")]
fn publish_live(view: &mut Live, messages: &[LogMessage]) -> Result<(), LogError> {
    view.publish(messages)
}

#[cfg(feature = "live")]
fn finish_live(view: Live, speed: f64, say: &dyn Fn(String)) {
    let summary = view.finish();
    say(format!(
        "  live: {} messages in {:.1} s at {speed}x, server stopped",
        summary.messages,
        summary.playback_time.as_secs_f64()
    ));
}

#[cfg(not(feature = "live"))]
fn start_live(_: u16, _: f64, _: &dyn Fn(String)) -> Result<Live, CliError> {
    Err(CliError::InvalidOption {
        option: "--live",
        reason: "this leapo-sim was built without the `live` feature".into(),
    })
}

#[cfg(not(feature = "live"))]
fn publish_live(view: &mut Live, _: &[LogMessage]) -> Result<(), LogError> {
    match *view {}
}

#[cfg(not(feature = "live"))]
fn finish_live(view: Live, _: f64, _: &dyn Fn(String)) {
    match view {}
}
