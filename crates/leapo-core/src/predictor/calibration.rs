//! Online calibration of the boxes from the predictor's own misses.

use std::{collections::VecDeque, sync::OnceLock};

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::{
    Prediction, PredictorError, manoeuvre_test::ManoeuvreTest,
    pending_predictions::PendingPredictions,
};
use crate::{
    InvalidSetting,
    chance::{ConfidenceSchedule, box_half_width},
};

/// How the γ-boxes are sized.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Calibration {
    /// d_i = Φ⁻¹((1 + √γ_i)/2) √v_i exactly as Prop. 5.1, trusting the model's variance.
    Model,
    /// The variance of step i is at least the mean squared miss (per axis) of the obstacle's
    /// last `window` realised i-step predictions, once there are 5 of them; a step without
    /// enough yet borrows the nearest nearer step's ratio of misses to model variance. It only
    /// ever widens the boxes: a model that has been missing by more than it claimed is not
    /// trusted until its misses shrink.
    MissFloor {
        /// Misses kept per horizon step (25 when not given).
        #[serde(default = "default_miss_window")]
        window: usize,
    },
    /// The variance of step i is the model's, times the mean of the obstacle's last `window`
    /// normalised squared misses (miss² / claimed variance, per axis) of realised i-step
    /// predictions when that mean exceeds 1, once there are 5 of them. A model whose misses
    /// agree with its variance keeps its boxes; one that misses by more than it claims (a
    /// sudden turn, a mean that has not learned the motion yet) is widened by the ratio.
    ///
    /// A step without 5 misses of its own yet (the first i + 5 periods of a track) borrows the
    /// nearest nearer step's factor and also keeps [`MissFloor`](Self::MissFloor)'s floor,
    /// the larger of the two: early in a track the model's variance shrinks with every point
    /// while its misses so far were made with fewer, so a ratio borrowed from those would
    /// trust it too soon.
    ///
    /// Those ratios are realised only i periods after a prediction is made, so a manoeuvre
    /// would widen step i's box i periods late, and a track's misses come in bursts after its
    /// manoeuvres that its last 25 do not foresee. So the latest one-step misses are also
    /// tested, as a tracking filter tests its innovations (Bar-Shalom, Li and Kirubarajan,
    /// sec. 11.2): when the normalised squares of the latest s = 1..=`manoeuvre_window`
    /// misses, summed over the s periods and the two axes (χ² with 2s degrees of freedom for a
    /// model that is right), exceed the (1 − `manoeuvre_significance`) quantile, the obstacle
    /// manoeuvred, and until `manoeuvre_hold` periods after that window every step is widened
    /// at once by r, their mean normalised square per axis: to the model's variance times r,
    /// and to it plus i² (r − 1) times the model's one-step variance (a velocity error not yet
    /// absorbed by the model, whose miss grows as i), whichever is larger. The hold is in
    /// periods, not tied to H: it stands for the time a model takes to absorb a manoeuvre.
    MissRatio {
        /// Misses kept per horizon step (25 when not given).
        #[serde(default = "default_miss_window")]
        window: usize,
        /// The false-alarm probability of each of the manoeuvre tests (0.1 when not given);
        /// 0 switches them off.
        #[serde(default = "default_manoeuvre_significance")]
        manoeuvre_significance: f64,
        /// The longest run of latest one-step misses the manoeuvre test sums (3 when not
        /// given); 1 tests the latest alone.
        #[serde(default = "default_manoeuvre_window")]
        manoeuvre_window: usize,
        /// Periods the widening is held after the latest miss of a failing window (7 when not
        /// given): the time a model takes to absorb a manoeuvre, the same for any horizon.
        /// At most `window` − `manoeuvre_window`, the one-step misses kept beyond the test's.
        #[serde(default = "default_manoeuvre_hold")]
        manoeuvre_hold: usize,
    },
    /// The variance of step i is the model's times the split-conformal factor of the
    /// obstacle's last `window` realised i-step predictions, once there are 5 of them: each
    /// scores max_a |e_a| / √v_a (its miss per axis over the model's claimed standard
    /// deviation, the box's own criterion), and the factor is (q / z)², q the
    /// ⌈(n + 1) γ_i⌉-th smallest of the n scores (the largest while n < 1/(1 − γ_i) − 1) and
    /// z = Φ⁻¹((1 + √γ_i)/2), so that a box holds the share γ_i of the recent misses
    /// (coverage ≥ γ_i for exchangeable misses, whatever their distribution). Unlike
    /// [`MissRatio`](Self::MissRatio) it also narrows a model that claims more than it
    /// misses, and a model whose variance says little about its misses is judged by the
    /// misses' quantile, not their mean square.
    ///
    /// Early in a track and after a manoeuvre it does as [`MissRatio`](Self::MissRatio): a
    /// step without 5 scores borrows the nearest nearer step's factor and keeps the miss
    /// floor, and the one-step χ² test widens every step at once.
    ///
    /// Measured (docs/results/prediction.md, 50 seeds and the manoeuvre family): it narrows
    /// `lds` to 0.90-0.91 coverage, below γ (the scores of one track are not exchangeable), so
    /// it is an option, not the default.
    Conformal {
        /// Scores kept per horizon step (25 when not given).
        #[serde(default = "default_miss_window")]
        window: usize,
        /// As for [`MissRatio`](Self::MissRatio) (0.1 when not given).
        #[serde(default = "default_manoeuvre_significance")]
        manoeuvre_significance: f64,
        /// As for [`MissRatio`](Self::MissRatio) (3 when not given).
        #[serde(default = "default_manoeuvre_window")]
        manoeuvre_window: usize,
        /// As for [`MissRatio`](Self::MissRatio) (7 when not given).
        #[serde(default = "default_manoeuvre_hold")]
        manoeuvre_hold: usize,
    },
}

impl Calibration {
    /// Checks the window and the significance, naming them under `calibration.`.
    ///
    /// # Errors
    /// [`PredictorError::InvalidSetting`] for a window under 5 misses or a significance
    /// outside [0, 1).
    pub fn validate(&self) -> Result<(), PredictorError> {
        if let Some(window) = self.window()
            && window < 5
        {
            return Err(InvalidSetting::new(
                "calibration.window",
                window,
                "must keep at least 5 misses",
            )
            .into());
        }
        if let Self::MissRatio {
            manoeuvre_significance,
            ..
        }
        | Self::Conformal {
            manoeuvre_significance,
            ..
        } = *self
            && !(0.0..1.0).contains(&manoeuvre_significance)
        {
            return Err(InvalidSetting::new(
                "calibration.manoeuvre_significance",
                manoeuvre_significance,
                "must be in [0, 1): a probability, 0 for no test",
            )
            .into());
        }
        if let Self::MissRatio {
            manoeuvre_window: 0,
            ..
        }
        | Self::Conformal {
            manoeuvre_window: 0,
            ..
        } = *self
        {
            return Err(InvalidSetting::new(
                "calibration.manoeuvre_window",
                0,
                "must sum at least 1 miss (a significance of 0 switches the test off)",
            )
            .into());
        }
        if let (
            Some(window),
            Self::MissRatio {
                manoeuvre_window,
                manoeuvre_hold,
                ..
            }
            | Self::Conformal {
                manoeuvre_window,
                manoeuvre_hold,
                ..
            },
        ) = (self.window(), *self)
            && manoeuvre_hold.saturating_add(manoeuvre_window) > window
        {
            return Err(InvalidSetting::new(
                "calibration.manoeuvre_hold",
                manoeuvre_hold,
                format!(
                    "must be at most window - manoeuvre_window = {}: the test sees only the \
                     last `window` one-step misses",
                    window.saturating_sub(manoeuvre_window)
                ),
            )
            .into());
        }
        Ok(())
    }

    /// The misses kept per step, for the calibrations that keep them.
    pub(crate) fn window(&self) -> Option<usize> {
        match *self {
            Self::Model => None,
            Self::MissFloor { window }
            | Self::MissRatio { window, .. }
            | Self::Conformal { window, .. } => Some(window),
        }
    }
}

const fn default_miss_window() -> usize {
    25
}

const fn default_manoeuvre_significance() -> f64 {
    0.1
}

const fn default_manoeuvre_window() -> usize {
    3
}

const fn default_manoeuvre_hold() -> usize {
    7
}

impl Default for Calibration {
    /// `MissRatio { window: 25, manoeuvre_significance: 0.1, manoeuvre_window: 3,
    /// manoeuvre_hold: 7 }`: the model variance alone under-covers soon after a detection and
    /// after a manoeuvre, and the miss floor over-covers (0.98-0.99 at γ = 0.95). With the one-step test alone at 0.001 the
    /// ratio covered 0.82-0.94 on the generated manoeuvre family and its boxes collided there in
    /// 11 of 500 closed-loop runs (family seed 1); the test over 3 misses at 0.1 covers
    /// 0.93-0.97 there with every predictor and collides in 2 (figures and their cost in
    /// tracking in `docs/results/prediction.md`). A hold of 7 periods is H − 1 at H = 8; at
    /// H = 20 it covers 0.948 with `lds` on the family where H − 1 covered 0.970 with 17 % wider
    /// step-8 boxes (`docs/results/calibration-sweep.md`).
    fn default() -> Self {
        Self::MissRatio {
            window: default_miss_window(),
            manoeuvre_significance: default_manoeuvre_significance(),
            manoeuvre_window: default_manoeuvre_window(),
            manoeuvre_hold: default_manoeuvre_hold(),
        }
    }
}

impl Calibration {
    /// `MissFloor { window: 25 }`, what the bare name `miss_floor` means.
    pub const MISS_FLOOR: Self = Self::MissFloor {
        window: default_miss_window(),
    };
}

/// Misses needed before a step's statistics are used.
pub(crate) const MIN_MISSES: usize = 5;

/// Squared misses per horizon step and axis, most recent last, and the same normalised by the
/// variance the model claimed for them.
#[derive(Debug, Clone)]
pub(crate) struct MissStatistics {
    window: usize,
    manoeuvre_test: OnceLock<Option<ManoeuvreTest>>,
    squared: Vec<VecDeque<Vector2<f64>>>,
    normalised: Vec<VecDeque<Vector2<f64>>>,
}

impl MissStatistics {
    pub(crate) fn new(horizon: usize, window: usize) -> Self {
        Self {
            window,
            manoeuvre_test: OnceLock::new(),
            squared: vec![VecDeque::with_capacity(window + 1); horizon],
            normalised: vec![VecDeque::with_capacity(window + 1); horizon],
        }
    }

    /// Records the miss of a step-`i` (1-based) prediction, and its normalised square when the
    /// model's claimed variance of it is known and positive.
    pub(crate) fn record(&mut self, i: usize, miss: Vector2<f64>, claimed: Option<Vector2<f64>>) {
        let squared = miss.component_mul(&miss);
        let window = self.window;
        let keep = |buffer: &mut VecDeque<Vector2<f64>>, value| {
            buffer.push_back(value);
            if buffer.len() > window {
                buffer.pop_front();
            }
        };
        keep(&mut self.squared[i - 1], squared);
        if let Some(v) = claimed
            && v.x > 0.0
            && v.y > 0.0
        {
            keep(&mut self.normalised[i - 1], squared.component_div(&v));
        }
    }

    /// The model's variances of steps 1..H multiplied, in place, by the
    /// [`Calibration::MissRatio`] factor.
    pub(crate) fn scale(&self, variance: &mut [Vector2<f64>], manoeuvre: Option<&ManoeuvreTest>) {
        let excess = self.manoeuvre_excess(manoeuvre);
        // Step i reads the model variance of steps j <= i, so going down leaves those unscaled.
        for i in (1..=variance.len()).rev() {
            let own = self.mean_normalised(i);
            let factor = own
                .or_else(|| (1..i).rev().find_map(|j| self.mean_normalised(j)))
                .unwrap_or_else(|| Vector2::repeat(1.0));
            let scaled = Vector2::from_fn(|a, _| variance[i - 1][a] * factor[a].max(1.0));
            let scaled = widen_after_manoeuvre(scaled, excess, i, variance);
            // Without misses of its own, a step's factor is borrowed from a shorter lag; until
            // it has them it also keeps the miss floor, the larger of the two borrowings.
            variance[i - 1] = match own {
                None => scaled.sup(&self.floor_of(i, variance).unwrap_or(scaled)),
                _ => scaled,
            };
        }
    }

    /// The mean normalised squared miss of step `i`, once it has [`MIN_MISSES`].
    fn mean_normalised(&self, i: usize) -> Option<Vector2<f64>> {
        mean_of(&self.normalised[i - 1])
    }

    /// Per axis, the one-step misses' mean normalised square when `manoeuvre` says the obstacle
    /// manoeuvred within its hold (see [`ManoeuvreTest::excess`]).
    fn manoeuvre_excess(&self, manoeuvre: Option<&ManoeuvreTest>) -> Option<Vector2<f64>> {
        manoeuvre?.excess(self.normalised.first()?)
    }

    /// `calibration`'s manoeuvre test, built on first use (a track keeps its calibration).
    fn test_of(&self, calibration: &Calibration) -> Option<&ManoeuvreTest> {
        self.manoeuvre_test
            .get_or_init(|| match *calibration {
                Calibration::MissRatio {
                    manoeuvre_significance,
                    manoeuvre_window,
                    manoeuvre_hold,
                    ..
                }
                | Calibration::Conformal {
                    manoeuvre_significance,
                    manoeuvre_window,
                    manoeuvre_hold,
                    ..
                } => ManoeuvreTest::new(manoeuvre_window, manoeuvre_significance, manoeuvre_hold),
                _ => None,
            })
            .as_ref()
    }

    /// Applies `calibration` to the model's variances of steps 1..H, whose boxes are for
    /// `confidence`.
    pub(crate) fn apply(
        &self,
        calibration: &Calibration,
        confidence: &ConfidenceSchedule,
        variance: &mut [Vector2<f64>],
    ) {
        match calibration {
            Calibration::Model => {}
            Calibration::MissFloor { .. } => self.floor(variance),
            Calibration::MissRatio { .. } => self.scale(variance, self.test_of(calibration)),
            Calibration::Conformal { .. } => {
                self.conformal(variance, confidence, self.test_of(calibration));
            }
        }
    }

    /// The model's variances of steps 1..H multiplied, in place, by the
    /// [`Calibration::Conformal`] factor.
    pub(crate) fn conformal(
        &self,
        variance: &mut [Vector2<f64>],
        confidence: &ConfidenceSchedule,
        manoeuvre: Option<&ManoeuvreTest>,
    ) {
        let h = variance.len();
        let excess = self.manoeuvre_excess(manoeuvre);
        let factor_of = |i: usize| {
            let buffer = &self.normalised[i - 1];
            if buffer.len() < MIN_MISSES {
                return None;
            }
            let mut scores: Vec<f64> = buffer.iter().map(|e| e.x.max(e.y)).collect();
            scores.sort_by(f64::total_cmp);
            let gamma = confidence.at(i, h);
            let n = scores.len();
            let rank = (((n + 1) as f64 * gamma).ceil() as usize).clamp(1, n);
            // z² for a unit variance: the box's half-width is z √v.
            let z = box_half_width(1.0, gamma);
            Some(scores[rank - 1] / (z * z))
        };
        // Step i reads the model variance of steps j <= i, so going down leaves those unscaled.
        for i in (1..=h).rev() {
            let own = factor_of(i);
            let factor = own
                .or_else(|| (1..i).rev().find_map(factor_of))
                .unwrap_or(1.0);
            // Calm, the test leaves the factor alone (it may narrow); failed, it widens.
            let scaled = widen_after_manoeuvre(variance[i - 1] * factor, excess, i, variance);
            variance[i - 1] = match own {
                None => scaled.sup(&self.floor_of(i, variance).unwrap_or(scaled)),
                _ => scaled,
            };
        }
    }

    /// The mean squared miss of step `i`, once it has [`MIN_MISSES`].
    pub(crate) fn mean_squared(&self, i: usize) -> Option<Vector2<f64>> {
        mean_of(&self.squared[i - 1])
    }

    /// Misses kept for step `i`.
    pub(crate) fn count(&self, i: usize) -> usize {
        self.squared[i - 1].len()
    }

    /// The model's variances of steps 1..H raised, in place, to the [`Calibration::MissFloor`]
    /// floor.
    pub(crate) fn floor(&self, variance: &mut [Vector2<f64>]) {
        // Step i reads the model variance of steps j <= i, so going down leaves those unraised.
        for i in (1..=variance.len()).rev() {
            if let Some(floor) = self.floor_of(i, variance) {
                variance[i - 1] = variance[i - 1].sup(&floor);
            }
        }
    }

    /// The miss floor of step `i` from the model variances of steps 1..=i: its own mean squared
    /// miss, or the nearest nearer step's scaled by the ratio of their model variances.
    fn floor_of(&self, i: usize, variance: &[Vector2<f64>]) -> Option<Vector2<f64>> {
        let (j, misses) = (1..=i)
            .rev()
            .find_map(|j| self.mean_squared(j).map(|m| (j, m)))?;
        let (vi, vj) = (variance[i - 1], variance[j - 1]);
        Some(Vector2::from_fn(|a, _| {
            if j == i || vj[a] <= 0.0 {
                misses[a]
            } else {
                misses[a] * vi[a] / vj[a]
            }
        }))
    }

    pub(crate) fn clear(&mut self) {
        self.squared
            .iter_mut()
            .chain(&mut self.normalised)
            .for_each(VecDeque::clear);
    }
}

/// Calibrates `prediction` (made at `time`) in place as `calibration` says from the misses
/// kept in `kept`, inflates it into boxes for `confidence` and checks it is finite; then keeps
/// it, with the model's variance before calibration (`claimed`), to be scored. A prediction
/// that is not finite is not kept.
///
/// # Errors
/// [`PredictorError::NonFinitePrediction`].
pub(crate) fn calibrate_and_keep(
    kept: &mut Option<(PendingPredictions, MissStatistics)>,
    calibration: &Calibration,
    confidence: &ConfidenceSchedule,
    time: f64,
    prediction: &mut Prediction,
    claimed: &mut Vec<Vector2<f64>>,
) -> Result<(), PredictorError> {
    if let Some((_, misses)) = kept {
        claimed.clone_from(&prediction.variance);
        misses.apply(calibration, confidence, &mut prediction.variance);
    }
    prediction.inflate_variance(confidence);
    prediction.check_finite()?;
    if let Some((pending, _)) = kept {
        pending.push(time, &prediction.mean, claimed);
    }
    Ok(())
}

/// Step `i`'s variance `scaled` (calibrated, per axis) widened after a manoeuvre whose one-step
/// misses exceeded their claimed variance by the factor `excess`: to the model's variance times
/// it (a model wrong by the same share at every step), and to the model's step-i variance plus
/// i² times the one-step excess (a velocity error the model has not absorbed yet, whose miss
/// grows with i); the larger of the two. `model` is the model's variance of steps 1..=i.
fn widen_after_manoeuvre(
    scaled: Vector2<f64>,
    excess: Option<Vector2<f64>>,
    i: usize,
    model: &[Vector2<f64>],
) -> Vector2<f64> {
    let Some(excess) = excess else {
        return scaled;
    };
    let (vi, v1) = (model[i - 1], model[0]);
    let steps = (i * i) as f64;
    Vector2::from_fn(|a, _| {
        let velocity_error = vi[a] + steps * (excess[a] - 1.0).max(0.0) * v1[a];
        scaled[a].max(vi[a] * excess[a]).max(velocity_error)
    })
}

/// The mean of `buffer`, once it holds [`MIN_MISSES`].
fn mean_of(buffer: &VecDeque<Vector2<f64>>) -> Option<Vector2<f64>> {
    (buffer.len() >= MIN_MISSES).then(|| buffer.iter().sum::<Vector2<f64>>() / buffer.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_uses_own_misses_then_borrows_then_trusts_the_model() {
        let mut m = MissStatistics::new(3, 10);
        let model = [
            Vector2::new(1.0, 1.0),
            Vector2::new(2.0, 2.0),
            Vector2::new(4.0, 4.0),
        ];
        let floored = |m: &MissStatistics| {
            let mut v = model;
            m.floor(&mut v);
            v
        };
        // No misses yet: the model.
        assert_eq!(floored(&m), model);
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(3.0, 0.5), None);
        }
        let f = floored(&m);
        // Step 1: its own mean squared miss on x (9 > 1); y keeps the larger model variance.
        assert_eq!(f[0], Vector2::new(9.0, 1.0));
        // Steps 2 and 3 borrow step 1's ratio 9 / 1 on x.
        assert_eq!(f[1], Vector2::new(18.0, 2.0));
        assert_eq!(f[2], Vector2::new(36.0, 4.0));
        // The window forgets old misses.
        for _ in 0..10 {
            m.record(1, Vector2::zeros(), None);
        }
        assert_eq!(floored(&m), model);
    }

    #[test]
    fn ratio_widens_only_a_model_that_misses_by_more_than_it_claims() {
        let model = [Vector2::new(1.0, 4.0), Vector2::new(2.0, 8.0)];
        let scaled = |m: &MissStatistics| {
            let mut v = model;
            m.scale(&mut v, None);
            v
        };
        let mut m = MissStatistics::new(2, 10);
        // No misses yet: the model.
        assert_eq!(scaled(&m), model);
        // Step 1 misses by 2 m on x with a claimed variance of 1 (ratio 4), and by 1 m on y
        // with a claimed 4 (ratio 1/4: a model that claims more than it misses keeps its box).
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(2.0, 1.0), Some(Vector2::new(1.0, 4.0)));
        }
        let v = scaled(&m);
        assert_eq!(v[0], Vector2::new(4.0, 4.0));
        // Step 2 has no misses yet and borrows step 1's factor.
        assert_eq!(v[1], Vector2::new(8.0, 8.0));
        // A miss without a claimed variance gives no ratio, so every step keeps the floor
        // (step 1's own mean squared miss (4, 1), step 2 that scaled by 2 / 1 and 8 / 4).
        let mut unclaimed = MissStatistics::new(2, 10);
        for _ in 0..MIN_MISSES {
            unclaimed.record(1, Vector2::new(2.0, 1.0), None);
        }
        assert_eq!(
            scaled(&unclaimed),
            [Vector2::new(4.0, 4.0), Vector2::new(8.0, 8.0)]
        );
        m.clear();
        assert_eq!(scaled(&m), model);
    }

    #[test]
    fn a_step_without_misses_of_its_own_keeps_the_floor_until_it_has_them() {
        // Early in a track the model claimed 4 for step 1 and missed by 2: ratio 1. It now
        // claims 1 for step 1 and 2 for step 2.
        let model = [Vector2::new(1.0, 1.0), Vector2::new(2.0, 2.0)];
        let scaled = |m: &MissStatistics| {
            let mut v = model;
            m.scale(&mut v, None);
            v
        };
        let mut m = MissStatistics::new(2, 10);
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(2.0, 2.0), Some(Vector2::new(4.0, 4.0)));
        }
        // Step 1 has its own ratio (1) and keeps the model's variance; step 2 would borrow that
        // ratio (2) but keeps the floor, step 1's mean squared miss 4 scaled by 2 / 1.
        assert_eq!(scaled(&m), [Vector2::new(1.0, 1.0), Vector2::new(8.0, 8.0)]);
        // Once step 2 has misses of its own that agree with its claims, the model is trusted.
        for _ in 0..MIN_MISSES {
            m.record(2, Vector2::new(1.0, 1.0), Some(Vector2::new(1.0, 1.0)));
        }
        assert_eq!(scaled(&m), model);
    }

    #[test]
    fn a_one_step_miss_that_fails_the_test_widens_every_step_at_once() {
        let model = [Vector2::new(0.25, 0.25), Vector2::new(1.0, 1.0)];
        let mut m = MissStatistics::new(2, 10);
        for _ in 0..MIN_MISSES {
            m.record(1, Vector2::new(0.5, 0.5), Some(model[0]));
            m.record(2, Vector2::new(1.0, 1.0), Some(model[1]));
        }
        let scaled = |m: &MissStatistics, significance| {
            let mut v = model;
            m.scale(&mut v, ManoeuvreTest::new(3, significance, 1).as_ref());
            v
        };
        // Calm: misses as claimed, the model's boxes.
        assert_eq!(scaled(&m, 1e-3), model);
        // A sudden 3 m one-step miss on y against a claimed 0.5 m standard deviation: a
        // normalised square of 36, beyond χ²(2)'s 0.999 quantile (13.8).
        m.record(1, Vector2::new(0.5, 3.0), Some(model[0]));
        let v = scaled(&m, 1e-3);
        for (i, (vi, mi)) in v.iter().zip(&model).enumerate() {
            assert_eq!(vi.x, mi.x, "step {}: x is calm", i + 1);
            assert_eq!(vi.y, 36.0 * mi.y, "step {}: y widened", i + 1);
        }
        // The test switched off: step 1's windowed ratio rose to (5 + 36) / 6, and step 2,
        // whose own misses are calm, keeps the model's variance.
        let off = scaled(&m, 0.0);
        assert!((off[0].y - 0.25 * 41.0 / 6.0).abs() < 1e-12);
        assert_eq!(off[1], model[1]);
        // Calm misses after it: a test over 3 misses fails while they include it, and the
        // widening is held its 1 period beyond, then dropped.
        for _ in 0..3 {
            m.record(1, Vector2::new(0.5, 0.5), Some(model[0]));
        }
        assert!(scaled(&m, 1e-3)[1].y > model[1].y);
        m.record(1, Vector2::new(0.5, 0.5), Some(model[0]));
        assert_eq!(scaled(&m, 1e-3)[1], model[1]);
    }

    #[test]
    fn after_a_manoeuvre_a_slowly_growing_variance_gets_the_velocity_error_grown_by_i_squared() {
        // The model's variance grows as i (not i², as a velocity error's square does).
        let model: Vec<_> = (1..=4).map(|i| Vector2::repeat(0.01 * i as f64)).collect();
        let mut m = MissStatistics::new(4, 10);
        // A one-step miss of 0.5 m on x against a claimed 0.1 m standard deviation: a
        // normalised square of 25, beyond χ²(2)'s 0.999 quantile (13.8).
        m.record(1, Vector2::new(0.5, 0.0), Some(model[0]));
        let mut v = model.clone();
        m.scale(&mut v, ManoeuvreTest::new(3, 1e-3, 7).as_ref());
        for i in 1..=4 {
            // v_i + i² (25 − 1) v_1, larger than 25 v_i from step 2 on.
            let expected = 0.01 * i as f64 + (i * i) as f64 * 24.0 * 0.01;
            assert!(
                (v[i - 1].x - expected).abs() < 1e-12,
                "step {i}: {}",
                v[i - 1].x
            );
            assert_eq!(v[i - 1].y, model[i - 1].y, "step {i}: y is calm");
        }
    }

    #[test]
    fn conformal_narrows_a_model_that_over_claims_and_widens_one_that_under_claims() {
        let confidence = ConfidenceSchedule::Constant(0.95);
        let z = box_half_width(1.0, 0.95);
        let calibrated = |claimed: f64| {
            let mut m = MissStatistics::new(1, 25);
            // Misses of 0 .. 0.24 m on x and none on y, each claimed with variance `claimed`.
            for k in 0..25 {
                m.record(
                    1,
                    Vector2::new(0.01 * k as f64, 0.0),
                    Some(Vector2::repeat(claimed)),
                );
            }
            let mut v = [Vector2::repeat(claimed)];
            m.conformal(&mut v, &confidence, None);
            v[0]
        };
        // The box must just hold the largest miss (rank ⌈26 · 0.95⌉ = 25 of 25): z √v = 0.24.
        for claimed in [1.0, 1e-4] {
            let v = calibrated(claimed);
            assert!((z * v.x.sqrt() - 0.24).abs() < 1e-12, "{claimed}: {v}");
            assert_eq!(v.x, v.y, "one factor for the box");
        }
    }
}
