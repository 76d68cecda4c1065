//! An obstacle grown by its uncertainty: what the planner avoids.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// One obstacle as the planner sees it: per horizon step i = 1..H, the predicted box
/// [centre − d_i, centre + d_i] grown by the disc radius c_r (the paper's Prop. 5.1 set
/// Ō(p̄_i) = O(p̄_i) ⊕ E_i).
///
/// Entry `k` of `centers` and `half_widths` belongs to step i = k + 1, so both vectors have the
/// planner's horizon length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InflatedObstacle {
    /// Predicted centres p̄_1..p̄_H \[m\].
    pub centers: Vec<Vector2<f64>>,
    /// Per-axis half widths (d^x_i, d^y_i) of the uncertainty box, each >= 0 \[m\].
    pub half_widths: Vec<Vector2<f64>>,
    /// Radius c_r of the obstacle disc, >= 0 \[m\].
    pub radius: f64,
}

impl InflatedObstacle {
    /// An obstacle that stays at `center` with no uncertainty for `horizon` steps.
    pub fn stationary(center: Vector2<f64>, radius: f64, horizon: usize) -> Self {
        Self {
            centers: vec![center; horizon],
            half_widths: vec![Vector2::zeros(); horizon],
            radius,
        }
    }
}
