//! The `leapo-sim` command line.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{Calibration, Propagation},
};
use leapo_sim::{
    PredictorConfig, PredictorKind, SimError,
    predict_eval::{PredictEvalReport, TABLE_STEPS, predict_eval},
    scenario::Scenario,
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
enum PropagationArg {
    Independent,
    Joint,
}

#[derive(Clone, Copy, ValueEnum)]
enum CalibrationArg {
    /// Boxes from the model variance alone (Prop. 5.1).
    Model,
    /// Variance floored by the predictor's own recent misses (the default).
    MissFloor,
}

#[derive(Subcommand)]
enum Command {
    /// Prediction accuracy and calibration with the robot on its reference (no planner).
    PredictEval {
        /// A built-in scenario (circle, sine, two) or a scenario TOML file.
        #[arg(long, default_value = "circle")]
        scenario: String,
        /// The predictor.
        #[arg(long, value_enum, default_value = "gru")]
        predictor: PredictorKind,
        /// Variance propagation.
        #[arg(long, value_enum, default_value = "joint")]
        propagation: PropagationArg,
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

fn run(cli: Cli) -> Result<(), SimError> {
    match cli.command {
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
                propagation: match propagation {
                    PropagationArg::Independent => Propagation::Independent,
                    PropagationArg::Joint => Propagation::Joint,
                },
                confidence: ConfidenceSchedule::Constant(confidence),
                calibration: match calibration {
                    CalibrationArg::Model => Calibration::Model,
                    CalibrationArg::MissFloor => Calibration::default(),
                },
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
