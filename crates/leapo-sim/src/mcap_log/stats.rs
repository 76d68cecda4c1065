//! The project's own messages, `leapo.PlannerStats` and `leapo.PredictorStats`, with their
//! protobuf encoding and schema derived by the Foxglove SDK (`#[derive(foxglove::Encode)]`).
//!
//! Statistics that can be non-finite (a cost, a clearance with no obstacle) are `Option`s
//! (proto3 `optional`): absent rather than NaN or infinity.

use foxglove::messages::Timestamp;

/// The applied input.
#[derive(Debug, Clone, Copy, PartialEq, foxglove::Encode)]
pub struct InputStats {
    /// Steering angle \[rad\].
    pub steer: f64,
    /// Acceleration \[m/s²\].
    pub accel: f64,
}

/// `leapo.PlannerStats`: one control period's plan.
#[derive(Debug, Clone, PartialEq, foxglove::Encode)]
pub struct PlannerStats {
    /// Timestamp (the period's start, simulated time).
    pub timestamp: Timestamp,
    /// Step index k.
    pub step: u32,
    /// Plan status name (`converged`, `max_iterations`, `infeasible`, `fallback_braking`, ...).
    pub status: String,
    /// Whether the plan is the optimiser's and meets the collision constraints.
    pub ok: bool,
    /// Whether the plan is a fallback.
    pub fallback: bool,
    /// Whether the loop's recovery mode chose the applied input.
    pub recovery: bool,
    /// SCP iterations (convex subproblems).
    pub iterations: u32,
    /// Planner wall time \[ms\].
    pub solve_time_ms: f64,
    /// NLP objective at the plan (absent if not finite).
    pub cost: Option<f64>,
    /// Largest margin shortfall \[m\] (absent if not finite).
    pub max_violation: Option<f64>,
    /// Smallest planned clearance to the inflated boxes over the horizon \[m\] (absent with no
    /// obstacle in range).
    pub planned_clearance: Option<f64>,
    /// Smallest exact clearance of the robot to the true obstacle discs now \[m\] (absent with
    /// no obstacle).
    pub true_clearance: Option<f64>,
    /// Obstacles the planner saw.
    pub planned_obstacles: u32,
    /// The applied input.
    pub input: InputStats,
    /// The robot's speed \[m/s\].
    pub speed: f64,
    /// ||p_k − r(t_k)|| \[m\].
    pub tracking_error: f64,
}

/// A GP's hyperparameters.
#[derive(Debug, Clone, Copy, PartialEq, foxglove::Encode)]
pub struct Hyperparameters {
    /// Signal variance σ_f² \[(m/s)²\].
    pub signal_variance: f64,
    /// Length scale ℓ \[s\].
    pub length_scale: f64,
    /// Noise variance σ² \[(m/s)²\].
    pub noise_variance: f64,
}

/// The hyperparameters of the two per-axis GPs.
#[derive(Debug, Clone, Copy, PartialEq, foxglove::Encode)]
pub struct AxisHyperparameters {
    /// The x-velocity GP's.
    pub x: Hyperparameters,
    /// The y-velocity GP's.
    pub y: Hyperparameters,
}

/// The negative log marginal likelihoods of the two per-axis GPs (absent if not finite).
#[derive(Debug, Clone, Copy, PartialEq, foxglove::Encode)]
pub struct AxisNll {
    /// The x-velocity GP's.
    pub x: Option<f64>,
    /// The y-velocity GP's.
    pub y: Option<f64>,
}

/// A GP-based predictor's model after its update.
#[derive(Debug, Clone, PartialEq, foxglove::Encode)]
pub struct ModelStats {
    /// Prior mean in use: `prior`, `constant` or `gru`.
    pub mean_source: String,
    /// Displacements the GPs were fitted on.
    pub data_points: u32,
    /// Fitted hyperparameters.
    pub hyperparameters: AxisHyperparameters,
    /// Negative log marginal likelihood at the fit.
    pub nll: AxisNll,
    /// Quasi-Newton iterations of the two fits.
    pub gp_iterations: u32,
    /// GRU training loss (normalised units), absent before it trains.
    pub gru_loss: Option<f64>,
}

/// One obstacle's predictor this period.
#[derive(Debug, Clone, PartialEq, foxglove::Encode)]
pub struct ObstaclePredictorStats {
    /// Index of the obstacle in the scenario (entity `obstacle_<index>`).
    pub obstacle: u32,
    /// Whether it is within detection range (observed and predicted).
    pub tracked: bool,
    /// The model's statistics (absent when untracked, or for predictors without a model).
    pub model: Option<ModelStats>,
}

/// `leapo.PredictorStats`: every obstacle's predictor after one period's update.
#[derive(Debug, Clone, PartialEq, foxglove::Encode)]
pub struct PredictorStats {
    /// Timestamp (simulated time).
    pub timestamp: Timestamp,
    /// Step index k.
    pub step: u32,
    /// Predictor name.
    pub predictor: String,
    /// Per obstacle, in scenario order.
    pub obstacles: Vec<ObstaclePredictorStats>,
}

/// `Some(x)` when `x` is finite.
pub(crate) fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}
