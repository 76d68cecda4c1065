//! From the SCP's end to the plan that is returned: the optimiser's iterate when it meets the
//! margins; when it does not, braking if that violates them less; when the SCP failed, the
//! shifted previous plan (or braking without one).

use super::problem::{DynDuals, Iterate, Problem};
use super::scp::ScpEnd;
use super::{FallbackKind, FallbackReason, ScpStatus};

/// The plan's iterate, status and the dynamics multipliers of the next warm start. `start` is
/// the shifted previous plan, used when the SCP failed and `has_previous`.
pub(crate) fn resolve(
    problem: &Problem<'_>,
    end: ScpEnd,
    start: Iterate,
    has_previous: bool,
) -> (Iterate, ScpStatus, DynDuals) {
    let cfg = problem.cfg;
    match end {
        ScpEnd::Iterate {
            iterate,
            status,
            dyn_duals,
        } => {
            if iterate.max_violation <= cfg.scp.tol_violation {
                return (iterate, status, dyn_duals);
            }
            // Infeasible: the SCP is local, so check that braking does not violate the margins
            // less, and take whichever is less bad for safety.
            let brake = problem.iterate(problem.braking_inputs());
            let total = |it: &Iterate| -> f64 { it.pairs.iter().map(|p| p.violation).sum() };
            if total(&brake) < total(&iterate) - cfg.scp.tol_violation {
                let reason = FallbackReason::Infeasible {
                    max_violation: iterate.max_violation,
                };
                let kind = FallbackKind::Braking;
                (brake, ScpStatus::Fallback { reason, kind }, dyn_duals)
            } else {
                let max_violation = iterate.max_violation;
                (iterate, ScpStatus::Infeasible { max_violation }, dyn_duals)
            }
        }
        ScpEnd::Failed(reason) => {
            let (iterate, kind) = if has_previous {
                (start, FallbackKind::ShiftedPrevious)
            } else {
                (
                    problem.iterate(problem.braking_inputs()),
                    FallbackKind::Braking,
                )
            };
            (
                iterate,
                ScpStatus::Fallback { reason, kind },
                vec![Default::default(); cfg.steps()],
            )
        }
    }
}
