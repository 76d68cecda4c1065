//! A bank of predictors (linear dynamics, coordinated turn, constant velocity) mixed by their
//! model probabilities, in the manner of an interacting-multiple-model filter.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::observation_window::check_observation;
use super::{
    Calibration, ConstantVelocityPredictor, ConstantVelocitySettings, CoordinatedTurnPredictor,
    CoordinatedTurnSettings, ObstaclePredictor, Prediction, Predictor, PredictorError,
    PredictorSettings,
    calibration::{MissStatistics, calibrate_and_keep},
    pending_predictions::PendingPredictions,
};
use crate::{InvalidSetting, chance::ConfidenceSchedule, nested};

/// The members of a [`PredictorBank`], in the order of its probabilities.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BankMember {
    /// [`ObstaclePredictor`] with its default mean, the learned linear dynamics.
    Lds,
    /// [`CoordinatedTurnPredictor`].
    Ct,
    /// [`ConstantVelocityPredictor`].
    Cv,
}

impl BankMember {
    /// Every member, in the bank's order.
    pub const ALL: [Self; 3] = [Self::Lds, Self::Ct, Self::Cv];
}

/// Members of the bank.
const MEMBERS: usize = BankMember::ALL.len();

/// Smallest standard deviation per axis of a member's i-step score, as this times i, m (as
/// constant velocity's `min_std`): a member that has predicted noise-free data exactly would
/// otherwise be scored with a vanishing variance, and the first centimetre it misses by at a
/// manoeuvre would rule it out against every member that had been missing a little all along.
const MIN_SCORE_STD: f64 = 0.01;

/// Settings of [`PredictorBank`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PredictorBankSettings {
    /// Horizon H, every member's too. Default 8. Not a settings-file field: whoever builds
    /// the predictor sets it (a navigator from its planner's H).
    #[serde(skip)]
    pub horizon: usize,
    /// Step τ, seconds, every member's too. Default 0.1. Not a settings-file field, as
    /// `horizon`.
    #[serde(skip)]
    pub dt: f64,
    /// γ_i for the boxes, every member's too. Default constant 0.95.
    pub confidence: ConfidenceSchedule,
    /// How the mixture's boxes are sized from its variance, by the bank's own misses. The
    /// members' own calibrations are not used: `lds` and `ct` run with [`Calibration::Model`]
    /// (calibrating each member and then the mixture would widen twice; measured, the bank
    /// then covered 0.99 on circle and two). Default [`Calibration::default`].
    pub calibration: Calibration,
    /// p: the prior probability per period that the motion switches from one member's model to
    /// another (spread equally over the others), the Markov chain of an interacting multiple
    /// model. It keeps every probability at least about p / (K − 1) of the others' sum, so that
    /// a member that has been wrong can take over within a few periods once it is right.
    /// Default 0.2: on the generated manoeuvre family (200 scenarios, family seed 1) the mean
    /// RMSE falls from 0.690 m at 0.01 to 0.679 m at 0.2 and stays there up to 0.66 (where
    /// the chain forgets within a period); the smallest value on that plateau keeps the most
    /// memory of which member has been right.
    pub switching_probability: f64,
    /// S: the horizon steps of a member's realised predictions that score it each period:
    /// its likelihood is the mean over i = 1..S of the Gaussian log-density of the miss of
    /// its i-step prediction made i periods ago, under the mean square of its last
    /// `score_window` i-step misses (the variance it claimed until it has 5). 1 is the
    /// interacting multiple model's one-step innovation. The members' own variances are not
    /// used once there are misses: they are calibrated only upwards, so a member that claims
    /// more than it misses (the turn filter on a noise-free circle) would lose to a worse one
    /// whose variance is its misses (constant velocity). Default 8, every step the bank's
    /// prediction is used for (chosen on the generated manoeuvre family, docs/results/).
    pub scored_steps: usize,
    /// Misses per scored step kept for the likelihood's variance. Default 25 (as the
    /// calibration's window).
    pub score_window: usize,
    /// The linear-dynamics member.
    pub lds: PredictorSettings,
    /// The coordinated-turn member.
    pub ct: CoordinatedTurnSettings,
    /// The constant-velocity member.
    pub cv: ConstantVelocitySettings,
}

impl Default for PredictorBankSettings {
    fn default() -> Self {
        Self {
            horizon: 8,
            dt: 0.1,
            confidence: ConfidenceSchedule::default(),
            calibration: Calibration::default(),
            switching_probability: 0.2,
            scored_steps: 8,
            score_window: 25,
            lds: PredictorSettings::default(),
            ct: CoordinatedTurnSettings::default(),
            cv: ConstantVelocitySettings::default(),
        }
    }
}

impl PredictorBankSettings {
    /// Checks every field (the members' with their shared values set).
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] naming the first bad field (a member's as
    /// `lds.…`, `ct.…` or `cv.…`).
    pub fn validate(&self) -> Result<(), PredictorError> {
        let bad = |field, value: &dyn std::fmt::Display, reason: &str| {
            Err(InvalidSetting::new(field, value, reason).into())
        };
        if !(self.switching_probability > 0.0 && self.switching_probability < 1.0) {
            return bad(
                "switching_probability",
                &self.switching_probability,
                "must be in (0, 1): 0 would let a member's probability die",
            );
        }
        if !(1..=self.horizon).contains(&self.scored_steps) {
            return bad("scored_steps", &self.scored_steps, "must be in 1..=horizon");
        }
        if self.score_window < 5 {
            return bad(
                "score_window",
                &self.score_window,
                "must keep at least 5 misses",
            );
        }
        self.calibration.validate()?;
        let (lds, ct, cv) = self.members();
        lds.validate()
            .map_err(nested("lds", PredictorError::InvalidSetting))?;
        ct.validate()
            .map_err(nested("ct", PredictorError::InvalidSetting))?;
        cv.validate()
            .map_err(nested("cv", PredictorError::InvalidSetting))?;
        Ok(())
    }

    /// S, at most H.
    fn scored(&self) -> usize {
        self.scored_steps.min(self.horizon)
    }

    /// The members' settings with the bank's horizon, step and confidence, uncalibrated: the
    /// bank calibrates their mixture once.
    fn members(
        &self,
    ) -> (
        PredictorSettings,
        CoordinatedTurnSettings,
        ConstantVelocitySettings,
    ) {
        let (horizon, dt, confidence) = (self.horizon, self.dt, self.confidence);
        (
            PredictorSettings {
                horizon,
                dt,
                confidence,
                calibration: Calibration::Model,
                ..self.lds.clone()
            },
            CoordinatedTurnSettings {
                horizon,
                dt,
                confidence,
                calibration: Calibration::Model,
                ..self.ct.clone()
            },
            ConstantVelocitySettings {
                horizon,
                dt,
                confidence,
                ..self.cv.clone()
            },
        )
    }
}

/// `lds`, `ct` and `cv` run side by side on the same observations; the prediction is their
/// mixture, weighted by model probabilities μ_k.
///
/// As in an interacting multiple model (Bar-Shalom, Li and Kirubarajan, *Estimation with
/// Applications to Tracking and Navigation*, ch. 11), the probabilities follow a Markov chain
/// that switches model with probability p per period, and are updated by each member's
/// likelihood of what was observed: μ_k ∝ L_k Σ_j π_jk μ_j. L_k is the Gaussian density of
/// the member's realised misses (the one-step innovation by default) under the mean square of
/// its recent ones. The members' states do not interact (they are not one
/// state space), so this is the IMM's model-probability and output combination over
/// independent filters.
///
/// The mixture's mean is m = Σ_k μ_k m_k and its variance per axis Σ_k μ_k (v_k + (m_k − m)²):
/// the members' spread as well as their variances. Its boxes are then calibrated by the bank's
/// own misses as [`PredictorBankSettings::calibration`] says.
#[derive(Debug, Clone)]
pub struct PredictorBank {
    settings: PredictorBankSettings,
    lds: ObstaclePredictor,
    ct: CoordinatedTurnPredictor,
    cv: ConstantVelocityPredictor,
    last_time: Option<f64>,
    observations: usize,
    probabilities: [f64; MEMBERS],
    /// Each member's kept predictions, with the variances it claimed, for its likelihood.
    pending: [PendingPredictions; MEMBERS],
    /// Each member's recent misses of the scored steps: the variances of its likelihood.
    member_misses: [MissStatistics; MEMBERS],
    /// The members' latest predictions (`None` for one that could not predict).
    predictions: [Option<Prediction>; MEMBERS],
    calibration: Option<(PendingPredictions, MissStatistics)>,
    current: Option<Prediction>,
    /// The mixture's variance of the latest prediction before calibration.
    claimed: Vec<Vector2<f64>>,
}

impl PredictorBank {
    /// A bank with no data, its probabilities equal.
    ///
    /// # Errors
    /// As [`PredictorBankSettings::validate`].
    pub fn new(settings: PredictorBankSettings) -> Result<Self, PredictorError> {
        settings.validate()?;
        let (lds, ct, cv) = settings.members();
        let pending = || PendingPredictions::new(settings.dt, settings.horizon);
        Ok(Self {
            lds: ObstaclePredictor::new(lds)?,
            ct: CoordinatedTurnPredictor::new(ct)?,
            cv: ConstantVelocityPredictor::new(cv)?,
            last_time: None,
            observations: 0,
            probabilities: [1.0 / MEMBERS as f64; MEMBERS],
            pending: [pending(), pending(), pending()],
            member_misses: std::array::from_fn(|_| {
                MissStatistics::new(settings.scored(), settings.score_window)
            }),
            predictions: [None, None, None],
            calibration: settings
                .calibration
                .window()
                .map(|window| (pending(), MissStatistics::new(settings.horizon, window))),
            current: None,
            claimed: Vec::new(),
            settings,
        })
    }

    /// Its settings.
    pub fn settings(&self) -> &PredictorBankSettings {
        &self.settings
    }

    /// The model probability μ of `member` after the latest observation.
    pub fn probability(&self, member: BankMember) -> f64 {
        self.probabilities[member as usize]
    }

    fn member_mut(&mut self, member: BankMember) -> &mut dyn Predictor {
        match member {
            BankMember::Lds => &mut self.lds,
            BankMember::Ct => &mut self.ct,
            BankMember::Cv => &mut self.cv,
        }
    }

    /// μ_k ∝ L_k Σ_j π_jk μ_j from the members' realised misses at (`time`, `position`).
    fn update_probabilities(&mut self, time: f64, position: Vector2<f64>) {
        let scored = self.settings.scored();
        let mut log_likelihood = [0.0; MEMBERS];
        let mut all_scored = true;
        for ((pending, misses), l) in self
            .pending
            .iter_mut()
            .zip(&mut self.member_misses)
            .zip(&mut log_likelihood)
        {
            let mut count = 0;
            pending.realize(time, position, |i, miss, claimed| {
                if i > scored {
                    return;
                }
                // Scored before it joins the statistics it is scored with (prequentially).
                let variance = misses.mean_squared(i).or(claimed);
                misses.record(i, miss, None);
                if let Some(v) = variance {
                    let floor = (MIN_SCORE_STD * i as f64).powi(2);
                    *l += gaussian_log_density(miss, v.map(|v| v.max(floor)));
                    count += 1;
                }
            });
            if count == 0 {
                all_scored = false;
            } else {
                *l /= count as f64;
            }
        }
        // The Markov chain's prediction of the probabilities.
        let p = self.settings.switching_probability;
        let stay = 1.0 - p;
        let leave = p / (MEMBERS - 1) as f64;
        let total: f64 = self.probabilities.iter().sum();
        let mut prior = [0.0; MEMBERS];
        for (k, c) in prior.iter_mut().enumerate() {
            *c = self.probabilities[k] * stay + (total - self.probabilities[k]) * leave;
        }
        // A paired comparison only: a period in which some member has no realised prediction
        // (early in a track, after a failed update) moves the probabilities by the chain alone.
        if all_scored && log_likelihood.iter().all(|l| l.is_finite()) {
            let best = log_likelihood
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max);
            for (c, l) in prior.iter_mut().zip(&log_likelihood) {
                *c *= (l - best).exp();
            }
        }
        let total: f64 = prior.iter().sum();
        if total > 0.0 && total.is_finite() {
            self.probabilities = prior.map(|c| c / total);
        }
    }

    /// The mixture of the members that could predict, by their probabilities renormalised over
    /// them, into `out`.
    fn mix(&self, out: &mut Prediction) -> Result<(), PredictorError> {
        let available: f64 = self
            .predictions
            .iter()
            .zip(&self.probabilities)
            .filter_map(|(p, w)| p.as_ref().map(|_| *w))
            .sum();
        let first = self
            .predictions
            .iter()
            .flatten()
            .next()
            .ok_or(PredictorError::ModelUnavailable)?;
        let h = first.len();
        out.times.clone_from(&first.times);
        out.mean.clear();
        out.mean.resize(h, Vector2::zeros());
        out.variance.clear();
        out.variance.resize(h, Vector2::zeros());
        // Every member of equal weight when those that predicted have none left (not reached:
        // every probability stays positive).
        let weight = |w: f64, n: usize| {
            if available > 0.0 {
                w / available
            } else {
                1.0 / n as f64
            }
        };
        let n = self.predictions.iter().flatten().count();
        for (p, &w) in self.predictions.iter().zip(&self.probabilities) {
            if let Some(p) = p {
                for (m, pm) in out.mean.iter_mut().zip(p.mean()) {
                    *m += pm * weight(w, n);
                }
            }
        }
        for (p, &w) in self.predictions.iter().zip(&self.probabilities) {
            if let Some(p) = p {
                for ((v, m), (pm, pv)) in out
                    .variance
                    .iter_mut()
                    .zip(&out.mean)
                    .zip(p.mean().iter().zip(p.variance()))
                {
                    let d = pm - m;
                    *v += (pv + d.component_mul(&d)) * weight(w, n);
                }
            }
        }
        Ok(())
    }
}

/// ln N(miss; 0, diag(v)) in two dimensions.
fn gaussian_log_density(miss: Vector2<f64>, v: Vector2<f64>) -> f64 {
    -(2.0 * std::f64::consts::PI).ln()
        - 0.5 * (v.x.ln() + v.y.ln())
        - 0.5 * (miss.x * miss.x / v.x + miss.y * miss.y / v.y)
}

impl Predictor for PredictorBank {
    fn observe(&mut self, time: f64, position: Vector2<f64>) -> Result<(), PredictorError> {
        // Checked once for all: a bad observation leaves every member as it was.
        check_observation(time, position, self.last_time)?;
        self.update_probabilities(time, position);
        for member in BankMember::ALL {
            let k = member as usize;
            let observed = self.member_mut(member).observe(time, position);
            self.predictions[k] = match observed {
                Ok(()) => self.member_mut(member).predict().ok(),
                // A member whose update failed has no say until its next good one; one that
                // rejects the observation itself (what the check above lets through) too.
                Err(_) => None,
            };
            if let Some(p) = &self.predictions[k] {
                self.pending[k].push(time, p.mean(), p.variance());
            }
        }
        self.last_time = Some(time);
        self.observations += 1;
        self.current = None;
        let mut prediction = Prediction::empty();
        self.mix(&mut prediction)?;
        if let Some((pending, misses)) = &mut self.calibration {
            pending.realize(time, position, |i, miss, claimed| {
                misses.record(i, miss, claimed);
            });
        }
        calibrate_and_keep(
            &mut self.calibration,
            &self.settings.calibration,
            &self.settings.confidence,
            time,
            &mut prediction,
            &mut self.claimed,
        )?;
        self.current = Some(prediction);
        Ok(())
    }

    fn predict(&self) -> Result<Prediction, PredictorError> {
        if self.last_time.is_none() {
            return Err(PredictorError::NoObservations);
        }
        self.current.clone().ok_or(PredictorError::ModelUnavailable)
    }

    fn reset(&mut self) {
        self.lds.reset();
        self.ct.reset();
        self.cv.reset();
        self.last_time = None;
        self.observations = 0;
        self.probabilities = [1.0 / MEMBERS as f64; MEMBERS];
        self.pending.iter_mut().for_each(PendingPredictions::clear);
        self.member_misses
            .iter_mut()
            .for_each(MissStatistics::clear);
        self.predictions = [None, None, None];
        if let Some((pending, misses)) = &mut self.calibration {
            pending.clear();
            misses.clear();
        }
        self.current = None;
    }

    fn n_observations(&self) -> usize {
        self.observations
    }

    fn horizon(&self) -> usize {
        self.settings.horizon
    }
}
