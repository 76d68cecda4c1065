//! The output of every predictor.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::chance::{ConfidenceSchedule, InflatedObstacle, box_half_width};

/// An obstacle-centre prediction over the horizon: step i = 1..H is at index i − 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Prediction {
    /// Times of the predicted positions, t + i τ.
    pub times: Vec<f64>,
    /// Expected centre p̄_i (11).
    pub mean: Vec<Vector2<f64>>,
    /// Per-axis variance v_i of the centre.
    pub variance: Vec<Vector2<f64>>,
    /// Box half-widths d_i = Φ⁻¹((1 + √γ_i)/2) √v_i (Prop. 5.1).
    pub half_widths: Vec<Vector2<f64>>,
}

impl Prediction {
    /// Builds a prediction, inflating the variances into boxes with `confidence`.
    pub fn new(
        times: Vec<f64>,
        mean: Vec<Vector2<f64>>,
        variance: Vec<Vector2<f64>>,
        confidence: &ConfidenceSchedule,
    ) -> Self {
        let mut prediction = Self {
            times,
            mean,
            variance,
            half_widths: Vec::new(),
        };
        prediction.inflate_variance(confidence);
        prediction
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

    /// The horizon H.
    pub fn len(&self) -> usize {
        self.mean.len()
    }

    /// Whether the horizon is empty.
    pub fn is_empty(&self) -> bool {
        self.mean.is_empty()
    }

    /// The obstacle the planner must avoid: these boxes grown by the disc `radius` c_r.
    pub fn inflate(&self, radius: f64) -> InflatedObstacle {
        InflatedObstacle {
            centers: self.mean.clone(),
            half_widths: self.half_widths.clone(),
            radius,
        }
    }

    /// Whether `position` lies in the box of step `i` (1-based).
    pub fn box_contains(&self, i: usize, position: &Vector2<f64>) -> bool {
        let (m, d) = (&self.mean[i - 1], &self.half_widths[i - 1]);
        (position.x - m.x).abs() <= d.x && (position.y - m.y).abs() <= d.y
    }
}
