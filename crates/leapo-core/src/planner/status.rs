//! How a planning call ended: converged, iteration or time limits, infeasible, or a fallback
//! (and why).

use serde::{Deserialize, Serialize};

/// How a planning call ended. Every [`Plan`](super::Plan) carries one.
///
/// The first five are the optimiser's own plan; [`ScpStatus::Fallback`] is a replacement the
/// planner built because the optimiser produced nothing usable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ScpStatus {
    /// The predicted decrease or the step fell below tolerance, constraints satisfied.
    Converged,
    /// The iteration cap was reached; the plan is the last accepted iterate, constraints satisfied.
    MaxIterations,
    /// The time budget ran out; the plan is the last accepted iterate, constraints satisfied.
    TimeBudget,
    /// No acceptable step was found (trust region at its minimum, or a later subproblem failed);
    /// the plan is the last accepted iterate, constraints satisfied.
    Stalled,
    /// The optimiser's plan violates the collision constraints (the L1 slacks are nonzero at the
    /// end): no plan within the horizon keeps the required margin, and this one minimises the
    /// penalised violation. Not safe by the method's own guarantee.
    Infeasible {
        /// Largest shortfall of a margin α below its lower bound \[m\].
        max_violation: f64,
    },
    /// The optimiser produced nothing usable (or an infeasible plan worse than braking); the plan
    /// is a fallback.
    Fallback {
        /// Why the optimiser's output was not used.
        reason: FallbackReason,
        /// Which fallback the plan is.
        kind: FallbackKind,
    },
}

/// Why the planner fell back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FallbackReason {
    /// The first convex subproblem was not solved (Clarabel's status, e.g. `MaxIterations`).
    SolverFailed {
        /// Clarabel's status name.
        solver_status: String,
    },
    /// The time budget ran out before any step was accepted.
    TimeBudget,
    /// The optimiser's plan violated the margins (status would be `Infeasible`), and braking
    /// violates them less in total, so the braking plan was returned instead.
    Infeasible {
        /// The optimiser's largest margin shortfall \[m\].
        max_violation: f64,
    },
}

/// Which fallback plan was returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FallbackKind {
    /// The previous plan's inputs shifted by one step (last input repeated), re-rolled out from
    /// the current state with the Euler model.
    ShiftedPrevious,
    /// Steering 0 and the largest deceleration towards standstill (no reversing).
    Braking,
}

impl ScpStatus {
    /// A short stable name for reports and logs: `converged`, `max_iterations`, `time_budget`,
    /// `stalled`, `infeasible`, `fallback_shifted_previous` or `fallback_braking`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::MaxIterations => "max_iterations",
            Self::TimeBudget => "time_budget",
            Self::Stalled => "stalled",
            Self::Infeasible { .. } => "infeasible",
            Self::Fallback {
                kind: FallbackKind::ShiftedPrevious,
                ..
            } => "fallback_shifted_previous",
            Self::Fallback {
                kind: FallbackKind::Braking,
                ..
            } => "fallback_braking",
        }
    }

    /// Whether the plan is a fallback rather than the optimiser's.
    pub fn is_fallback(&self) -> bool {
        matches!(self, Self::Fallback { .. })
    }

    /// Whether the plan is the optimiser's and meets the collision constraints.
    pub fn ok(&self) -> bool {
        matches!(
            self,
            Self::Converged | Self::MaxIterations | Self::TimeBudget | Self::Stalled
        )
    }
}
