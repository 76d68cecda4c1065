//! The quadratic cost (19a): tracking, inputs and input rates, the risk cost on every margin
//! and the L1 penalty on every collision slack (exact and half-plane pairs alike); and the local model of the cost-to-go of s_H.

use super::super::RiskCost;
use super::{Data, Linearisation};

pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let cfg = pb.cfg;
    let l = pb.layout;
    let h = l.h;
    let qw = cfg.tracking_weight;
    // Every term is a time integral's share of its step: tracking, inputs and risk weigh
    // τ_i / τ, an input change weighs τ over the time between the two inputs' midpoints.
    for i in 1..=h {
        let r = pb.reference[i - 1];
        let w = cfg.step_weight(i);
        for (k, rk) in [r.x, r.y].into_iter().enumerate() {
            d.p.push(l.s(i, k), l.s(i, k), 2.0 * w * qw[k]);
            d.q[l.s(i, k)] += -2.0 * w * qw[k] * rk;
        }
    }
    let rw = cfg.input_weight;
    let rd = cfg.rate_weight(pb.obstacles.len());
    let rate = |i: usize| cfg.change_weight(i);
    for i in 0..h {
        for k in 0..2 {
            let diag = 2.0 * rw[k] * cfg.step_weight(i + 1)
                + if i > 0 { 2.0 * rd[k] * rate(i) } else { 0.0 }
                + if i + 1 < h {
                    2.0 * rd[k] * rate(i + 1)
                } else {
                    0.0
                };
            d.p.push(l.u(i, k), l.u(i, k), diag);
            if i + 1 < h {
                d.p.push(l.u(i, k), l.u(i + 1, k), -2.0 * rd[k] * rate(i + 1));
            }
        }
    }
    // The cost-to-go's model in (x, y, θ) of s_H, as g (x − x̄) + ½ (x − x̄)ᵀ C (x − x̄); its
    // entries are pushed (zeros without one) so that the pattern does not depend on it.
    let end = [l.s(h, 0), l.s(h, 1), l.s(h, 2)];
    let model = pb
        .cost_to_go
        .as_ref()
        .zip(lin.iterate.states.last())
        .map(|(c2g, s)| c2g.model(s));
    for r in 0..3 {
        for c in r..3 {
            let v = model.as_ref().map_or(0.0, |m| m.curvature[(r, c)]);
            d.p.push(end[r], end[c], v);
        }
        if let Some(m) = &model {
            let cx: f64 = (0..3)
                .map(|c| m.curvature[(r, c)] * lin.x_bar[end[c]])
                .sum();
            d.q[end[r]] += m.gradient[r] - cx;
        }
    }
    let rho = cfg.scp.slack_penalty;
    let exact = (0..l.n_pairs()).map(|p| (l.alpha(p), l.sigma(p), pb.pairs[p].step));
    let half_planes = (0..l.half_planes).map(|q| {
        let step = pb.slot_steps[q];
        (l.half_plane_alpha(q), l.half_plane_sigma(q), step)
    });
    for (alpha, sigma, step) in exact.chain(half_planes) {
        let w = cfg.step_weight(step);
        match cfg.risk {
            RiskCost::Linear { weight, .. } => {
                d.p.push(alpha, alpha, 0.0);
                d.q[alpha] = -weight * w;
            }
            RiskCost::Hinge {
                weight, desired, ..
            } => {
                d.p.push(alpha, alpha, 2.0 * weight * w);
                d.q[alpha] = -2.0 * weight * desired * w;
            }
        }
        d.q[sigma] = rho;
    }
}
