//! The quadratic cost (19a): tracking, inputs and input rates, the risk cost on every margin
//! and the L1 penalty on every collision slack.

use super::super::RiskCost;
use super::{Data, Linearisation};

pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let cfg = pb.cfg;
    let l = pb.layout;
    let h = l.h;
    let qw = cfg.tracking_weight;
    for i in 1..=h {
        let r = pb.reference[i - 1];
        for (k, rk) in [r.x, r.y].into_iter().enumerate() {
            d.p.push(l.s(i, k), l.s(i, k), 2.0 * qw[k]);
            d.q[l.s(i, k)] += -2.0 * qw[k] * rk;
        }
    }
    let rw = cfg.input_weight;
    let rd = cfg.rate_weight(pb.obstacles.len());
    for i in 0..h {
        for k in 0..2 {
            let diag = 2.0 * rw[k]
                + if i > 0 { 2.0 * rd[k] } else { 0.0 }
                + if i + 1 < h { 2.0 * rd[k] } else { 0.0 };
            d.p.push(l.u(i, k), l.u(i, k), diag);
            if i + 1 < h {
                d.p.push(l.u(i, k), l.u(i + 1, k), -2.0 * rd[k]);
            }
        }
    }
    let rho = cfg.scp.slack_penalty;
    for p in 0..l.n_pairs() {
        match cfg.risk {
            RiskCost::Linear { weight, .. } => {
                d.p.push(l.alpha(p), l.alpha(p), 0.0);
                d.q[l.alpha(p)] = -weight;
            }
            RiskCost::Hinge {
                weight, desired, ..
            } => {
                d.p.push(l.alpha(p), l.alpha(p), 2.0 * weight);
                d.q[l.alpha(p)] = -2.0 * weight * desired;
            }
        }
        d.q[l.sigma(p)] = rho;
    }
}
