//! The Clarabel instance of the SCP's convex subproblem: built once per layout around the
//! first linearisation (its sparsity pattern), then updated in place and solved.

use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

use super::ScpSettings;
use super::assembly::{Data, Linearisation, assemble};
use super::layout::Layout;
use super::problem::Problem;
use super::sparse::{Pattern, half_quadratic};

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

fn pair_steps<'p>(problem: &'p Problem<'_>) -> impl Iterator<Item = usize> + 'p {
    problem
        .pairs
        .iter()
        .map(|p| p.step)
        .chain(problem.slot_steps.iter().copied())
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
    /// The step of each exact pair, then of each half-plane slot: with the layout, what fixes
    /// the sparsity pattern.
    pair_steps: Vec<usize>,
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
            pair_steps: pair_steps(lin.problem).collect(),
            a_pat,
            p_pat,
            solver,
            data,
            nz,
        })
    }

    /// Whether this instance's pattern serves `problem`.
    pub fn fits(&self, problem: &Problem<'_>) -> bool {
        self.layout == problem.layout && self.pair_steps.iter().copied().eq(pair_steps(problem))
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
