//! Coordinated-turn extended Kalman filter: the tracking engineer's baseline.

use nalgebra::{Matrix2, Matrix3, Matrix5, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use super::observation_window::check_observation;
use super::{
    Calibration, Prediction, Predictor, PredictorError, calibration::MissStatistics,
    pending_predictions::PendingPredictions,
};
use crate::{InvalidSetting, chance::ConfidenceSchedule};

/// Settings of [`CoordinatedTurnPredictor`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CoordinatedTurnSettings {
    /// Horizon H. Default 8. Not a settings-file field: whoever builds the
    /// predictor sets it (a navigator from its planner's H).
    #[serde(skip)]
    pub horizon: usize,
    /// Step τ between predicted positions, seconds. Default 0.1. Not a settings-file field, as `horizon`.
    #[serde(skip)]
    pub dt: f64,
    /// Variance of the observed velocity (displacement over the elapsed time) about the
    /// filter's, per axis, (m/s)². Default 1 (the scenarios' velocity noise).
    pub velocity_noise: f64,
    /// Random-walk variance of each velocity component per second, (m/s)²/s. Default 0.1.
    pub velocity_diffusion: f64,
    /// Random-walk variance of the turn rate per second, (rad/s)²/s. Default 1e-3.
    pub turn_rate_diffusion: f64,
    /// Standard deviation of the turn rate before the data say anything, rad/s. Default 0.5
    /// (a turn of about 30°/s either way).
    pub initial_turn_rate_std: f64,
    /// How the boxes are sized from the filter's variance. Default [`Calibration::default`].
    pub calibration: Calibration,
    /// γ_i for the boxes. Default constant 0.95.
    pub confidence: ConfidenceSchedule,
}

impl Default for CoordinatedTurnSettings {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            velocity_noise: 1.0,
            velocity_diffusion: 0.1,
            turn_rate_diffusion: 1e-3,
            initial_turn_rate_std: 0.5,
            calibration: Calibration::default(),
            confidence: ConfidenceSchedule::default(),
        }
    }
}

impl CoordinatedTurnSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] or [`PredictorError::Chance`] naming the bad field.
    pub fn validate(&self) -> Result<(), PredictorError> {
        let bad = |field, value: &dyn std::fmt::Display, reason: &str| {
            Err(InvalidSetting::new(field, value, reason).into())
        };
        if self.horizon == 0 {
            return bad("horizon", &self.horizon, "must be at least 1 step");
        }
        for (field, v) in [
            ("dt", self.dt),
            ("velocity_noise", self.velocity_noise),
            ("initial_turn_rate_std", self.initial_turn_rate_std),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(field, &v, "must be finite and > 0");
            }
        }
        for (field, v) in [
            ("velocity_diffusion", self.velocity_diffusion),
            ("turn_rate_diffusion", self.turn_rate_diffusion),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, &v, "must be finite and >= 0");
            }
        }
        if let Some(window) = self.calibration.window()
            && window < 5
        {
            return bad("calibration.window", &window, "must keep at least 5 misses");
        }
        self.confidence.validate()?;
        Ok(())
    }
}

/// State (v_x, v_y, ω) of the filter and its covariance.
#[derive(Debug, Clone, Copy)]
struct TurnState {
    state: Vector3<f64>,
    covariance: Matrix3<f64>,
}

/// An EKF on (v_x, v_y, ω) with the coordinated-turn model v(t + τ) = R(ωτ) v(t), ω constant
/// up to a random walk, measuring the velocity as displacement over elapsed time; the positions
/// are observed exactly, so the prediction is the latest position plus the rolled-out
/// velocities. It knows that vehicles turn at a steady rate: a baseline for LEAP-O, not a
/// model-free predictor. The variance is the EKF's, propagated with the position over the
/// horizon, calibrated by the predictor's own misses as its [`Calibration`] says.
#[derive(Debug, Clone)]
pub struct CoordinatedTurnPredictor {
    settings: CoordinatedTurnSettings,
    last: Option<(f64, Vector2<f64>)>,
    observations: usize,
    filter: Option<TurnState>,
    calibration: Option<(PendingPredictions, MissStatistics)>,
    current: Option<Prediction>,
    /// The model's variance of the latest prediction before calibration.
    claimed: Vec<Vector2<f64>>,
}

impl CoordinatedTurnPredictor {
    /// A predictor with no data.
    ///
    /// # Errors
    /// As [`CoordinatedTurnSettings::validate`].
    pub fn new(settings: CoordinatedTurnSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        Ok(Self {
            last: None,
            observations: 0,
            filter: None,
            calibration: settings.calibration.window().map(|window| {
                (
                    PendingPredictions::new(settings.dt, settings.horizon),
                    MissStatistics::new(settings.horizon, window),
                )
            }),
            current: None,
            claimed: Vec::new(),
            settings,
        })
    }

    /// Its settings.
    pub fn settings(&self) -> &CoordinatedTurnSettings {
        &self.settings
    }

    /// The filter's turn-rate estimate ω, rad/s (`None` before two observations).
    pub fn turn_rate(&self) -> Option<f64> {
        self.filter.map(|f| f.state.z)
    }

    fn process_noise(&self, tau: f64) -> Matrix3<f64> {
        let s = &self.settings;
        Matrix3::from_diagonal(&Vector3::new(
            s.velocity_diffusion * tau,
            s.velocity_diffusion * tau,
            s.turn_rate_diffusion * tau,
        ))
    }

    /// The filter after a step of `tau` without a measurement.
    fn time_update(&self, f: TurnState, tau: f64) -> TurnState {
        let (state, jacobian) = turn(&f.state, tau);
        TurnState {
            state,
            covariance: jacobian * f.covariance * jacobian.transpose() + self.process_noise(tau),
        }
    }

    fn measurement_update(&mut self, velocity: Vector2<f64>, tau: f64) {
        let r = self.settings.velocity_noise;
        let s0 = self.settings.initial_turn_rate_std;
        let Some(f) = self.filter else {
            self.filter = Some(TurnState {
                state: Vector3::new(velocity.x, velocity.y, 0.0),
                covariance: Matrix3::from_diagonal(&Vector3::new(r, r, s0 * s0)),
            });
            return;
        };
        if self.observations == 3 {
            // The second velocity (third position). Two-point start: the turn between the first two velocities, shrunk towards 0 by
            // its noise (its variance is about 2r / (τ |v|)²). Filtering from ω = 0 instead
            // would take the first turn for noise in the speed and keep that bias.
            let previous = f.state.fixed_rows::<2>(0).into_owned();
            let angle = previous.perp(&velocity).atan2(previous.dot(&velocity));
            let speed_squared = previous.norm() * velocity.norm();
            let measured_variance = 2.0 * r / (tau * tau * speed_squared.max(f64::MIN_POSITIVE));
            let prior_variance = s0 * s0;
            let variance = 1.0 / (1.0 / prior_variance + 1.0 / measured_variance);
            let turn_rate = variance / measured_variance * angle / tau;
            let state = Vector3::new(velocity.x, velocity.y, turn_rate);
            if state.iter().all(|v| v.is_finite()) && variance.is_finite() {
                self.filter = Some(TurnState {
                    state,
                    covariance: Matrix3::from_diagonal(&Vector3::new(r, r, variance)),
                });
                return;
            }
        }
        let predicted = self.time_update(f, tau);
        let p = predicted.covariance;
        let innovation_covariance =
            p.fixed_view::<2, 2>(0, 0).into_owned() + Matrix2::from_diagonal_element(r);
        let Some(inverse) = innovation_covariance.try_inverse() else {
            self.filter = Some(predicted);
            return;
        };
        let gain = p.fixed_view::<3, 2>(0, 0) * inverse;
        let innovation = velocity - predicted.state.fixed_rows::<2>(0);
        let state = predicted.state + gain * innovation;
        // Joseph form keeps the covariance symmetric positive semidefinite.
        let mut h = nalgebra::Matrix2x3::zeros();
        h[(0, 0)] = 1.0;
        h[(1, 1)] = 1.0;
        let i_kh = Matrix3::identity() - gain * h;
        let covariance = i_kh * p * i_kh.transpose()
            + gain * Matrix2::from_diagonal_element(r) * gain.transpose();
        if state.iter().chain(covariance.iter()).all(|v| v.is_finite()) {
            self.filter = Some(TurnState { state, covariance });
        } else {
            self.filter = Some(predicted);
        }
    }

    /// The model's prediction from position `p` at `t` (before calibration).
    ///
    /// # Errors
    /// [`PredictorError::NonFinitePrediction`] when the filter's extrapolation overflows.
    fn model_prediction(&self, t: f64, p: Vector2<f64>) -> Result<Prediction, PredictorError> {
        let s = &self.settings;
        let (h, dt) = (s.horizon, s.dt);
        let times = (1..=h).map(|i| t + i as f64 * dt).collect();
        let Some(f) = self.filter else {
            // One position: standing still, with the velocity noise as the only spread.
            let variance = (1..=h)
                .map(|i| Vector2::repeat(s.velocity_noise * (i as f64 * dt).powi(2)))
                .collect();
            return Prediction::new(times, vec![p; h], variance, &s.confidence);
        };
        // Joint state (p_x, p_y, v_x, v_y, ω): each step turns the velocity, moves the position
        // by τ v and adds the velocity noise of that step's displacement, τ² r.
        let mut state = [p.x, p.y, f.state.x, f.state.y, f.state.z];
        let mut covariance = Matrix5::zeros();
        covariance
            .fixed_view_mut::<3, 3>(2, 2)
            .copy_from(&f.covariance);
        let mut noise = Matrix5::zeros();
        noise
            .fixed_view_mut::<3, 3>(2, 2)
            .copy_from(&self.process_noise(dt));
        noise[(0, 0)] = dt * dt * s.velocity_noise;
        noise[(1, 1)] = dt * dt * s.velocity_noise;
        let mut mean = Vec::with_capacity(h);
        let mut variance = Vec::with_capacity(h);
        for _ in 0..h {
            // The filter's velocity is the latest displacement's: the next one has turned once.
            let (v, turn_jacobian) = turn(&Vector3::new(state[2], state[3], state[4]), dt);
            let mut jacobian = Matrix5::identity();
            jacobian
                .fixed_view_mut::<3, 3>(2, 2)
                .copy_from(&turn_jacobian);
            jacobian
                .fixed_view_mut::<2, 3>(0, 2)
                .copy_from(&(turn_jacobian.fixed_view::<2, 3>(0, 0) * dt));
            (state[2], state[3]) = (v.x, v.y);
            state[0] += dt * state[2];
            state[1] += dt * state[3];
            covariance = jacobian * covariance * jacobian.transpose() + noise;
            mean.push(Vector2::new(state[0], state[1]));
            variance.push(Vector2::new(covariance[(0, 0)], covariance[(1, 1)]));
        }
        Prediction::new(times, mean, variance, &s.confidence)
    }
}

/// v ← R(ωτ) v, ω unchanged, and the Jacobian of that map.
fn turn(x: &Vector3<f64>, tau: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let (sin, cos) = (x.z * tau).sin_cos();
    let next = Vector3::new(cos * x.x - sin * x.y, sin * x.x + cos * x.y, x.z);
    let jacobian = Matrix3::new(
        cos,
        -sin,
        tau * (-sin * x.x - cos * x.y),
        sin,
        cos,
        tau * (cos * x.x - sin * x.y),
        0.0,
        0.0,
        1.0,
    );
    (next, jacobian)
}

impl Predictor for CoordinatedTurnPredictor {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        check_observation(time, position, self.last.map(|(t, _)| t))?;
        if let Some((previous, p)) = self.last {
            let tau = time - previous;
            let velocity = (position - p) / tau;
            // A NaN in the filter would spoil every later prediction of the track.
            if !(velocity.x.is_finite() && velocity.y.is_finite()) {
                return Err(PredictorError::UnrepresentableDisplacement { previous, time });
            }
            self.observations += 1;
            self.measurement_update(velocity, tau);
        } else {
            self.observations += 1;
        }
        self.last = Some((time, position));
        self.current = None;
        let mut prediction = self.model_prediction(time, position)?;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.realize(time, position, |i, miss, claimed| {
                misses.record(i, miss, claimed);
            });
            self.claimed.clone_from(&prediction.variance);
            misses.apply(
                &self.settings.calibration,
                &self.settings.confidence,
                &mut prediction.variance,
            );
            prediction.inflate_variance(&self.settings.confidence);
            // No NaN reaches the calibration or predict().
            prediction.check_finite()?;
            pending.push(time, &prediction.mean, &self.claimed);
        }
        self.current = Some(prediction);
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        if self.last.is_none() {
            return Err(PredictorError::NoObservations);
        }
        self.current.clone().ok_or(PredictorError::ModelUnavailable)
    }

    fn reset(&mut self) {
        self.last = None;
        self.observations = 0;
        self.filter = None;
        self.current = None;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.clear();
            misses.clear();
        }
    }

    fn n_observations(&self) -> usize {
        self.observations
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }
}
