//! The second-order term of the dynamics, which makes the SCP's steps SQP-like.

use nalgebra::{Matrix3, SymmetricEigen};

use super::{Data, Linearisation};

fn psd_projection(h: Matrix3<f64>) -> Matrix3<f64> {
    let eig = SymmetricEigen::new(h);
    let d = eig.eigenvalues.map(|e| e.max(0.0));
    eig.eigenvectors * Matrix3::from_diagonal(&d) * eig.eigenvectors.transpose()
}

/// −Σ_k z_ik ∇²f_k in (θ_i, v_i, β_i), PSD-projected, as ½ (x − x̄)ᵀ H (x − x̄). For i = 0 only
/// β_0 is free.
pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let l = pb.layout;
    let model = &pb.cfg.model;
    let it = lin.iterate;
    let xb = lin.x_bar;
    for i in 0..l.h {
        let s_bar = if i == 0 { pb.state0 } else { it.states[i - 1] };
        let dt = pb.cfg.dt_into(i + 1);
        let z = lin.dyn_duals.get(i).copied().unwrap_or_default();
        let hm = if lin.second_order {
            -model.euler_weighted_hessian(&s_bar, &it.inputs[i], dt, &z)
        } else {
            Matrix3::zeros()
        };
        if i == 0 {
            let hb = hm[(2, 2)].max(0.0);
            d.p.push(l.u(0, 0), l.u(0, 0), hb);
            d.q[l.u(0, 0)] -= hb * xb[l.u(0, 0)];
            continue;
        }
        let hm = psd_projection(hm);
        let idx = [l.s(i, 2), l.s(i, 3), l.u(i, 0)];
        for r in 0..3 {
            for c in r..3 {
                d.p.push(idx[r], idx[c], hm[(r, c)]);
            }
            let hx: f64 = (0..3).map(|c| hm[(r, c)] * xb[idx[c]]).sum();
            d.q[idx[r]] -= hx;
        }
    }
}
