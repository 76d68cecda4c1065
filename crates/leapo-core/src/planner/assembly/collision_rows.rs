//! The rows of every (obstacle, step) pair: (17) linearised, sign rows, α bounds, (18)
//! linearised with its slack, and the cone ||Eᵀμ|| <= 1.

use super::super::layout::pair_rows;
use super::{Data, Linearisation, Margin};

pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let cfg = pb.cfg;
    let l = pb.layout;
    let it = lin.iterate;
    let bounds = cfg.risk.bounds();
    let shape_b = cfg.shape.facet_offsets();
    for (p, pair) in pb.pairs.iter().enumerate() {
        let obs = &pb.obstacles[pair.obstacle];
        let i = pair.step;
        let ps = &it.pairs[p];
        let s_bar = it.states[i - 1];
        let (sin, cos) = s_bar.theta.sin_cos();
        let w = ps.normal;
        // (17): Aᵀλ + R̄ᵀEᵀμ + (R̄′ᵀ w̄)(θ − θ̄) = 0.
        let g0 = -sin * w.x + cos * w.y;
        let g1 = -cos * w.x - sin * w.y;
        let r0 = l.eq_row(p, 0);
        let r1 = l.eq_row(p, 1);
        d.a.push(r0, l.lam(p, 0), 1.0);
        d.a.push(r0, l.lam(p, 1), -1.0);
        d.a.push(r1, l.lam(p, 2), 1.0);
        d.a.push(r1, l.lam(p, 3), -1.0);
        for (k, (c0, c1)) in [(cos, -sin), (-cos, sin), (sin, cos), (-sin, -cos)]
            .into_iter()
            .enumerate()
        {
            d.a.push(r0, l.mu(p, k), c0);
            d.a.push(r1, l.mu(p, k), c1);
        }
        d.a.push(r0, l.s(i, 2), g0);
        d.a.push(r1, l.s(i, 2), g1);
        d.b[r0] = g0 * s_bar.theta;
        d.b[r1] = g1 * s_bar.theta;

        // Sign rows and α bounds.
        for k in 0..4 {
            d.a.push(l.pair_row(p, pair_rows::LAMBDA + k), l.lam(p, k), -1.0);
            d.a.push(l.pair_row(p, pair_rows::MU + k), l.mu(p, k), -1.0);
        }
        let margin = Margin {
            alpha: l.alpha(p),
            sigma: l.sigma(p),
            sigma_row: l.pair_row(p, pair_rows::SIGMA),
            upper_row: l.pair_row(p, pair_rows::ALPHA_UPPER),
            lower_row: l.pair_row(p, pair_rows::ALPHA_LOWER),
        };
        margin.push(d, bounds);

        // (18) linearised: w̄ᵀp + μᵀ(E(p̄ − c) − d) − λᵀb − α + σ >= c_r + w̄ᵀp̄.
        let c = obs.centers[i - 1];
        let hw = obs.half_widths[i - 1];
        let dx = s_bar.x - c.x;
        let dy = s_bar.y - c.y;
        let e = [dx - hw.x, -dx - hw.x, dy - hw.y, -dy - hw.y];
        let row = l.pair_row(p, pair_rows::COLLISION);
        d.a.push(row, l.s(i, 0), -w.x);
        d.a.push(row, l.s(i, 1), -w.y);
        for k in 0..4 {
            d.a.push(row, l.mu(p, k), -e[k]);
            d.a.push(row, l.lam(p, k), shape_b[k]);
        }
        d.a.push(row, l.alpha(p), 1.0);
        d.a.push(row, l.sigma(p), -1.0);
        d.b[row] = -(obs.radius + w.x * s_bar.x + w.y * s_bar.y);

        // ||Eᵀμ|| <= 1: the cone slack is (1, μ_0 − μ_1, μ_2 − μ_3).
        d.b[l.soc_row(p, 0)] = 1.0;
        d.a.push(l.soc_row(p, 1), l.mu(p, 0), -1.0);
        d.a.push(l.soc_row(p, 1), l.mu(p, 1), 1.0);
        d.a.push(l.soc_row(p, 2), l.mu(p, 2), -1.0);
        d.a.push(l.soc_row(p, 2), l.mu(p, 3), 1.0);
    }
}
