//! `leapo-sim batch`: many seeds of several scenarios in closed loop, with a progress bar.

use std::{path::PathBuf, sync::Mutex};

use leapo_sim::{
    batch::run_batch_observed,
    closed_loop::RunRecord,
    plot::{BatchPlotData, write_batch_plots},
    scenario::Scenario,
};

use crate::cli::CliError;

use crate::cli::{
    args::LoopArgs,
    commands::scenario::FamilyArgs,
    printing::{print_batch, print_json},
};

#[derive(clap::Args)]
pub struct BatchArgs {
    /// Comma-separated scenarios: built-in names, TOML files or directories of them. Ignored
    /// with `--family`.
    #[arg(long, value_delimiter = ',', default_value = "circle,sine,two")]
    scenario: Vec<String>,
    #[command(flatten)]
    family: FamilyArgs,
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
}

pub fn execute(args: BatchArgs) -> Result<(), CliError> {
    let mut scenarios = args.family.scenarios()?;
    if scenarios.is_empty() {
        for s in &args.scenario {
            scenarios.extend(Scenario::load_all(s)?);
        }
    }
    let bar = indicatif::ProgressBar::new(args.seeds * scenarios.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} runs, eta {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    let loop_config = args.options.config(0)?;
    let plot_data = Mutex::new(BatchPlotData::new(
        loop_config.predictor().name(),
        loop_config.confidence().at(1, loop_config.horizon()),
    ));
    let collect = |record: &RunRecord| {
        if args.plots.is_some() {
            plot_data
                .lock()
                .expect("no worker panics holding the lock")
                .add_run(record);
        }
    };
    let report = run_batch_observed(
        &scenarios,
        &loop_config,
        args.seeds,
        args.threads,
        &|| bar.inc(1),
        &collect,
    );
    bar.finish_and_clear();
    let report = report?;
    let written = match &args.plots {
        Some(dir) => {
            let data = plot_data.into_inner().expect("workers finished");
            write_batch_plots(dir, &data)?
        }
        None => Vec::new(),
    };
    if args.json {
        print_json(&report);
    } else {
        print_batch(&report);
        for path in &written {
            println!("  plot: {}", path.display());
        }
    }
    Ok(())
}
