//! The LEAP-O planner: the NLP (19a)-(19f) solved by sequential convex programming on Clarabel.
//!
//! Per control period and horizon H the decision variables are the states s_1..s_H, the inputs
//! u_0..u_{H−1} and, per obstacle j and step i, the duals λ_ij, μ_ij ∈ R⁴ (>= 0) and the margin
//! α_ij of Prop. 5.2. Each SCP iteration solves one convex subproblem (dynamics and the bilinear
//! terms linearised around the iterate, ||Eᵀμ|| <= 1 as a second-order cone, a box trust region,
//! L1-penalised slacks on the collision rows so that it is always feasible, and the dynamics'
//! curvature weighted by the last multipliers), then rolls the true Euler dynamics out with its
//! inputs, recomputes the duals from the exact separating direction, sets each α to what the
//! geometry allows, and accepts or rejects the step on the true merit.
//!
//! The plan always comes back: see [`ScpStatus`] for what it is, and [`Plan::is_fallback`].

mod assembly;
mod config;
mod cost_to_go;
mod error;
mod exact_choice;
mod geometry;
mod half_plane;
mod input_check;
mod layout;
mod manoeuvres;
mod outcome;
mod plan;
#[allow(clippy::module_inception)]
mod planner;
mod problem;
mod restart;
mod scp;
mod screening;
mod seeding;
mod sparse;
mod status;
mod step_times;
mod subproblem;

pub use config::{LookAheadSettings, MAX_DT, PlannerConfig, RiskCost, ScpSettings};
pub use error::PlannerError;
pub use geometry::box_clearance;
pub(crate) use manoeuvres::manoeuvres;
pub use plan::Plan;
pub use planner::Planner;
pub use status::{FallbackKind, FallbackReason, ScpStatus};
pub use step_times::MAX_LOOK_AHEAD_PERIODS;
