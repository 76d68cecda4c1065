//! The LEAP-O predictor: per-axis GPs whose prior mean is a GRU trained online.

use nalgebra::{DVector, Vector2};
use serde::{Deserialize, Serialize};

use super::{
    MeanFunction, ObservationWindow, Prediction, Predictor, PredictorError, PredictorSettings,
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
    fitters: [GpFitter; 2],
    gru: OnlineGru,
    fitted: Option<FittedModel>,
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
            fitters: [fitter.clone(), fitter],
            gru: OnlineGru::new(settings.gru.clone())?,
            fitted: None,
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

    fn refit(&mut self) -> Result<FittedModel, PredictorError> {
        let dt = self.settings.dt;
        let displacements = self.window.displacements();
        let times = self.window.times();
        let n = displacements.len();
        let use_gru = self.settings.mean == MeanFunction::Gru && n >= self.settings.gru_min_points;
        let mut gru_loss = None;
        // With the GRU, the first displacement has no history to be predicted from, so the GP
        // is fitted to the residuals of the others.
        let (first, prior, future_prior) = if use_gru {
            self.gru.update(displacements)?;
            gru_loss = self.gru.last_loss();
            let one_step = self.gru.one_step_predictions(displacements)?;
            let future = self.gru.rollout(displacements, self.settings.horizon)?;
            (
                1,
                Some(one_step),
                Some(future.iter().map(|d| d / dt).collect()),
            )
        } else {
            (0, None, None)
        };
        let train_times = &times[first..];
        let mut fit_axis = |axis: usize| -> Result<(GpPosterior, GpFitReport), PredictorError> {
            let targets: Vec<f64> = displacements[first..]
                .iter()
                .map(|d| d[axis] / dt)
                .collect();
            let prior_values: Option<Vec<f64>> = prior
                .as_ref()
                .map(|p: &Vec<Vector2<f64>>| p.iter().map(|d| d[axis] / dt).collect());
            let prior_mean = match &prior_values {
                Some(values) => PriorMean::Given(values),
                None => PriorMean::FittedConstant,
            };
            Ok(self.fitters[axis].fit(train_times, &targets, prior_mean)?)
        };
        let (px, rx) = fit_axis(0)?;
        let (py, ry) = fit_axis(1)?;
        let mean_source = match (use_gru, n) {
            (true, _) => MeanSource::Gru,
            (false, 0) => MeanSource::Prior,
            (false, _) => MeanSource::Constant,
        };
        Ok(FittedModel {
            posteriors: [px, py],
            future_prior,
            stats: PredictorStats {
                mean_source,
                data_points: train_times.len(),
                hyperparameters: [rx.hyperparameters, ry.hyperparameters],
                nll: [rx.nll, ry.nll],
                gp_iterations: rx.iterations + ry.iterations,
                gru_loss,
            },
        })
    }
}

impl Predictor for ObstaclePredictor {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        self.window.push(time, position)?;
        // A failed refit leaves no stale model behind: predict() reports the failure.
        self.fitted = None;
        self.fitted = Some(self.refit()?);
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        let (t_last, p_last) = self.window.last().ok_or(PredictorError::NoObservations)?;
        let fitted = self
            .fitted
            .as_ref()
            .ok_or(PredictorError::ModelUnavailable)?;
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
        Ok(Prediction::new(
            times,
            mean,
            variance,
            &self.settings.confidence,
        ))
    }

    fn reset(&mut self) {
        self.window.clear();
        self.fitters.iter_mut().for_each(GpFitter::reset);
        self.gru.reset();
        self.fitted = None;
    }

    fn n_observations(&self) -> usize {
        self.window.observations()
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }
}
