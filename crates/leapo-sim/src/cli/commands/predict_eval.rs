//! `leapo-sim predict-eval`: prediction accuracy and calibration with the robot on its
//! reference.

use leapo_core::{
    chance::ConfidenceSchedule,
    predictor::{Calibration, Propagation},
};
use leapo_sim::{
    PredictorConfig, PredictorKind, predict_eval::predict_eval_pooled, scenario::Scenario,
};

use crate::cli::CliError;

use crate::cli::{
    args::ByName,
    commands::scenario::FamilyArgs,
    printing::{print_json, print_predict_eval},
};

#[derive(clap::Args)]
pub struct PredictEvalArgs {
    /// A built-in scenario (circle, sine, two), a scenario TOML file, or a directory of them
    /// (scored together, as one). Ignored with `--family`.
    #[arg(long, default_value = "circle")]
    scenario: String,
    #[command(flatten)]
    family: FamilyArgs,
    /// The predictor.
    #[arg(long, value_parser = ByName::<PredictorKind>::new(), default_value = "lds")]
    predictor: PredictorKind,
    /// Variance propagation.
    #[arg(long, value_parser = ByName::<Propagation>::new(), default_value = "joint")]
    propagation: Propagation,
    /// Number of seeds (0..N).
    #[arg(long, default_value_t = 50)]
    seeds: u64,
    /// Box calibration of the GP-based predictors and the coordinated-turn filter: `miss_ratio`
    /// (the model variance scaled by the predictor's own recent misses where they exceed it;
    /// the default), `miss_floor` (floored by them) or `model` (Prop. 5.1 alone).
    #[arg(long, value_parser = ByName::<Calibration>::new(), default_value = "miss_ratio")]
    calibration: Calibration,
    /// Confidence γ of the boxes, in (0, 1).
    #[arg(long, default_value_t = 0.95)]
    confidence: f64,
    /// Horizon H in steps.
    #[arg(long, default_value_t = 8)]
    horizon: usize,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn execute(args: PredictEvalArgs) -> Result<(), CliError> {
    if args.seeds == 0 {
        return Err(CliError::InvalidOption {
            option: "--seeds",
            reason: "must be at least 1".into(),
        });
    }
    let mut scenarios = args.family.scenarios()?;
    let name = match args.family.family {
        Some(family) => format!(
            "{}:{}:{}",
            leapo_sim::settings_loader::variant_name(&family),
            args.family.count,
            args.family.family_seed
        ),
        None => {
            scenarios = Scenario::load_all(&args.scenario)?;
            match scenarios.as_slice() {
                [one] => one.name.clone(),
                _ => args.scenario.clone(),
            }
        }
    };
    let dt = scenarios[0].dt;
    if let Some(other) = scenarios.iter().find(|s| s.dt != dt) {
        return Err(CliError::InvalidOption {
            option: "--scenario",
            reason: format!(
                "scenarios of one evaluation share dt: {} has {}, not {dt}",
                other.name, other.dt
            ),
        });
    }
    let config = PredictorConfig {
        kind: args.predictor,
        horizon: args.horizon,
        dt,
        propagation: args.propagation,
        confidence: ConfidenceSchedule::Constant(args.confidence),
        calibration: args.calibration,
        seed: 0,
    };
    let report = predict_eval_pooled(&scenarios, &name, &config, args.seeds)?;
    if args.json {
        print_json(&report);
    } else {
        print_predict_eval(&report);
    }
    Ok(())
}
