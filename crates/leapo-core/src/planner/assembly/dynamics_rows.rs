//! The linearised Euler dynamics as equality rows.

use super::{Data, Linearisation};

/// Structural nonzeros of the Euler step's state Jacobian besides its unit diagonal.
const JS_OFFDIAG: [(usize, usize); 5] = [(0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// s_{i+1} − J_s s_i − J_u u_i = f(s̄_i, ū_i) − J_s s̄_i − J_u ū_i (s_0 is fixed).
pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let l = pb.layout;
    let model = &pb.cfg.model;
    let it = lin.iterate;
    for i in 0..l.h {
        let s_bar = if i == 0 { pb.state0 } else { it.states[i - 1] };
        let u_bar = it.inputs[i];
        let dt = pb.cfg.dt_into(i + 1);
        let (js, ju) = model.euler_jacobians(&s_bar, &u_bar, dt);
        let f = model.step_euler(&s_bar, &u_bar, dt).to_vector();
        let uv = nalgebra::Vector2::new(u_bar.steer, u_bar.accel);
        let mut rhs = f - ju * uv;
        if i > 0 {
            rhs -= js * s_bar.to_vector();
        }
        for k in 0..4 {
            let row = l.dyn_row(i, k);
            d.a.push(row, l.s(i + 1, k), 1.0);
            if i > 0 {
                d.a.push(row, l.s(i, k), -js[(k, k)]);
            }
            d.b[row] = rhs[k];
        }
        if i > 0 {
            for (r, c) in JS_OFFDIAG {
                d.a.push(l.dyn_row(i, r), l.s(i, c), -js[(r, c)]);
            }
        }
        d.a.push(l.dyn_row(i, 2), l.u(i, 0), -ju[(2, 0)]);
        d.a.push(l.dyn_row(i, 3), l.u(i, 1), -ju[(3, 1)]);
    }
}
