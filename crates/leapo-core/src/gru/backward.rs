//! The reverse pass of backpropagation through time (BPTT) for [`GruNetwork`].

use nalgebra::Vector2;

use super::{BpttWorkspace, GruNetwork};

impl GruNetwork {
    /// Reverse pass of BPTT over the activations stored in `ws`.
    pub(super) fn backward(
        &self,
        ws: &mut BpttWorkspace,
        inputs: &[Vector2<f64>],
        targets: &[Vector2<f64>],
        inv_n: f64,
        grad: &mut [f64],
    ) {
        let (hs, ds) = (self.hidden, self.dense);
        let l = &self.layout;
        let p = &self.params;
        let (u_ru, u_c, w_d, w_o) = (
            &p[l.u_ru()],
            &p[l.u_c.clone()],
            &p[l.w_d.clone()],
            &p[l.w_o.clone()],
        );
        // The layout order is fixed, so one chain of splits yields every block.
        let (g_wx, rest) = grad.split_at_mut(l.w_x().len());
        let (g_uru, rest) = rest.split_at_mut(l.u_ru().len());
        let (g_uc, rest) = rest.split_at_mut(l.u_c.len());
        let (g_b, rest) = rest.split_at_mut(l.b_x().len());
        let (g_wd, rest) = rest.split_at_mut(l.w_d.len());
        let (g_bd, rest) = rest.split_at_mut(l.b_d.len());
        let (g_wo, g_bo) = rest.split_at_mut(l.w_o.len());

        let BpttWorkspace {
            h: hist,
            r,
            u,
            c,
            d,
            y,
            q,
            dh,
            dhp,
            dq,
            da,
            dd,
            ..
        } = ws;
        dh.fill(0.0);
        for k in (0..inputs.len()).rev() {
            let x = [inputs[k].x, inputs[k].y];
            let hp = &hist[k * hs..(k + 1) * hs];
            let h = &hist[(k + 1) * hs..(k + 2) * hs];
            let gates = k * hs..(k + 1) * hs;
            let (r, u, c) = (&r[gates.clone()], &u[gates.clone()], &c[gates]);
            let d = &d[k * ds..(k + 1) * ds];

            // Output layer.
            let dy = [
                2.0 * inv_n * (y[k][0] - targets[k].x),
                2.0 * inv_n * (y[k][1] - targets[k].y),
            ];
            for (o, &dyo) in dy.iter().enumerate() {
                g_bo[o] += dyo;
                axpy(&mut g_wo[o * ds..(o + 1) * ds], dyo, d);
            }
            // Dense layer: dd = (W_oᵀ dy) ⊙ (1 − d²).
            for j in 0..ds {
                dd[j] = (w_o[j] * dy[0] + w_o[ds + j] * dy[1]) * (1.0 - d[j] * d[j]);
            }
            for (j, &ddj) in dd.iter().enumerate() {
                g_bd[j] += ddj;
                outer_and_transpose(
                    &mut g_wd[j * hs..(j + 1) * hs],
                    h,
                    dh,
                    &w_d[j * hs..(j + 1) * hs],
                    ddj,
                );
            }

            // Blend h = hp + u ⊙ (c − hp), then candidate and gates.
            let (da_ru, da_c) = da.split_at_mut(2 * hs);
            let (da_r, da_u) = da_ru.split_at_mut(hs);
            for i in 0..hs {
                da_c[i] = dh[i] * u[i] * (1.0 - c[i] * c[i]);
                da_u[i] = dh[i] * (c[i] - hp[i]) * u[i] * (1.0 - u[i]);
                dhp[i] = dh[i] * (1.0 - u[i]);
                q[i] = r[i] * hp[i];
            }
            dq.fill(0.0);
            for (i, &dai) in da_c.iter().enumerate() {
                outer_and_transpose(
                    &mut g_uc[i * hs..(i + 1) * hs],
                    q,
                    dq,
                    &u_c[i * hs..(i + 1) * hs],
                    dai,
                );
            }
            for i in 0..hs {
                da_r[i] = dq[i] * hp[i] * r[i] * (1.0 - r[i]);
                dhp[i] += dq[i] * r[i];
            }
            for (i, &dai) in da.iter().enumerate() {
                g_b[i] += dai;
                g_wx[2 * i] += dai * x[0];
                g_wx[2 * i + 1] += dai * x[1];
            }
            for (i, &dai) in da[..2 * hs].iter().enumerate() {
                outer_and_transpose(
                    &mut g_uru[i * hs..(i + 1) * hs],
                    hp,
                    dhp,
                    &u_ru[i * hs..(i + 1) * hs],
                    dai,
                );
            }
            std::mem::swap(dh, dhp);
        }
    }
}

/// For one matrix row w_i and its output gradient δ_i: the weight gradient
/// row g_i ← g_i + δ_i v (v the layer input) and the input gradient
/// e ← e + δ_i w_i, fused into one pass over the row.
fn outer_and_transpose(g: &mut [f64], v: &[f64], e: &mut [f64], w: &[f64], delta: f64) {
    for (((gj, &vj), ej), &wj) in g.iter_mut().zip(v).zip(e.iter_mut()).zip(w) {
        *gj += delta * vj;
        *ej += delta * wj;
    }
}

/// y ← y + α x.
fn axpy(y: &mut [f64], alpha: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}
