//! The planner: one sequential convex program per control period, warm-started from the last
//! plan, with its fallbacks.

use std::fmt;
use std::time::{Duration, Instant};

use nalgebra::Vector2;

use super::input_check::check_input;
use super::problem::{DynDuals, Problem, shift};
use super::scp;
use super::subproblem::Subproblem;
use super::{Plan, PlannerConfig, PlannerError, outcome, restart, seeding};
use crate::chance::InflatedObstacle;
use crate::robot::{RobotInput, RobotState};

/// What the next call starts from: the last returned plan's inputs and dynamics multipliers.
#[derive(Debug, Clone)]
struct WarmStart {
    inputs: Vec<RobotInput>,
    dyn_duals: DynDuals,
}

/// The LEAP-O trajectory planner: one sequential convex program per control period.
///
/// It keeps, between calls, one Clarabel instance per count of exact (obstacle, step) pairs
/// (built on first use, updated in place, rebuilt when the steps of the pairs or the half-plane
/// pairs change), the last plan for warm starting and for the fallback, and the trust radius.
///
/// ```
/// use leapo_core::{
///     chance::InflatedObstacle,
///     planner::{Planner, PlannerConfig},
///     robot::RobotState,
/// };
/// use nalgebra::Vector2;
///
/// let config = PlannerConfig::default();
/// let (h, dt) = (config.horizon, config.dt);
/// let mut planner = Planner::new(config)?;
/// // At 5 m/s along y = 0, a still obstacle 30 m ahead at y = 3.
/// let state = RobotState::new(0.0, 0.0, 0.0, 5.0);
/// let reference: Vec<_> = (1..=h).map(|i| Vector2::new(5.0 * i as f64 * dt, 0.0)).collect();
/// let obstacle = InflatedObstacle::stationary(Vector2::new(30.0, 3.0), 0.5, h);
/// let plan = planner.plan(&state, &reference, &[obstacle])?;
/// assert_eq!(plan.states.len(), h);
/// assert!(plan.ok() && !plan.is_fallback());
/// assert!(plan.min_clearance() > 0.0);
/// # Ok::<(), leapo_core::planner::PlannerError>(())
/// ```
pub struct Planner {
    config: PlannerConfig,
    solvers: Vec<Option<Subproblem>>,
    warm: Option<WarmStart>,
    radius: f64,
}

impl fmt::Debug for Planner {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Planner")
            .field("config", &self.config)
            .field("warm_start", &self.warm.is_some())
            .field("radius", &self.radius)
            .finish_non_exhaustive()
    }
}

impl Planner {
    /// A planner with `config`.
    ///
    /// # Errors
    /// [`PlannerError::InvalidSetting`] naming the bad field.
    pub fn new(config: PlannerConfig) -> Result<Self, PlannerError> {
        config.validate()?;
        Ok(Self {
            radius: config.scp.trust_init,
            config,
            solvers: Vec::new(),
            warm: None,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// Forgets the warm start (previous plan, multipliers, trust radius); the solver instances
    /// are kept.
    pub fn reset(&mut self) {
        self.warm = None;
        self.radius = self.config.scp.trust_init;
    }

    /// Plans from `state` along `reference` (r_1..r_N) around `obstacles` (each with N steps), at
    /// the plan's step times ([`PlannerConfig::step_times`]: with no coarse step, r_i at i τ).
    ///
    /// Always returns a plan whose states are an exact Euler roll-out of its inputs from `state`
    /// and whose inputs and speeds are within bounds (speeds outside the model's bounds at the
    /// start are brought back at the largest rate). Its status says whether it is the
    /// optimiser's plan, whether it meets the collision constraints, or whether it is a fallback
    /// (the previous plan shifted one step, or braking).
    ///
    /// # Errors
    /// Only for bad input: [`PlannerError::NonFiniteState`], [`PlannerError::ReferenceLength`],
    /// [`PlannerError::NonFiniteReference`], [`PlannerError::ObstacleHorizon`],
    /// [`PlannerError::InvalidObstacle`]. Solver trouble is a status, never an error.
    pub fn plan(
        &mut self,
        state: &RobotState,
        reference: &[Vector2<f64>],
        obstacles: &[InflatedObstacle],
    ) -> Result<Plan, PlannerError> {
        self.plan_after(1, state, reference, obstacles)
    }

    /// As [`plan`](Self::plan), `periods` control periods after the last plan: the warm start
    /// (and the shifted-previous fallback) is the last plan shifted by that many periods, its last
    /// input repeated (0 replans the same period; [`plan`](Self::plan) is `plan_after(1, ..)`).
    ///
    /// # Errors
    /// As [`plan`](Self::plan).
    pub fn plan_after(
        &mut self,
        periods: usize,
        state: &RobotState,
        reference: &[Vector2<f64>],
        obstacles: &[InflatedObstacle],
    ) -> Result<Plan, PlannerError> {
        self.plan_towards(periods, state, reference, None, obstacles, None)
    }

    /// As [`plan_after`](Self::plan_after), with the plan's end valued by its cost-to-go
    /// towards `look_ahead` (a goal, or a point on a path beyond r_H; see
    /// [`LookAheadSettings`](super::LookAheadSettings)). Without one the point is the reference
    /// continued beyond r_H. No subproblem is begun after `deadline` (nor after
    /// [`time_budget_ms`](super::ScpSettings::time_budget_ms) from the call); without either
    /// the plan does not depend on the clock.
    ///
    /// # Errors
    /// As [`plan`](Self::plan), and [`PlannerError::NonFiniteLookAhead`].
    pub fn plan_towards(
        &mut self,
        periods: usize,
        state: &RobotState,
        reference: &[Vector2<f64>],
        look_ahead: Option<Vector2<f64>>,
        obstacles: &[InflatedObstacle],
        deadline: Option<Instant>,
    ) -> Result<Plan, PlannerError> {
        let t0 = Instant::now();
        // An infinite (or absurdly large) budget means no budget: `try_from` rather than a panic.
        let own = Duration::try_from_secs_f64(self.config.scp.time_budget_ms / 1e3)
            .ok()
            .and_then(|b| t0.checked_add(b));
        let deadline = match (own, deadline) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        check_input(self.config.steps(), state, reference, obstacles)?;
        if let Some(p) = look_ahead
            && !p.iter().all(|v| v.is_finite())
        {
            return Err(PlannerError::NonFiniteLookAhead { x: p.x, y: p.y });
        }
        let cfg = self.config;
        let h = cfg.steps();
        let (start_inputs, mut duals) = match &self.warm {
            Some(w) => (
                shift(&cfg, &w.inputs, periods),
                shift(&cfg, &w.dyn_duals, periods),
            ),
            None => (vec![RobotInput::default(); h], vec![Default::default(); h]),
        };
        let problem = Problem::new(
            &cfg,
            *state,
            reference,
            look_ahead,
            obstacles,
            &start_inputs,
        );
        let start = problem.iterate(start_inputs);
        let seeded = seeding::seed(&problem, &start);
        if seeded.is_some() {
            duals = vec![Default::default(); h];
        }
        let n = problem.layout.n_pairs();
        if self.solvers.len() <= n {
            self.solvers.resize_with(n + 1, || None);
        }
        let total = cfg.scp.max_total_iterations;
        let first = scp::run(
            &problem,
            seeded.unwrap_or_else(|| start.clone()),
            duals,
            self.radius,
            cfg.scp.max_iterations.min(total),
            &mut self.solvers[n],
            deadline,
        );
        self.radius = first.radius;
        let (run, iterations) =
            restart::with_swerve_restarts(&problem, first, &mut self.solvers[n], deadline);
        let (iterate, status, dyn_duals) =
            outcome::resolve(&problem, run.end, start, self.warm.is_some());
        let clearance = problem.clearances(&iterate);
        self.warm = Some(WarmStart {
            inputs: iterate.inputs.clone(),
            dyn_duals,
        });
        Ok(Plan {
            states: iterate.states,
            inputs: iterate.inputs,
            status,
            iterations,
            solve_time: t0.elapsed(),
            clearance,
            cost: iterate.cost,
            max_violation: iterate.max_violation,
        })
    }
}
