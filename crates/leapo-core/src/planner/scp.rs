//! The sequential convex program: solve a subproblem, roll its inputs out with the true
//! dynamics, accept or reject on the true merit, adapt the trust radius, stop on small
//! predicted decrease, small actual decrease or small step.

use std::time::Instant;

use super::ScpStatus;
use super::assembly::{Linearisation, scale};
use super::layout::Layout;
use super::problem::{DynDuals, Iterate, Problem};
use super::subproblem::Subproblem;

/// What the SCP ended with.
pub(crate) enum ScpEnd {
    /// The optimiser's iterate (its status not yet checked for infeasibility).
    Iterate {
        iterate: Iterate,
        status: ScpStatus,
        dyn_duals: DynDuals,
    },
    /// Nothing usable: the caller falls back.
    Failed(super::FallbackReason),
}

/// One SCP run.
pub(crate) struct ScpRun {
    pub end: ScpEnd,
    pub iterations: usize,
    pub radius: f64,
}

/// Largest scaled step between two subproblem vectors over the states and inputs.
fn scaled_step(layout: &Layout, a: &[f64], b: &[f64]) -> f64 {
    (0..layout.n_primal())
        .map(|v| (a[v] - b[v]).abs() / scale(layout, v))
        .fold(0.0, f64::max)
}

/// Runs the SCP from `start`, at most `max_iterations` subproblems, none begun after
/// `deadline`. `cache` holds the solver for this layout (built on first use).
pub(crate) fn run(
    problem: &Problem<'_>,
    start: Iterate,
    mut dyn_duals: DynDuals,
    mut radius: f64,
    max_iterations: usize,
    cache: &mut Option<Subproblem>,
    deadline: Option<Instant>,
) -> ScpRun {
    let s = &problem.cfg.scp;
    let layout = problem.layout;
    let mut it = start;
    let mut accepted = 0usize;
    let mut iterations = 0usize;
    let mut status = ScpStatus::MaxIterations;
    let mut failure = None;
    while iterations < max_iterations {
        if deadline.is_some_and(|d| Instant::now() >= d) {
            status = ScpStatus::TimeBudget;
            if accepted == 0 {
                failure = Some(super::FallbackReason::TimeBudget);
            }
            break;
        }
        let x_bar = problem.to_vector(&it);
        let lin = Linearisation {
            problem,
            iterate: &it,
            x_bar: &x_bar,
            radius,
            dyn_duals: &dyn_duals,
            second_order: s.second_order,
        };
        let ready = match cache {
            Some(sp) if sp.fits(problem) => sp.update(&lin),
            _ => Subproblem::new(&lin, s).map(|sp| {
                *cache = Some(sp);
            }),
        };
        iterations += 1;
        let solved = match (ready, cache.as_mut()) {
            (Ok(()), Some(sp)) => sp.solve(&x_bar),
            (Err(e), _) => Err(e),
            (Ok(()), None) => Err("no solver".into()),
        };
        let sol = match solved {
            Ok(sol) => sol,
            Err(solver_status) => {
                if accepted == 0 {
                    failure = Some(super::FallbackReason::SolverFailed { solver_status });
                } else {
                    status = ScpStatus::Stalled;
                }
                break;
            }
        };
        let cand = problem.iterate(problem.inputs_of(&sol.x));
        let pred = sol.predicted_decrease;
        let actual = it.merit - cand.merit;
        let step = scaled_step(&layout, &sol.x, &x_bar);
        // A small predicted decrease means convergence only when the trust region did not cut
        // the step: a radius shrunk in earlier periods (it is kept between them) otherwise
        // predicts little forever, and a robot at rest would never start again.
        let bound = step >= 0.99 * radius && radius < s.trust_max;
        if pred <= s.tol_decrease * (1.0 + it.merit.abs()) && !bound {
            // The model sees nothing left to gain; keep the candidate only if it is no worse.
            if actual >= 0.0 {
                it = cand;
                dyn_duals = sol.dyn_duals;
            }
            status = ScpStatus::Converged;
            break;
        }
        let ratio = actual / pred;
        if bound && pred <= s.tol_decrease * (1.0 + it.merit.abs()) {
            // Cut by the trust region: take the step if it is no worse, and widen the region.
            if actual >= 0.0 {
                it = cand;
                dyn_duals = sol.dyn_duals;
                accepted += 1;
            }
            radius = (2.0 * radius).min(s.trust_max);
            continue;
        }
        if ratio >= s.accept_ratio {
            // An accepted step that gained next to nothing: a further subproblem would only
            // confirm it (measured: 3-6% fewer subproblems, fewer infeasible ends).
            let small_gain = actual <= s.tol_decrease * (1.0 + it.merit.abs());
            it = cand;
            dyn_duals = sol.dyn_duals;
            accepted += 1;
            if ratio > 0.75 && step >= 0.99 * radius {
                radius = (2.0 * radius).min(s.trust_max);
            } else if ratio < 0.25 {
                radius = (0.5 * radius).max(s.trust_min);
            }
            if step <= s.tol_step || small_gain {
                status = ScpStatus::Converged;
                break;
            }
        } else {
            // Shrink below the rejected step so that the next model is trusted less than it.
            radius = 0.5 * radius.min(step.max(s.trust_min));
            if radius < s.trust_min {
                radius = s.trust_min;
                status = ScpStatus::Stalled;
                break;
            }
        }
    }
    let end = match failure {
        Some(reason) => ScpEnd::Failed(reason),
        None => ScpEnd::Iterate {
            iterate: it,
            status,
            dyn_duals,
        },
    };
    ScpRun {
        end,
        iterations,
        radius,
    }
}
