//! The output of every predictor.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::PredictorError;
use crate::chance::{ConfidenceSchedule, InflatedObstacle, box_half_width};

/// An obstacle-centre prediction over the horizon: step i = 1..H is at index i − 1.
///
/// Valid by construction: the four sequences have one length H, every value is finite, and the
/// half-widths are the inflated variances. The fields are private so that they stay in step;
/// deserialising checks the same (the half-widths as stored, since the schedule is not).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "StoredPrediction")]
pub struct Prediction {
    // Crate-visible so that predictors refill the buffers in place, then re-inflate and check.
    pub(crate) times: Vec<f64>,
    pub(crate) mean: Vec<Vector2<f64>>,
    pub(crate) variance: Vec<Vector2<f64>>,
    half_widths: Vec<Vector2<f64>>,
}

impl Prediction {
    /// Builds a prediction, inflating the variances into boxes with `confidence`.
    ///
    /// # Errors
    /// [`PredictorError::InvalidPrediction`] when the lengths differ or a variance is negative,
    /// [`PredictorError::NonFinitePrediction`] when a value (or a half-width) is not finite.
    ///
    /// ```
    /// use leapo_core::{chance::ConfidenceSchedule, predictor::{Prediction, PredictorError}};
    /// use nalgebra::Vector2;
    ///
    /// let gamma = ConfidenceSchedule::Constant(0.95);
    /// let mean = vec![Vector2::new(1.0, 0.0), Vector2::new(2.0, 0.0)];
    /// let variance = vec![Vector2::repeat(0.01); 2];
    /// let p = Prediction::new(vec![0.1, 0.2], mean.clone(), variance, &gamma)?;
    /// assert_eq!(p.len(), 2);
    /// assert_eq!(p.box_contains(1, &mean[0]), Some(true));
    /// assert_eq!(p.box_contains(2, &Vector2::new(2.0, 5.0)), Some(false));
    /// assert_eq!(p.box_contains(3, &mean[1]), None);
    /// // A negative variance is refused.
    /// let bad = Prediction::new(vec![0.1], vec![mean[0]], vec![Vector2::new(-1.0, 0.0)], &gamma);
    /// assert!(matches!(bad, Err(PredictorError::InvalidPrediction { .. })));
    /// # Ok::<(), PredictorError>(())
    /// ```
    pub fn new(
        times: Vec<f64>,
        mean: Vec<Vector2<f64>>,
        variance: Vec<Vector2<f64>>,
        confidence: &ConfidenceSchedule,
    ) -> Result<Self, PredictorError> {
        let mut prediction = Self {
            times,
            mean,
            variance,
            half_widths: Vec::new(),
        };
        prediction.inflate_variance(confidence);
        prediction.check_shape()?;
        prediction.check_finite()?;
        Ok(prediction)
    }

    /// An empty prediction whose buffers a predictor fills in place.
    pub(crate) fn empty() -> Self {
        Self {
            times: Vec::new(),
            mean: Vec::new(),
            variance: Vec::new(),
            half_widths: Vec::new(),
        }
    }

    /// Recomputes the half-widths from the variances, in place.
    pub(crate) fn inflate_variance(&mut self, confidence: &ConfidenceSchedule) {
        let h = self.variance.len();
        self.half_widths.clear();
        self.half_widths
            .extend(self.variance.iter().enumerate().map(|(i, v)| {
                let g = confidence.at(i + 1, h);
                Vector2::new(box_half_width(v.x, g), box_half_width(v.y, g))
            }));
    }

    /// Lengths equal, variances and half-widths not negative.
    fn check_shape(&self) -> Result<(), PredictorError> {
        let h = self.mean.len();
        if self.times.len() != h || self.variance.len() != h || self.half_widths.len() != h {
            return Err(PredictorError::InvalidPrediction {
                reason: format!(
                    "lengths differ: {} times, {} means, {} variances, {} half-widths",
                    self.times.len(),
                    h,
                    self.variance.len(),
                    self.half_widths.len()
                ),
            });
        }
        let negative = |v: &Vector2<f64>| v.x < 0.0 || v.y < 0.0;
        if self.variance.iter().chain(&self.half_widths).any(negative) {
            return Err(PredictorError::InvalidPrediction {
                reason: "a variance or half-width is negative".into(),
            });
        }
        Ok(())
    }

    /// Whether every time, mean, variance and half-width is finite.
    ///
    /// # Errors
    /// [`PredictorError::NonFinitePrediction`] naming the first step that is not.
    pub(crate) fn check_finite(&self) -> Result<(), PredictorError> {
        let finite = |v: &Vector2<f64>| v.x.is_finite() && v.y.is_finite();
        match (0..self.len()).find(|&i| {
            !(self.times[i].is_finite()
                && finite(&self.mean[i])
                && finite(&self.variance[i])
                && finite(&self.half_widths[i]))
        }) {
            Some(i) => Err(PredictorError::NonFinitePrediction { step: i + 1 }),
            None => Ok(()),
        }
    }

    /// The horizon H.
    pub fn len(&self) -> usize {
        self.mean.len()
    }

    /// Whether the horizon is empty.
    pub fn is_empty(&self) -> bool {
        self.mean.is_empty()
    }

    /// Times of the predicted positions, t + i τ.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Expected centres p̄_i (11).
    pub fn mean(&self) -> &[Vector2<f64>] {
        &self.mean
    }

    /// Per-axis variances v_i of the centre.
    pub fn variance(&self) -> &[Vector2<f64>] {
        &self.variance
    }

    /// Box half-widths d_i = Φ⁻¹((1 + √γ_i)/2) √v_i (Prop. 5.1).
    pub fn half_widths(&self) -> &[Vector2<f64>] {
        &self.half_widths
    }

    /// The obstacle the planner must avoid: these boxes grown by the disc `radius` c_r.
    pub fn inflate(&self, radius: f64) -> InflatedObstacle {
        InflatedObstacle {
            centers: self.mean.clone(),
            half_widths: self.half_widths.clone(),
            radius,
        }
    }

    /// Whether `position` lies in the box of step `i` (1-based); `None` when i is not in 1..=H.
    pub fn box_contains(&self, i: usize, position: &Vector2<f64>) -> Option<bool> {
        let k = i.checked_sub(1)?;
        let (m, d) = (self.mean.get(k)?, self.half_widths.get(k)?);
        Some((position.x - m.x).abs() <= d.x && (position.y - m.y).abs() <= d.y)
    }
}

/// A prediction as serialised: checked on the way in.
#[derive(Deserialize)]
struct StoredPrediction {
    times: Vec<f64>,
    mean: Vec<Vector2<f64>>,
    variance: Vec<Vector2<f64>>,
    half_widths: Vec<Vector2<f64>>,
}

impl TryFrom<StoredPrediction> for Prediction {
    type Error = PredictorError;

    fn try_from(s: StoredPrediction) -> Result<Self, PredictorError> {
        let prediction = Self {
            times: s.times,
            mean: s.mean,
            variance: s.variance,
            half_widths: s.half_widths,
        };
        prediction.check_shape()?;
        prediction.check_finite()?;
        Ok(prediction)
    }
}
