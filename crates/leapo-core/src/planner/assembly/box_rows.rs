//! Box rows of the speeds and inputs: their bounds intersected with the trust region.

use super::super::layout::Layout;
use super::{Data, Linearisation};

/// Trust-region scale of each state component (x, y, θ, v) and input component (β, e): a
/// radius of 1 lets v move 1 m/s, β 0.2 rad and e 1 m/s²; x and y (1 m) and θ (0.2 rad) have
/// no box rows, their scales only measure a step's size.
const STATE_SCALE: [f64; 4] = [1.0, 1.0, 0.2, 1.0];
const INPUT_SCALE: [f64; 2] = [0.2, 1.0];

/// Trust-region scale of primal variable `v`.
pub(crate) fn scale(layout: &Layout, v: usize) -> f64 {
    if v < 4 * layout.h {
        STATE_SCALE[v % 4]
    } else {
        INPUT_SCALE[(v - 4 * layout.h) % 2]
    }
}

/// The rows always contain the iterate, which keeps the subproblem feasible even when rounding
/// puts it a hair outside a bound.
pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let l = pb.layout;
    let h = l.h;
    let m = &pb.cfg.model;
    for (v, &x) in lin.x_bar.iter().enumerate().take(l.n_primal()) {
        let Some(k) = l.boxed(v) else { continue };
        let (lo, hi) = if v < 4 * h {
            pb.v_bounds[v / 4]
        } else if (v - 4 * h) % 2 == 0 {
            (-m.steer_max, m.steer_max)
        } else {
            (m.accel_min, m.accel_max)
        };
        let step = lin.radius * scale(&l, v);
        let upper = hi.min(x + step).max(x);
        let lower = lo.max(x - step).min(x);
        d.a.push(l.box_upper_row(k), v, 1.0);
        d.b[l.box_upper_row(k)] = upper;
        d.a.push(l.box_lower_row(k), v, -1.0);
        d.b[l.box_lower_row(k)] = -lower;
    }
}
