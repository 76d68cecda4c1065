//! Chance constraints: the confidence schedule γ_i and the inflation of Prop. 5.1.
//!
//! A predicted obstacle centre with per-axis variance v_iᵃ is grown into the box
//! [p̄_i − d_i, p̄_i + d_i], d_iᵃ = Φ⁻¹((1 + √γ_i)/2) √v_iᵃ, which holds the true centre with
//! probability γ_i when the prediction is Gaussian and the axes independent.

mod confidence_schedule;
mod error;
mod inflated_obstacle;
mod inflation;

pub use confidence_schedule::ConfidenceSchedule;
pub use error::ChanceError;
pub use inflated_obstacle::InflatedObstacle;
pub use inflation::{box_half_width, box_quantile, standard_normal_quantile};
