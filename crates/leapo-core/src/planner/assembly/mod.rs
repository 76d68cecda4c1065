//! Assembly of one SCP iteration's convex subproblem around the current iterate: its rows
//! (dynamics, boxes, collision pairs) and its quadratic cost, in a fixed generation order so
//! that the sparsity pattern never changes.
//!
//! Around the current iterate: dynamics linearised; (17) linearised in (θ, μ); the bilinear
//! μᵀE p of (18) linearised; ||Eᵀμ|| <= 1 kept as a second-order cone; a box trust region on
//! speeds and inputs merged with their bounds (positions and headings follow the inputs through
//! the dynamics rows; box rows on them too cost 11% of a subproblem's instructions and measured
//! no better); an L1-penalised slack on each collision row; one linear half-plane row, with its
//! own margin and slack, per half-plane slot: at most M per step, for the step's half-plane pairs
//! nearest at the iterate.

mod box_rows;
mod collision_rows;
mod cost;
mod curvature;
mod dynamics_rows;
mod half_plane_rows;

pub(crate) use box_rows::scale;

use super::problem::{Iterate, Problem};
use super::sparse::Triplets;

/// Everything the subproblem is built around.
pub(crate) struct Linearisation<'a> {
    pub problem: &'a Problem<'a>,
    pub iterate: &'a Iterate,
    pub x_bar: &'a [f64],
    pub radius: f64,
    pub dyn_duals: &'a [nalgebra::Vector4<f64>],
    pub second_order: bool,
}

/// A subproblem's data in generation order.
#[derive(Default)]
pub(crate) struct Data {
    pub a: Triplets,
    pub p: Triplets,
    pub q: Vec<f64>,
    pub b: Vec<f64>,
}

/// Where a pair's margin α and slack σ live, and the rows σ >= 0 and α's two bounds.
struct Margin {
    alpha: usize,
    sigma: usize,
    sigma_row: usize,
    upper_row: usize,
    lower_row: usize,
}

impl Margin {
    /// Pushes σ >= 0 and α ∈ [lower, upper].
    fn push(&self, d: &mut Data, (lower, upper): (f64, f64)) {
        d.a.push(self.sigma_row, self.sigma, -1.0);
        d.a.push(self.upper_row, self.alpha, 1.0);
        d.b[self.upper_row] = upper;
        d.a.push(self.lower_row, self.alpha, -1.0);
        d.b[self.lower_row] = -lower;
    }
}

/// Fills `d` with the subproblem around `lin`; the order of the blocks is the pattern's.
pub(crate) fn assemble(lin: &Linearisation<'_>, d: &mut Data) {
    let l = lin.problem.layout;
    d.a.clear();
    d.p.clear();
    d.q.clear();
    d.q.resize(l.n_vars(), 0.0);
    d.b.clear();
    d.b.resize(l.n_rows(), 0.0);
    dynamics_rows::push(lin, d);
    box_rows::push(lin, d);
    collision_rows::push(lin, d);
    half_plane_rows::push(lin, d);
    cost::push(lin, d);
    curvature::push(lin, d);
}
