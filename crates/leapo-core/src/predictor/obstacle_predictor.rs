//! The LEAP-O predictor: per-axis GPs whose prior mean is a GRU trained online.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::{
    ConstantMean, MeanFunction, ObservationWindow, Prediction, Predictor, PredictorError,
    PredictorSettings,
    calibration::{MissStatistics, calibrate_and_keep},
    dynamics_average::DynamicsAverage,
    model_average::ModelAverage,
    pending_predictions::PendingPredictions,
};
use crate::{
    gp::{GpFitReport, GpFitter, GpHyperparameters, PriorMean},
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
    /// The learned linear dynamics' filter and rollout.
    LinearDynamics,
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

/// Which model holds the current posterior.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FittedMean {
    /// The constant-mean GPs.
    Constant,
    /// The residual GPs about the GRU's mean, whose rollout is [`Workspace::future_velocity`].
    GruResidual,
    /// The linear dynamics' filter.
    Dynamics,
}

#[derive(Debug, Clone, Copy)]
struct FittedModel {
    mean: FittedMean,
    stats: PredictorStats,
}

/// Buffers of one update, kept between updates so that the steady state allocates nothing.
#[derive(Debug, Clone, Default)]
struct Workspace {
    targets: Vec<f64>,
    prior: Vec<f64>,
    smoothed_axis: Vec<f64>,
    /// GP-smoothed displacements, the GRU's input.
    smoothed: Vec<Vector2<f64>>,
    /// The observed velocities, the linear dynamics' input.
    velocities: Vec<Vector2<f64>>,
    /// The learned mean's one-step predictions as velocities: the residual GPs' prior mean.
    one_step: Vec<Vector2<f64>>,
    /// The learned mean's rollout as velocities: the prior mean at the future step times.
    future_velocity: Vec<Vector2<f64>>,
    /// The linear dynamics' covariance of the future velocities, per axis (H × H).
    future_covariance: [Vec<f64>; 2],
    step_times: Vec<f64>,
    velocity_mean: Vec<f64>,
    covariance: Vec<f64>,
    whitened: Vec<f64>,
}

/// One obstacle's LEAP-O predictor (paper Algorithm 1, lines 3-9).
///
/// Every [`observe`](Predictor::observe) stores the displacement, trains the GRU (once the window
/// holds `gru_min_points`), and refits both axes' GP hyperparameters warm-started from the last
/// fit. [`predict`](Predictor::predict) evaluates the posterior at the H future step times and
/// propagates it into positions (11) with the chosen [`super::Propagation`].
#[derive(Debug, Clone)]
///
/// ```
/// use leapo_core::predictor::{ObstaclePredictor, Predictor, PredictorError, PredictorSettings};
/// use nalgebra::Vector2;
///
/// let mut predictor = ObstaclePredictor::new(PredictorSettings::default())?;
/// assert!(matches!(predictor.predict(), Err(PredictorError::NoObservations)));
/// for k in 0..20 {
///     let t = k as f64 * 0.1;
///     predictor.observe(t, Vector2::new(3.0 * t, 1.0))?;
/// }
/// let prediction = predictor.predict()?;
/// assert_eq!(prediction.len(), 8);
/// // Ahead of the last position (x = 5.7), along the motion.
/// assert!(prediction.mean()[7].x > 5.7);
/// predictor.reset();
/// assert_eq!(predictor.n_observations(), 0);
/// # Ok::<(), PredictorError>(())
/// ```
pub struct ObstaclePredictor {
    settings: PredictorSettings,
    window: ObservationWindow,
    /// Constant-mean GPs, x and y: the prediction until n0 and the GRU's smoothed input after.
    constant_fitters: [GpFitter; 2],
    /// GPs of the residual about the GRU's mean, x and y.
    residual_fitters: [GpFitter; 2],
    gru: OnlineGru,
    dynamics: DynamicsAverage,
    workspace: Workspace,
    fitted: Option<FittedModel>,
    /// The calibrated prediction after the latest observation.
    current: Option<Prediction>,
    /// Past predictions and their misses (with calibration on).
    calibration: Option<(PendingPredictions, MissStatistics)>,
    /// The constant-mean GP (model 0) against the linear dynamics (model 1).
    average: ModelAverage,
    /// The constant-mean GP's prediction while the linear dynamics' is the other model.
    constant_prediction: Prediction,
    /// The model's variance of the latest prediction before calibration, kept with it so that
    /// its misses can be normalised.
    claimed: Vec<Vector2<f64>>,
}

impl ObstaclePredictor {
    /// A predictor with no data.
    ///
    /// # Errors
    /// [`PredictorError`] naming the first invalid setting.
    pub fn new(settings: PredictorSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        let fitter = GpFitter::new(settings.gp)?;
        // The residual about a learned mean is much smaller than the velocity the prior's σ_f²
        // describes: its signal variance is left to the data (measured: sine RMSE 0.75 -> 0.73
        // m, circle and two unchanged, 20 seeds).
        let mut residual_settings = settings.gp;
        if let Some(prior) = &mut residual_settings.prior {
            prior.log_std.signal_variance = f64::INFINITY;
        }
        let residual = GpFitter::new(residual_settings)?;
        Ok(Self {
            window: ObservationWindow::new(settings.dt, settings.window),
            constant_fitters: [fitter.clone(), fitter],
            residual_fitters: [residual.clone(), residual],
            gru: OnlineGru::new(settings.gru.clone())?,
            dynamics: DynamicsAverage::new(
                &settings.linear_dynamics,
                settings.dt,
                settings.horizon,
                settings.model_window,
            )?,
            workspace: Workspace::default(),
            fitted: None,
            current: None,
            calibration: settings.calibration.window().map(|window| {
                (
                    PendingPredictions::new(settings.dt, settings.horizon),
                    MissStatistics::new(settings.horizon, window),
                )
            }),
            average: ModelAverage::new(2, settings.dt, settings.horizon, settings.model_window),
            constant_prediction: Prediction::empty(),
            claimed: Vec::new(),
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

    /// The model's prediction (before calibration) after observing `p_last` at `t_last`, into
    /// `out`: the posterior at the H future step times, propagated into positions (11).
    fn model_prediction(
        &mut self,
        fitted: &FittedModel,
        t_last: f64,
        p_last: Vector2<f64>,
        out: &mut Prediction,
    ) {
        let (h, dt) = (self.settings.horizon, self.settings.dt);
        let ws = &mut self.workspace;
        // Displacement i (i = 1..H) starts at t + (i − 1)τ.
        ws.step_times.clear();
        ws.step_times.extend((0..h).map(|i| t_last + i as f64 * dt));
        out.times.clear();
        out.times.extend((1..=h).map(|i| t_last + i as f64 * dt));
        out.mean.clear();
        out.mean.resize(h, p_last);
        out.variance.clear();
        out.variance.resize(h, Vector2::zeros());
        if fitted.mean == FittedMean::Dynamics {
            self.dynamics.predict_into(
                t_last,
                p_last,
                h,
                &mut ws.future_velocity,
                &mut ws.future_covariance,
            );
            let noise = self.dynamics.observation_noise();
            for axis in 0..2 {
                ws.velocity_mean.clear();
                ws.velocity_mean
                    .extend(ws.future_velocity.iter().map(|v| v[axis]));
                self.settings.propagation.propagate_axis_with(
                    &ws.velocity_mean,
                    &ws.future_covariance[axis],
                    noise,
                    dt,
                    |i, m, v| {
                        out.mean[i][axis] += m;
                        out.variance[i][axis] = v;
                    },
                );
            }
            return;
        }
        let learned = fitted.mean == FittedMean::GruResidual;
        let fitters = if learned {
            &self.residual_fitters
        } else {
            &self.constant_fitters
        };
        for (axis, fitter) in fitters.iter().enumerate() {
            let posterior = fitter.posterior();
            ws.velocity_mean.resize(h, 0.0);
            posterior.mean_into(&ws.step_times, &mut ws.velocity_mean);
            if learned {
                for (m, prior) in ws.velocity_mean.iter_mut().zip(&ws.future_velocity) {
                    *m += prior[axis];
                }
            }
            ws.covariance.resize(h * h, 0.0);
            posterior.covariance_into(&ws.step_times, &mut ws.whitened, &mut ws.covariance);
            let noise = posterior.hyperparameters().noise_variance;
            self.settings.propagation.propagate_axis_with(
                &ws.velocity_mean,
                &ws.covariance,
                noise,
                dt,
                |i, m, v| {
                    out.mean[i][axis] += m;
                    out.variance[i][axis] = v;
                },
            );
        }
    }

    /// Mixes the linear dynamics' `prediction` with the constant-mean GP's, weighted by their
    /// recent misses ([`ModelAverage`]): the moments of the mixture.
    fn average_with_constant(
        &mut self,
        fitted: &FittedModel,
        t_last: f64,
        p_last: Vector2<f64>,
        prediction: &mut Prediction,
    ) {
        let mut constant = std::mem::replace(&mut self.constant_prediction, Prediction::empty());
        let constant_model = FittedModel {
            mean: FittedMean::Constant,
            ..*fitted
        };
        self.model_prediction(&constant_model, t_last, p_last, &mut constant);
        self.average.push(0, t_last, &constant.mean);
        self.average.push(1, t_last, &prediction.mean);
        let weights = self.average.weights();
        let (w_constant, w_dynamics) = (weights[0], weights[1]);
        for (i, (m, v)) in prediction
            .mean
            .iter_mut()
            .zip(prediction.variance.iter_mut())
            .enumerate()
        {
            let (mc, vc) = (constant.mean[i], constant.variance[i]);
            let mixed = *m * w_dynamics + mc * w_constant;
            let spread = |a: Vector2<f64>| (a - mixed).component_mul(&(a - mixed));
            *v = (*v + spread(*m)) * w_dynamics + (vc + spread(mc)) * w_constant;
            *m = mixed;
        }
        self.constant_prediction = constant;
    }

    fn refit(&mut self) -> Result<FittedModel, PredictorError> {
        let dt = self.settings.dt;
        let displacements = self.window.displacements();
        let times = self.window.times();
        let n = displacements.len();
        let ws = &mut self.workspace;
        let axis_targets = |targets: &mut Vec<f64>, axis: usize, from: usize| {
            targets.clear();
            targets.extend(displacements[from..].iter().map(|d| d[axis] / dt));
        };
        // The GP with the prescribed (constant) mean: the prediction until n0, and the smoother
        // whose posterior mean µ(t|D) the GRU reads afterwards (the paper's RNN input).
        let mut reports = [None; 2];
        for (axis, fitter) in self.constant_fitters.iter_mut().enumerate() {
            axis_targets(&mut ws.targets, axis, 0);
            let prior_mean = match self.settings.constant_mean {
                ConstantMean::Zero => {
                    ws.prior.clear();
                    ws.prior.resize(n, 0.0);
                    PriorMean::Given(&ws.prior)
                }
                ConstantMean::Fitted => PriorMean::FittedConstant,
            };
            reports[axis] = Some(fitter.fit_in_place(times, &ws.targets, prior_mean)?);
        }
        let use_learned =
            self.settings.mean != MeanFunction::Constant && n >= self.settings.gru_min_points;
        if !use_learned {
            let [Some(rx), Some(ry)] = reports else {
                return Err(PredictorError::ModelUnavailable);
            };
            let mean_source = if n == 0 {
                MeanSource::Prior
            } else {
                MeanSource::Constant
            };
            return Ok(FittedModel {
                mean: FittedMean::Constant,
                stats: PredictorStats::new(mean_source, n, [&rx, &ry], None),
            });
        }
        if self.settings.mean == MeanFunction::LinearDynamics {
            let [Some(rx), Some(ry)] = reports else {
                return Err(PredictorError::ModelUnavailable);
            };
            // The raw velocities: the dynamics' filter separates the noise itself, with the
            // noise variance the constant-mean GPs fitted.
            ws.velocities.clear();
            ws.velocities.extend(displacements.iter().map(|d| d / dt));
            let noise =
                0.5 * (rx.hyperparameters.noise_variance + ry.hyperparameters.noise_variance);
            // A filter that could not run (only non-finite moments cause it) leaves the
            // constant-mean GP's prediction, which stands on its own.
            if !self.dynamics.fit(&ws.velocities, noise)? {
                return Ok(FittedModel {
                    mean: FittedMean::Constant,
                    stats: PredictorStats::new(MeanSource::Constant, n, [&rx, &ry], None),
                });
            }
            return Ok(FittedModel {
                mean: FittedMean::Dynamics,
                stats: PredictorStats::new(MeanSource::LinearDynamics, n, [&rx, &ry], None),
            });
        }
        ws.smoothed.clear();
        ws.smoothed.resize(n, Vector2::zeros());
        for (axis, fitter) in self.constant_fitters.iter().enumerate() {
            ws.smoothed_axis.resize(n, 0.0);
            fitter
                .posterior()
                .mean_at_training_times_into(&mut ws.smoothed_axis);
            for (z, v) in ws.smoothed.iter_mut().zip(&ws.smoothed_axis) {
                z[axis] = v * dt;
            }
        }
        self.gru.update(&ws.smoothed)?;
        // One-step predictions of displacements 1..n−1: the GP's prior mean at those
        // times; the first displacement has no history to be predicted from.
        self.gru.predict_into(
            &ws.smoothed,
            self.settings.horizon,
            &mut ws.one_step,
            &mut ws.future_velocity,
        )?;
        for v in ws.one_step.iter_mut().chain(&mut ws.future_velocity) {
            *v /= dt;
        }
        for (axis, fitter) in self.residual_fitters.iter_mut().enumerate() {
            ws.prior.clear();
            ws.prior.extend(ws.one_step.iter().map(|v| v[axis]));
            axis_targets(&mut ws.targets, axis, 1);
            reports[axis] =
                Some(fitter.fit_in_place(&times[1..], &ws.targets, PriorMean::Given(&ws.prior))?);
        }
        let [Some(rx), Some(ry)] = reports else {
            return Err(PredictorError::ModelUnavailable);
        };
        Ok(FittedModel {
            mean: FittedMean::GruResidual,
            stats: PredictorStats::new(MeanSource::Gru, n - 1, [&rx, &ry], self.gru.last_loss()),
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
            pending.realize(time, position, |i, miss, claimed| {
                misses.record(i, miss, claimed);
            });
        }
        self.average.realize(time, position);
        self.dynamics.realize(time, position);
        // A failed refit leaves no stale model behind: predict() reports the failure. The last
        // prediction's buffers are reused for the new one.
        self.fitted = None;
        let mut prediction = self.current.take().unwrap_or_else(Prediction::empty);
        let fitted = self.refit()?;
        self.model_prediction(&fitted, time, position, &mut prediction);
        if fitted.mean == FittedMean::Dynamics {
            self.average_with_constant(&fitted, time, position, &mut prediction);
        }
        // A degenerate fit must not hand out NaN (nor feed it to the calibration): no model
        // until the next good observation.
        calibrate_and_keep(
            &mut self.calibration,
            &self.settings.calibration,
            &self.settings.confidence,
            time,
            &mut prediction,
            &mut self.claimed,
        )?;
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
        self.dynamics.reset();
        self.fitted = None;
        self.current = None;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.clear();
            misses.clear();
        }
        self.average.clear();
    }

    fn n_observations(&self) -> usize {
        self.window.observations()
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }

    fn model_stats(&self) -> Option<PredictorStats> {
        self.stats().copied()
    }
}
