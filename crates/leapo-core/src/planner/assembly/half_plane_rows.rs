//! The rows of every half-plane slot's pair: σ >= 0, α's bounds, and the half-plane
//! n̄ᵀp − α + σ >= offset around the iterate (see [`HalfPlane`](super::super::half_plane::HalfPlane)).

use super::super::layout::half_plane_rows;
use super::{Data, Linearisation, Margin};

pub(super) fn push(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let l = pb.layout;
    let bounds = pb.cfg.risk.bounds();
    for (q, &h) in lin.iterate.slots.iter().enumerate() {
        let pair = &pb.half_planes[h];
        let margin = Margin {
            alpha: l.half_plane_alpha(q),
            sigma: l.half_plane_sigma(q),
            sigma_row: l.half_plane_row(q, half_plane_rows::SIGMA),
            upper_row: l.half_plane_row(q, half_plane_rows::ALPHA_UPPER),
            lower_row: l.half_plane_row(q, half_plane_rows::ALPHA_LOWER),
        };
        margin.push(d, bounds);
        let hp = pb.half_plane(pair, &lin.iterate.states);
        let row = l.half_plane_row(q, half_plane_rows::HALF_PLANE);
        d.a.push(row, l.s(pair.step, 0), -hp.normal.x);
        d.a.push(row, l.s(pair.step, 1), -hp.normal.y);
        d.a.push(row, margin.alpha, 1.0);
        d.a.push(row, margin.sigma, -1.0);
        d.b[row] = -hp.offset;
    }
}
