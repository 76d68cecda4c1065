//! The restart policy. The SCP is local: heading straight at an obstacle, the clearance has no
//! lateral gradient and it only brakes. When the first run ends infeasible, it is restarted from
//! hard swerves to either side, within what is left of the plan's subproblem budget, and the
//! least violating result is kept.

use std::time::Instant;

use super::problem::Problem;
use super::scp::{self, ScpEnd, ScpRun};
use super::subproblem::Subproblem;

/// Whether SCP outcome `a` is less bad than `b`: less total margin shortfall (beyond `tol`), then
/// lower merit. A failed run is never less bad.
fn less_bad(a: &ScpEnd, b: &ScpEnd, tol: f64) -> bool {
    match (a, b) {
        (ScpEnd::Iterate { iterate: x, .. }, ScpEnd::Iterate { iterate: y, .. }) => {
            let vx: f64 = x.pairs.iter().map(|p| p.violation).sum();
            let vy: f64 = y.pairs.iter().map(|p| p.violation).sum();
            vx < vy - tol || (vx <= vy + tol && x.merit < y.merit)
        }
        (ScpEnd::Iterate { .. }, ScpEnd::Failed(_)) => true,
        _ => false,
    }
}

/// `run` or, when it ended infeasible, the least bad of it and the swerve restarts; with the
/// subproblems used by all of them (starting from `run`'s).
pub(crate) fn with_swerve_restarts(
    problem: &Problem<'_>,
    mut run: ScpRun,
    solver: &mut Option<Subproblem>,
    deadline: Option<Instant>,
) -> (ScpRun, usize) {
    let cfg = problem.cfg;
    let total = cfg.scp.max_total_iterations;
    let mut iterations = run.iterations;
    let ScpEnd::Iterate { iterate, .. } = &run.end else {
        return (run, iterations);
    };
    if iterate.max_violation <= cfg.scp.tol_violation {
        return (run, iterations);
    }
    let radius = run.radius;
    for side in [1.0, -1.0] {
        let left = total - iterations;
        if left == 0 {
            break;
        }
        let alt = problem.iterate(problem.swerve_inputs(side));
        let restart = scp::run(
            problem,
            alt,
            vec![Default::default(); cfg.steps()],
            radius.max(cfg.scp.trust_init),
            cfg.scp.restart_iterations.min(left),
            solver,
            deadline,
        );
        iterations += restart.iterations;
        if less_bad(&restart.end, &run.end, cfg.scp.tol_violation) {
            run = restart;
        }
    }
    (run, iterations)
}
