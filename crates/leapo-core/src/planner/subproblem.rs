//! The convex subproblem of one SCP iteration and its Clarabel instance.
//!
//! Around the current iterate: dynamics linearised; (17) linearised in (θ, μ); the bilinear
//! μᵀE p of (18) linearised; ||Eᵀμ|| <= 1 kept as a second-order cone; a box trust region on
//! speeds and inputs merged with their bounds (positions and headings follow the inputs through
//! the dynamics rows; box rows on them too cost 11% of a subproblem's instructions and measured
//! no better); an L1-penalised slack on each collision row.

use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{Matrix3, SymmetricEigen};

use super::ScpSettings;
use super::layout::{Layout, pair_rows};
use super::problem::{Iterate, Problem};
use super::sparse::{Pattern, Triplets, half_quadratic};

/// Trust-region scale of each state component (x, y, θ, v) and input component (β, e): a
/// radius of 1 lets v move 1 m/s, β 0.2 rad and e 1 m/s²; x and y (1 m) and θ (0.2 rad) have
/// no box rows, their scales only measure a step's size.
const STATE_SCALE: [f64; 4] = [1.0, 1.0, 0.2, 1.0];
const INPUT_SCALE: [f64; 2] = [0.2, 1.0];

/// Structural nonzeros of the Euler step's state Jacobian besides its unit diagonal.
const JS_OFFDIAG: [(usize, usize); 5] = [(0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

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
struct Data {
    a: Triplets,
    p: Triplets,
    q: Vec<f64>,
    b: Vec<f64>,
}

/// Trust-region scale of primal variable `v`.
pub(crate) fn scale(layout: &Layout, v: usize) -> f64 {
    if v < 4 * layout.h {
        STATE_SCALE[v % 4]
    } else {
        INPUT_SCALE[(v - 4 * layout.h) % 2]
    }
}

fn psd_projection(h: Matrix3<f64>) -> Matrix3<f64> {
    let eig = SymmetricEigen::new(h);
    let d = eig.eigenvalues.map(|e| e.max(0.0));
    eig.eigenvectors * Matrix3::from_diagonal(&d) * eig.eigenvectors.transpose()
}

fn assemble(lin: &Linearisation<'_>, d: &mut Data) {
    let pb = lin.problem;
    let cfg = pb.cfg;
    let l = pb.layout;
    let (h, dt) = (l.h, cfg.dt);
    let model = &cfg.model;
    let it = lin.iterate;
    let xb = lin.x_bar;
    d.a.clear();
    d.p.clear();
    d.q.clear();
    d.q.resize(l.n_vars(), 0.0);
    d.b.clear();
    d.b.resize(l.n_rows(), 0.0);

    // Dynamics: s_{i+1} − J_s s_i − J_u u_i = f(s̄_i, ū_i) − J_s s̄_i − J_u ū_i (s_0 is fixed).
    for i in 0..h {
        let s_bar = if i == 0 { pb.state0 } else { it.states[i - 1] };
        let u_bar = it.inputs[i];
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

    // Box rows: bounds intersected with the trust region, always containing the iterate (which
    // keeps the subproblem feasible even when rounding puts it a hair outside a bound).
    let m = model;
    for (v, &x) in xb.iter().enumerate().take(l.n_primal()) {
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

    // Collision pairs.
    let (alpha_lo, alpha_hi) = cfg.risk.bounds();
    let shape_b = cfg.shape.facet_offsets();
    for (j, obs) in pb.obstacles.iter().enumerate() {
        for i in 1..=h {
            let p = l.pair(j, i);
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
            d.a.push(l.pair_row(p, pair_rows::SIGMA), l.sigma(p), -1.0);
            d.a.push(l.pair_row(p, pair_rows::ALPHA_UPPER), l.alpha(p), 1.0);
            d.b[l.pair_row(p, pair_rows::ALPHA_UPPER)] = alpha_hi;
            d.a.push(l.pair_row(p, pair_rows::ALPHA_LOWER), l.alpha(p), -1.0);
            d.b[l.pair_row(p, pair_rows::ALPHA_LOWER)] = -alpha_lo;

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

    // Cost. Tracking.
    let qw = cfg.tracking_weight;
    for i in 1..=h {
        let r = pb.reference[i - 1];
        for (k, rk) in [r.x, r.y].into_iter().enumerate() {
            d.p.push(l.s(i, k), l.s(i, k), 2.0 * qw[k]);
            d.q[l.s(i, k)] += -2.0 * qw[k] * rk;
        }
    }
    // Inputs and input rates.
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
    // Risk and slack penalty.
    let rho = cfg.scp.slack_penalty;
    for p in 0..l.n_pairs() {
        match cfg.risk {
            super::RiskCost::Linear { weight, .. } => {
                d.p.push(l.alpha(p), l.alpha(p), 0.0);
                d.q[l.alpha(p)] = -weight;
            }
            super::RiskCost::Hinge {
                weight, desired, ..
            } => {
                d.p.push(l.alpha(p), l.alpha(p), 2.0 * weight);
                d.q[l.alpha(p)] = -2.0 * weight * desired;
            }
        }
        d.q[l.sigma(p)] = rho;
    }
    // Second-order term of the dynamics: −Σ_k z_ik ∇²f_k in (θ_i, v_i, β_i), PSD-projected, as
    // ½ (x − x̄)ᵀ H (x − x̄). For i = 0 only β_0 is free.
    for i in 0..h {
        let s_bar = if i == 0 { pb.state0 } else { it.states[i - 1] };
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

fn cones(l: &Layout) -> Vec<SupportedConeT<f64>> {
    let mut c = vec![
        SupportedConeT::ZeroConeT(l.n_zero()),
        SupportedConeT::NonnegativeConeT(l.n_nonneg()),
    ];
    c.extend((0..l.n_pairs()).map(|_| SupportedConeT::SecondOrderConeT(3)));
    c
}

fn settings(s: &ScpSettings) -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        max_iter: s.solver_max_iter,
        tol_gap_abs: s.solver_tolerance,
        tol_gap_rel: s.solver_tolerance,
        tol_feas: s.solver_tolerance,
        iterative_refinement_enable: s.solver_refinement,
        ..DefaultSettings::default()
    }
}

/// A solved subproblem.
pub(crate) struct Solution {
    pub x: Vec<f64>,
    /// Multipliers of the dynamics rows, per step.
    pub dyn_duals: Vec<nalgebra::Vector4<f64>>,
    /// Subproblem objective at the iterate minus at the solution (>= 0 up to solver accuracy).
    pub predicted_decrease: f64,
}

/// A subproblem with a fixed pattern and its Clarabel instance.
pub(crate) struct Subproblem {
    layout: Layout,
    a_pat: Pattern,
    p_pat: Pattern,
    solver: DefaultSolver<f64>,
    data: Data,
    nz: Vec<f64>,
}

impl Subproblem {
    /// Builds the pattern and the solver around `lin`.
    pub fn new(lin: &Linearisation<'_>, s: &ScpSettings) -> Result<Self, String> {
        let l = lin.problem.layout;
        let mut data = Data::default();
        assemble(lin, &mut data);
        let a_pat = Pattern::new(l.n_rows(), l.n_vars(), &data.a);
        let p_pat = Pattern::new(l.n_vars(), l.n_vars(), &data.p);
        let mut nz = Vec::new();
        a_pat.values(&data.a, &mut nz);
        let a = a_pat.matrix(nz.clone());
        p_pat.values(&data.p, &mut nz);
        let p = p_pat.matrix(nz.clone());
        let solver = DefaultSolver::new(&p, &data.q, &a, &data.b, &cones(&l), settings(s))
            .map_err(|e| format!("setup: {e}"))?;
        Ok(Self {
            layout: l,
            a_pat,
            p_pat,
            solver,
            data,
            nz,
        })
    }

    /// Whether this instance serves problems with `layout`.
    pub fn fits(&self, layout: &Layout) -> bool {
        self.layout == *layout
    }

    /// Re-assembles around `lin` (same pattern) and updates the solver's data in place.
    pub fn update(&mut self, lin: &Linearisation<'_>) -> Result<(), String> {
        assemble(lin, &mut self.data);
        if !(self.a_pat.matches(&self.data.a) && self.p_pat.matches(&self.data.p)) {
            return Err("sparsity pattern changed".into());
        }
        self.a_pat.values(&self.data.a, &mut self.nz);
        self.solver
            .update_A(&self.nz)
            .map_err(|e| format!("update A: {e}"))?;
        self.p_pat.values(&self.data.p, &mut self.nz);
        self.solver
            .update_P(&self.nz)
            .map_err(|e| format!("update P: {e}"))?;
        self.solver
            .update_q(&self.data.q)
            .map_err(|e| format!("update q: {e}"))?;
        self.solver
            .update_b(&self.data.b)
            .map_err(|e| format!("update b: {e}"))?;
        Ok(())
    }

    fn objective(&self, x: &[f64]) -> f64 {
        half_quadratic(&self.data.p, x) + self.data.q.iter().zip(x).map(|(a, b)| a * b).sum::<f64>()
    }

    /// Solves the current data. `Err` carries Clarabel's status name when it is not
    /// `Solved`/`AlmostSolved` or the solution is not finite.
    pub fn solve(&mut self, x_bar: &[f64]) -> Result<Solution, String> {
        self.solver.solve();
        let sol = &self.solver.solution;
        if !matches!(
            sol.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) {
            return Err(format!("{:?}", sol.status));
        }
        if !sol.x.iter().chain(&sol.z).all(|v| v.is_finite()) {
            return Err("NonFiniteSolution".into());
        }
        let l = self.layout;
        let dyn_duals = (0..l.h)
            .map(|i| nalgebra::Vector4::from_fn(|k, _| sol.z[l.dyn_row(i, k)]))
            .collect();
        let x = sol.x.clone();
        let predicted_decrease = self.objective(x_bar) - self.objective(&x);
        Ok(Solution {
            x,
            dyn_duals,
            predicted_decrease,
        })
    }
}
