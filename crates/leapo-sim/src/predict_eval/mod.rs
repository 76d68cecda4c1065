//! Prediction evaluation: the robot follows its reference exactly (no planner), every obstacle is
//! observed from its detection on, and at every step each predictor predicts H steps ahead.

mod error;
mod report;

use std::time::Instant;

use leapo_core::predictor::Predictor;
use nalgebra::Vector2;

pub use error::PredictEvalError;
pub use report::{OBSERVATION_BAND, PredictEvalReport, UpdateBand};

use crate::{
    detection::in_range,
    predictor_config::PredictorConfig,
    scenario::{Scenario, obstacle_trajectories},
};

/// The steps at which the paper's Table I reports the RMSE.
pub const TABLE_STEPS: [usize; 5] = [10, 20, 30, 40, 50];

/// Accumulated scores of one evaluation.
#[derive(Debug, Default)]
struct Scores {
    /// RMSE per (step k) over every prediction made at step k.
    rmse_by_time: Vec<Vec<f64>>,
    inside_by_step: Vec<usize>,
    /// Σ over predictions of d_i^x + d_i^y, per horizon step.
    half_width_sum_by_step: Vec<f64>,
    predictions: usize,
    update_us: Vec<f64>,
    /// Observations the predictor held after each update, beside `update_us`.
    update_observations: Vec<usize>,
}

/// Runs `seeds` seeds (0..seeds) of `scenario` with predictors built from `config`.
///
/// # Errors
/// [`PredictEvalError`] from an invalid scenario or predictor setting, or a predictor failure.
pub fn predict_eval(
    scenario: &Scenario,
    config: &PredictorConfig,
    seeds: u64,
) -> Result<PredictEvalReport, PredictEvalError> {
    predict_eval_pooled(
        std::slice::from_ref(scenario),
        &scenario.name,
        config,
        seeds,
    )
}

/// Runs `seeds` seeds of every scenario of `scenarios` and scores them together, as one
/// scenario named `name` (a generated family: the RMSE at step k is over every scenario's
/// predictions made at step k).
///
/// # Errors
/// As [`predict_eval`]; [`PredictEvalError::InvalidOption`] for no scenarios.
pub fn predict_eval_pooled(
    scenarios: &[Scenario],
    name: &str,
    config: &PredictorConfig,
    seeds: u64,
) -> Result<PredictEvalReport, PredictEvalError> {
    if scenarios.is_empty() {
        return Err(PredictEvalError::InvalidOption {
            option: "--scenario",
            reason: "no scenarios to evaluate".into(),
        });
    }
    for scenario in scenarios {
        scenario.validate()?;
    }
    let h = config.horizon;
    let steps = scenarios.iter().map(|s| s.steps).max().unwrap_or(0);
    let mut scores = Scores {
        rmse_by_time: vec![Vec::new(); steps + 1],
        inside_by_step: vec![0; h],
        half_width_sum_by_step: vec![0.0; h],
        ..Scores::default()
    };
    for scenario in scenarios {
        for seed in 0..seeds {
            evaluate_seed(scenario, config, seed, &mut scores)?;
        }
    }
    Ok(PredictEvalReport::new(
        name,
        config,
        seeds,
        &scores.rmse_by_time,
        &scores.inside_by_step,
        &scores.half_width_sum_by_step,
        scores.predictions,
        scores.update_us,
        &scores.update_observations,
    ))
}

fn evaluate_seed(
    scenario: &Scenario,
    config: &PredictorConfig,
    seed: u64,
    scores: &mut Scores,
) -> Result<(), PredictEvalError> {
    let h = config.horizon;
    let truth = obstacle_trajectories(scenario, seed, scenario.steps + h);
    let config = PredictorConfig {
        seed,
        ..config.clone()
    };
    let mut predictors: Vec<Box<dyn Predictor>> = scenario
        .obstacles
        .iter()
        .map(|o| config.build(Some(o)))
        .collect::<Result<_, _>>()?;
    for k in 0..=scenario.steps {
        let t = k as f64 * scenario.dt;
        let robot = scenario.reference.at(t);
        for (track, predictor) in truth.iter().zip(predictors.iter_mut()) {
            // Observed within the detection range, forgotten as soon as it leaves.
            if !in_range(robot, track[k], scenario.detection_range) {
                if predictor.n_observations() > 0 {
                    predictor.reset();
                }
                continue;
            }
            let start = Instant::now();
            predictor.observe(t, track[k])?;
            let prediction = predictor.predict()?;
            scores.update_us.push(start.elapsed().as_secs_f64() * 1e6);
            scores.update_observations.push(predictor.n_observations());
            let future: &[Vector2<f64>] = &track[k + 1..=k + h];
            let squared: f64 = future
                .iter()
                .zip(prediction.mean())
                .map(|(p, m)| (p - m).norm_squared())
                .sum();
            scores.rmse_by_time[k].push((squared / h as f64).sqrt());
            for (i, p) in future.iter().enumerate() {
                if prediction.box_contains(i + 1, p) == Some(true) {
                    scores.inside_by_step[i] += 1;
                }
            }
            for (sum, d) in scores
                .half_width_sum_by_step
                .iter_mut()
                .zip(prediction.half_widths())
            {
                *sum += d.x + d.y;
            }
            scores.predictions += 1;
        }
    }
    Ok(())
}
