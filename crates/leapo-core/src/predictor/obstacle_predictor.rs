//! The LEAP-O predictor: per-axis GPs whose prior mean is a GRU trained online.

use nalgebra::{DVector, Vector2};
use serde::{Deserialize, Serialize};

use super::{
    Calibration, MeanFunction, ObservationWindow, Prediction, Predictor, PredictorError,
    PredictorSettings, calibration::MissStatistics, pending_predictions::PendingPredictions,
};
use crate::{
    gp::{GpFitReport, GpFitter, GpHyperparameters, GpPosterior, PriorMean},
    gru::OnlineGru,
};

/// Which prior mean produced the current prediction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeanSource {
    /// No displacement yet: the GP prior (zero mean, prior variance).
    Prior,
    /// A constant fitted to the data.
    Constant,
    /// The GRU's one-step predictions and rollout.
    Gru,
}

/// What the predictor's last update did, for logs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PredictorStats {
    /// The prior mean in use.
    pub mean_source: MeanSource,
    /// Displacements the GPs were fitted on.
    pub data_points: usize,
    /// Fitted hyperparameters, x then y.
    pub hyperparameters: [GpHyperparameters; 2],
    /// NLL at the fit, x then y.
    pub nll: [f64; 2],
    /// Quasi-Newton iterations of the two fits.
    pub gp_iterations: usize,
    /// The GRU's training loss after its last update (normalised units), if it has trained.
    pub gru_loss: Option<f64>,
}

#[derive(Debug, Clone)]
struct FittedModel {
    posteriors: [GpPosterior; 2],
    /// Velocity prior mean at the future step times (the GRU rollout); `None` for a constant.
    future_prior: Option<Vec<Vector2<f64>>>,
    stats: PredictorStats,
}

/// One obstacle's LEAP-O predictor (paper Algorithm 1, lines 3-9).
///
/// Every [`observe`](Predictor::observe) stores the displacement, trains the GRU (once the window
/// holds `gru_min_points`), and refits both axes' GP hyperparameters warm-started from the last
/// fit. [`predict`](Predictor::predict) evaluates the posterior at the H future step times and
/// propagates it into positions (11) with the chosen [`super::Propagation`].
#[derive(Debug, Clone)]
pub struct ObstaclePredictor {
    settings: PredictorSettings,
    window: ObservationWindow,
    /// Constant-mean GPs, x and y: the prediction until n0 and the GRU's smoothed input after.
    constant_fitters: [GpFitter; 2],
    /// GPs of the residual about the GRU's mean, x and y.
    residual_fitters: [GpFitter; 2],
    gru: OnlineGru,
    fitted: Option<FittedModel>,
    /// The calibrated prediction after the latest observation.
    current: Option<Prediction>,
    /// Past predictions and their misses (with calibration on).
    calibration: Option<(PendingPredictions, MissStatistics)>,
}

impl ObstaclePredictor {
    /// A predictor with no data.
    ///
    /// # Errors
    /// [`PredictorError`] naming the first invalid setting.
    pub fn new(settings: PredictorSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        let fitter = GpFitter::new(settings.gp)?;
        Ok(Self {
            window: ObservationWindow::new(settings.dt, settings.window),
            constant_fitters: [fitter.clone(), fitter.clone()],
            residual_fitters: [fitter.clone(), fitter],
            gru: OnlineGru::new(settings.gru.clone())?,
            fitted: None,
            current: None,
            calibration: match settings.calibration {
                Calibration::Model => None,
                Calibration::MissFloor { window } => Some((
                    PendingPredictions::new(settings.dt, settings.horizon),
                    MissStatistics::new(settings.horizon, window),
                )),
            },
            settings,
        })
    }

    /// Its settings.
    pub fn settings(&self) -> &PredictorSettings {
        &self.settings
    }

    /// The data since detection.
    pub fn window(&self) -> &ObservationWindow {
        &self.window
    }

    /// What the last update did; `None` before the first observation.
    pub fn stats(&self) -> Option<&PredictorStats> {
        self.fitted.as_ref().map(|f| &f.stats)
    }

    /// The model's prediction (before calibration) after observing `p_last` at `t_last`: the
    /// posterior at the H future step times, propagated into positions (11).
    fn model_prediction(
        &self,
        fitted: &FittedModel,
        t_last: f64,
        p_last: Vector2<f64>,
    ) -> Prediction {
        let (h, dt) = (self.settings.horizon, self.settings.dt);
        // Displacement i (i = 1..H) starts at t + (i − 1)τ.
        let step_times: Vec<f64> = (0..h).map(|i| t_last + i as f64 * dt).collect();
        let mut mean = vec![p_last; h];
        let mut variance = vec![Vector2::zeros(); h];
        for (axis, posterior) in fitted.posteriors.iter().enumerate() {
            let mut velocity_mean = posterior.mean(&step_times);
            if let Some(prior) = &fitted.future_prior {
                velocity_mean += DVector::from_iterator(h, prior.iter().map(|v| v[axis]));
            }
            let covariance = posterior.covariance(&step_times);
            let noise = posterior.hyperparameters().noise_variance;
            let (m, v) =
                self.settings
                    .propagation
                    .propagate_axis(&velocity_mean, &covariance, noise, dt);
            for i in 0..h {
                mean[i][axis] += m[i];
                variance[i][axis] = v[i];
            }
        }
        let times = (1..=h).map(|i| t_last + i as f64 * dt).collect();
        Prediction::new(times, mean, variance, &self.settings.confidence)
    }

    fn refit(&mut self) -> Result<FittedModel, PredictorError> {
        let dt = self.settings.dt;
        let displacements = self.window.displacements();
        let times = self.window.times();
        let n = displacements.len();
        let axis_targets = |axis: usize, from: usize| -> Vec<f64> {
            displacements[from..].iter().map(|d| d[axis] / dt).collect()
        };
        // The GP with the prescribed (constant) mean: the prediction until n0, and the smoother
        // whose posterior mean µ(t|D) the GRU reads afterwards (the paper's RNN input).
        let mut constant = Vec::with_capacity(2);
        for axis in 0..2 {
            let targets = axis_targets(axis, 0);
            constant.push(self.constant_fitters[axis].fit(
                times,
                &targets,
                PriorMean::FittedConstant,
            )?);
        }
        let use_gru = self.settings.mean == MeanFunction::Gru && n >= self.settings.gru_min_points;
        if !use_gru {
            let [(px, rx), (py, ry)]: [(GpPosterior, GpFitReport); 2] = constant
                .try_into()
                .map_err(|_| PredictorError::ModelUnavailable)?;
            let mean_source = if n == 0 {
                MeanSource::Prior
            } else {
                MeanSource::Constant
            };
            return Ok(FittedModel {
                stats: PredictorStats::new(mean_source, n, [&rx, &ry], None),
                posteriors: [px, py],
                future_prior: None,
            });
        }
        let smoothed_x = constant[0].0.mean(times);
        let smoothed_y = constant[1].0.mean(times);
        let smoothed: Vec<Vector2<f64>> = (0..n)
            .map(|k| Vector2::new(smoothed_x[k], smoothed_y[k]) * dt)
            .collect();
        self.gru.update(&smoothed)?;
        // One-step predictions of displacements 1..n−1: the GP's prior mean at those times; the
        // first displacement has no history to be predicted from.
        let one_step = self.gru.one_step_predictions(&smoothed)?;
        let future = self.gru.rollout(&smoothed, self.settings.horizon)?;
        let mut fit_residual = |axis: usize| -> Result<(GpPosterior, GpFitReport), PredictorError> {
            let prior: Vec<f64> = one_step.iter().map(|d| d[axis] / dt).collect();
            let targets = axis_targets(axis, 1);
            Ok(self.residual_fitters[axis].fit(&times[1..], &targets, PriorMean::Given(&prior))?)
        };
        let (px, rx) = fit_residual(0)?;
        let (py, ry) = fit_residual(1)?;
        Ok(FittedModel {
            stats: PredictorStats::new(MeanSource::Gru, n - 1, [&rx, &ry], self.gru.last_loss()),
            posteriors: [px, py],
            future_prior: Some(future.iter().map(|d| d / dt).collect()),
        })
    }
}

impl PredictorStats {
    fn new(
        mean_source: MeanSource,
        data_points: usize,
        reports: [&GpFitReport; 2],
        gru_loss: Option<f64>,
    ) -> Self {
        Self {
            mean_source,
            data_points,
            hyperparameters: [reports[0].hyperparameters, reports[1].hyperparameters],
            nll: [reports[0].nll, reports[1].nll],
            gp_iterations: reports[0].iterations + reports[1].iterations,
            gru_loss,
        }
    }
}

impl Predictor for ObstaclePredictor {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)?;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.realize(time, position, |i, miss| misses.record(i, miss));
        }
        // A failed refit leaves no stale model behind: predict() reports the failure.
        self.fitted = None;
        self.current = None;
        let fitted = self.refit()?;
        let model = self.model_prediction(&fitted, time, position);
        let prediction = match &mut self.calibration {
            None => model,
            Some((pending, misses)) => {
                let variance = misses.floor(&model.variance);
                pending.push(time, model.mean.clone());
                Prediction::new(model.times, model.mean, variance, &self.settings.confidence)
            }
        };
        self.fitted = Some(fitted);
        self.current = Some(prediction);
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        if self.window.last().is_none() {
            return Err(PredictorError::NoObservations);
        }
        self.current.clone().ok_or(PredictorError::ModelUnavailable)
    }

    fn reset(&mut self) {
        self.window.clear();
        self.constant_fitters
            .iter_mut()
            .chain(&mut self.residual_fitters)
            .for_each(GpFitter::reset);
        self.gru.reset();
        self.fitted = None;
        self.current = None;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.clear();
            misses.clear();
        }
    }

    fn n_observations(&self) -> usize {
        self.window.observations()
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }
}
