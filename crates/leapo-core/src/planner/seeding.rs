//! Seeds of the SCP at rest. Where the warm start stands still, the linearised dynamics give
//! steering no effect (θ changes by τ v tan β / L, zero at v = 0), so the subproblem cannot see
//! that turning and then accelerating pays: a robot parked facing away from its goal would never
//! start. The SCP then starts from the best of a fixed set of manoeuvre roll-outs instead, when
//! one has a lower merit (cost, cost-to-go and slack penalty) than the warm start.

use super::manoeuvres;
use super::problem::{Iterate, Problem};

/// Whether the robot stands still: its speed within one step of the largest acceleration or
/// braking from 0. (The warm start's plan may move later; that does not make the first steps'
/// linearisation less blind.)
fn at_rest(problem: &Problem<'_>) -> bool {
    let m = &problem.cfg.model;
    problem.state0.v.abs() <= m.accel_max.max(-m.accel_min) * problem.cfg.dt
}

/// The iterate the SCP starts from: a manoeuvre roll-out that beats `start` on the merit, when
/// seeding is on and the robot is at rest; otherwise `None` (start from `start`).
pub(crate) fn seed(problem: &Problem<'_>, start: &Iterate) -> Option<Iterate> {
    if !problem.cfg.look_ahead.seed_at_rest || !at_rest(problem) {
        return None;
    }
    manoeuvres(problem.cfg, problem.layout.h)
        .into_iter()
        .map(|inputs| problem.iterate(inputs))
        .filter(|it| it.merit < start.merit)
        .min_by(|a, b| a.merit.total_cmp(&b.merit))
}
